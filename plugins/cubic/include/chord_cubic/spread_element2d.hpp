#pragma once
/// \file spread_element2d.hpp
/// The 2D quartic element with distributed plasticity (thesis 3.4.2; element type 2 of
/// Appendix B.5.2): an elastic quartic (chord_beam's Quartic2d) with a pattern of potential
/// elasto-plastic cubic sub-elements (fig. 3.14). After equilibrium, yield is checked at the
/// extreme fibres of the Gauss sections of each potential cubic still to be checked, with the
/// bending moment of eq. 3.49 (the axial force acting on the deflected and imperfect shape):
///   σ = |F|/A + |M(x)|·c/I ≥ f_y   (c the extreme fibre distance).
/// If any section yields, the element is replaced (fig. 3.15) by `cubic` elements over the
/// yielded potential cubics and new quartic_spread elements over the elastic stretches
/// between, which keep checking their remaining sections; new nodes at the boundaries, all
/// with the state of the last equilibrium (3.4.2.2, eq. 2.19 through quartic2d_subdivision).

#include <Eigen/Core>
#include <chord/element.hpp>
#include <chord/material.hpp>
#include <chord/section.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_cubic/cubic_plastic.hpp>
#include <chord_cubic/fibre_yield.hpp>
#include <chord_cubic/spread_materials.hpp>
#include <chord_cubic/spread_pattern.hpp>
#include <chord_cubic/spread_replacement.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord::cubic {

/// What the quartic_spread elements of one definition share: the elastic section, the
/// extreme-fibre yield check data, and what their cubic children are made of.
struct SpreadSection : SpreadMaterials {
  beam::BeamSection2d elastic;  ///< EA, EI of the elastic quartic
  double area = 0.0;            ///< A
  double inertia = 0.0;         ///< I (about local z)
  double extreme_fibre = 0.0;   ///< c: largest distance of the outline from the centroid
};

class SpreadElement2d final : public beam::BeamElement2d<beam::Quartic2d> {
 public:
  using Base = beam::BeamElement2d<beam::Quartic2d>;
  using Cubic = beam::BeamElement2d<CubicPlastic2d>;
  static constexpr const char* type = "quartic_spread";

  /// `x1` initial position of end 1; `cells` the potential cubics still to be checked, as
  /// fractions of this element's length (ascending, not overlapping); `front_cell` the
  /// smallest cell when splitting toward a yield front (a length; 0: no splitting).
  SpreadElement2d(std::vector<int> nodes, const beam::Chord2d& chord, beam::Quartic2d quartic,
                  Eigen::Vector2d x1, std::shared_ptr<const SpreadSection> section,
                  std::vector<PotentialCubic> cells, bool subdivide,
                  beam::GeometricRefinement geometric = {}, double front_cell = 0.0)
      : Base(std::move(nodes), chord, std::move(quartic)),
        x1_(x1),
        section_(std::move(section)),
        check_{std::move(cells), subdivide, front_cell},
        geometric_(geometric) {}

  const std::vector<PotentialCubic>& cells() const { return check_.cells; }

  /// Extreme-fibre stress over the yield stress at fraction `at` of the length, at the trial
  /// (eq. 3.49).
  double section_utilisation(double at) const {
    const auto& quartic = local();
    const double L = quartic.length();
    const Eigen::Vector3d& f = trial_chord_force();
    const Eigen::Vector3d& q = trial_chord_displacement();
    const beam::QuarticShape2d v{q(0), q(1), quartic.trial_t()};
    const SpreadSection& s = *section_;
    const double x = L * at - 0.5 * L;
    // eq. 3.49 plus the member loads' span moment (it peaks inside the member).
    const double M = beam::quartic2d_moment(L, f, v, quartic.imperfection(), x) + span_moment(x);
    if (!s.fibre_check.empty()) return s.fibre_check.utilisation(f(2), M);
    const double sigma = std::abs(f(2)) / s.area + std::abs(M) * s.extreme_fibre / s.inertia;
    return sigma / s.yield_stress;
  }

  Refinement refine(RefinementContext& ctx) override {
    Refinement r = check_.refine(
        local().length(), [this](double x) { return section_utilisation(x); },
        [&](const YieldedCells& checked) { return refine_cells(ctx, checked); });
    if (!r.elements.empty()) return r;
    // Geometric refinement (docs/geometric-refinement.md): the element is the elastic quartic.
    if (!geometric_.may_split(local().length())) return {};
    const double angle = chord().angle() + trial_rotation();
    const beam::QuarticIndicator indicator =
        beam::quartic2d_geometric_indicator(local(), trial_chord_displacement(), local().trial_t(),
                                            {&member_loads(), member_loads().trial_value(), angle});
    double share = -1.0;
    if (!beam::geometric_split_2d(geometric_, ctx, nodes(), indicator, angle, share)) return {};
    return geometric_halves(ctx, indicator.eta, share);
  }

  /// The element at the last equilibrium, as subdivision sees it (thesis 3.4.2.2).
  beam::Quartic2dSubdivision committed_parent(RefinementContext& ctx,
                                              const beam::Chord2dState& st) const {
    return beam::committed_parent(ctx, *this, st, x1_, local(), st.q, local().committed_t());
  }

  /// Two quartic_spread halves from the committed state, each with the potential cubics it
  /// covers, their t started from their part of the deflected shape; the new node's velocity
  /// and acceleration by the Hermite interpolation along the chord.
  Refinement geometric_halves(RefinementContext& ctx, double eta, double share = -1.0) {
    const auto& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Chord2dState st = beam::committed_chord_state(ctx, *this);
    const beam::Quartic2dSubdivision parent = committed_parent(ctx, st);
    const Eigen::Vector2d p0 = parent.initial_point(0.0), along(st.c, st.s);
    auto mid = [&](const Vector& a, const Vector& b) {
      return Vector(beam::hermite_midpoint_2d(a.head<3>(), b.head<3>(), along, st.length));
    };
    const int nn = ctx.add_node(Eigen::Vector3d(p0.x(), p0.y(), 0.0), parent.node_displacement(0.0),
                                mid(ctx.velocities(n1), ctx.velocities(n2)),
                                mid(ctx.accelerations(n1), ctx.accelerations(n2)));
    Refinement r;
    const int at[3] = {n1, nn, n2};
    for (int k = 0; k < 2; ++k) {
      const double xa = (k - 1) * 0.5 * L, xb = k * 0.5 * L;
      const beam::QuarticChild2d g = parent.child(xa, xb);
      beam::Quartic2d law(quartic.section(), g.chord.length(), g.imperfection);
      law.start_from(beam::quartic2d_part_midside(parent, g, xa, xb));
      auto e = std::make_unique<SpreadElement2d>(std::vector<int>{at[k], at[k + 1]}, g.chord,
                                                 std::move(law), g.start, section_,
                                                 cells_within(check_.cells, 0.5 * k, 0.5 * (k + 1)),
                                                 check_.subdivide, geometric_, check_.front_cell);
      const Vector da = ctx.displacements(at[k]), db = ctx.displacements(at[k + 1]);
      beam::Vector6d uc;
      uc << da.head<3>(), db.head<3>();
      e->take_member_loads(member_loads(), 0.5 * k, 0.5 * (k + 1));
      e->adopt(uc, committed_rotation());
      r.elements.push_back({type, std::move(e)});
    }
    r.log.push_back(beam::geometric_split_note_2d(geometric_, eta, share, 0.5 * L));
    r.reason = beam::kGeometricReason;
    return r;
  }

  /// Replace the element (fig. 3.15): cubic elements over the `yielded` potential cubics,
  /// quartic_spread elements over the stretches between, from the committed state.
  Refinement refine_cells(RefinementContext& ctx, const YieldedCells& checked) {
    const auto& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Chord2dState st = beam::committed_chord_state(ctx, *this);
    const beam::Quartic2dSubdivision parent = committed_parent(ctx, st);

    const std::vector<SpreadPiece> pieces = spread_pieces(checked.cells, checked.yielded);

    // New nodes at the pieces' boundaries.
    const std::vector<int> at = piece_end_nodes(
        ctx, n1, n2, pieces, L,
        [&](double x) {
          const Eigen::Vector2d p0 = parent.initial_point(x);
          return Eigen::Vector3d(p0.x(), p0.y(), 0.0);
        },
        [&](double x) { return parent.node_displacement(x); });

    Refinement r;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const SpreadPiece& piece = pieces[p];
      const beam::QuarticChild2d geometry = parent.child((piece.a - 0.5) * L, (piece.b - 0.5) * L);
      const Vector da = ctx.displacements(at[p]), db = ctx.displacements(at[p + 1]);
      beam::Vector6d uc;
      uc << da.head<3>(), db.head<3>();
      if (piece.cubic) {
        auto e = std::make_unique<Cubic>(
            std::vector<int>{at[p], at[p + 1]}, geometry.chord,
            CubicPlastic2d(section_->points, section_->prototypes(), geometry.chord.length()));
        e->take_member_loads(member_loads(), piece.a, piece.b);
        e->adopt(uc, committed_rotation());
        r.elements.push_back({"cubic", std::move(e)});
      } else {
        auto e = std::make_unique<SpreadElement2d>(
            std::vector<int>{at[p], at[p + 1]}, geometry.chord,
            beam::Quartic2d(quartic.section(), geometry.chord.length(), geometry.imperfection),
            geometry.start, section_, piece.cells, true, geometric_, check_.front_cell);
        e->take_member_loads(member_loads(), piece.a, piece.b);
        e->adopt(uc, committed_rotation());
        r.elements.push_back({type, std::move(e)});
      }
    }
    r.log.push_back(
        spread_yield_note(checked.worst, pieces, !section_->fibre_check.empty(), "eq. 3.49"));
    return r;
  }

 private:
  Eigen::Vector2d x1_;  ///< initial position of end 1
  std::shared_ptr<const SpreadSection> section_;
  SpreadYieldCheck check_;  ///< the potential cubics still to check (3.4.2.1)
  beam::GeometricRefinement geometric_;
};

}  // namespace chord::cubic
