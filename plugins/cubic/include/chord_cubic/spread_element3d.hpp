#pragma once
/// \file spread_element3d.hpp
/// The 3D quartic element with distributed plasticity (thesis 3.4.2 in space; the 3D
/// counterpart of spread_element2d.hpp): an elastic 3D quartic (chord_beam's Quartic3d) with a
/// pattern of potential elasto-plastic cubic sub-elements (fig. 3.14). After equilibrium,
/// yield is checked at the extreme fibres of the Gauss sections of each potential cubic still
/// to be checked, with the biaxial moments of eq. 3.49 (the axial force acting on the
/// deflected and imperfect shape in both local planes) and the linear elastic stress
///   σ(y, z) = F/A − y·Mz/Iz − z·My/Iy ≥ f_y   somewhere on the section's outline
/// (Mz the moment of the x–y plane, conjugate to v''; My that of the x–z plane, to w''). If
/// any section yields, the element is replaced (fig. 3.15) by 3D `cubic` elements over the
/// yielded potential cubics and new quartic_spread elements over the elastic stretches
/// between, which keep checking their remaining sections; new nodes at the boundaries, all
/// with the state of the last equilibrium through quartic3d_subdivision.hpp (positions with
/// eq. 2.19 in both planes, end triads reset onto the children's chords, twist shared
/// linearly, imperfections from the parent's initial shape).
/// With geometric refinement (docs/geometric-refinement.md) an element still elastic splits
/// into two quartic_spread halves when the 3D elastic quartic's error indicator
/// (quartic3d_geometric.hpp) exceeds the tolerance, as the 3D `quartic` does; each half keeps
/// the potential cubics it covers.

#include <Eigen/Core>
#include <algorithm>
#include <chord/element.hpp>
#include <chord/material.hpp>
#include <chord/section.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_beam/quartic3d_geometric.hpp>
#include <chord_beam/quartic3d_subdivision.hpp>
#include <chord_beam/section_shape.hpp>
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

/// What the 3D quartic_spread elements of one definition share: the elastic section, the
/// outline for the extreme-fibre yield check, and what their cubic children are made of.
struct SpreadSection3d : SpreadMaterials {
  beam::BeamSection3d elastic;  ///< EA, EIy, EIz, GJ of the elastic quartic
  double area = 0.0;            ///< A
  double inertia_y = 0.0;       ///< Iy (bending in the local x–z plane)
  double inertia_z = 0.0;       ///< Iz (bending in the local x–y plane)
  SectionOutline outline;       ///< rectangles and rings, from the centroid

  /// Largest |σ| on the outline for the linear stress σ(y, z) = F/A − y·Mz/Iz − z·My/Iy:
  /// at the corners of the rectangles, and |F|/A + R·|(Mz/Iz, My/Iy)| on a ring of outer
  /// radius R (the stress being linear, its extremes lie there).
  double extreme_fibre_stress(double F, double Mz, double My) const {
    const double s0 = F / area, a = Mz / inertia_z, b = My / inertia_y;
    double worst = 0.0;
    for (const auto& r : outline.rectangles)
      for (const double y : {r.y0, r.y1})
        for (const double z : {r.z0, r.z1}) worst = std::max(worst, std::abs(s0 - y * a - z * b));
    for (const auto& ring : outline.annuli)
      worst = std::max(worst, std::abs(s0) + ring.outer_radius * std::hypot(a, b));
    return worst;
  }
};

class SpreadElement3d final : public beam::BeamElement3d<beam::Quartic3d> {
 public:
  using Base = beam::BeamElement3d<beam::Quartic3d>;
  using Cubic = beam::BeamElement3d<CubicPlastic3d>;
  static constexpr const char* type = "quartic_spread";

  /// `x1`, `y_initial`: end 1's initial position and the initial local y axis; `cells` the
  /// potential cubics still to be checked, as fractions of this element's length;
  /// `front_cell` the smallest cell toward a yield front (a length; 0: no splitting).
  SpreadElement3d(std::vector<int> nodes, const beam::Chord3d& chord, beam::Quartic3d quartic,
                  Eigen::Vector3d x1, Eigen::Vector3d y_initial,
                  std::shared_ptr<const SpreadSection3d> section, std::vector<PotentialCubic> cells,
                  bool subdivide, beam::GeometricRefinement geometric = {}, double front_cell = 0.0)
      : Base(std::move(nodes), chord, std::move(quartic)),
        x1_(x1),
        y0_(y_initial),
        section_(std::move(section)),
        check_{std::move(cells), subdivide, front_cell},
        geometric_(geometric) {}

  const std::vector<PotentialCubic>& cells() const { return check_.cells; }

  /// Extreme-fibre stress over the yield stress at fraction `at` of the length, at the trial
  /// (eq. 3.49 in both planes).
  double section_utilisation(double at) const {
    const auto& quartic = local();
    const double L = quartic.length();
    const beam::Vector6d& f = trial_chord_force();
    const beam::Vector6d& q = trial_chord_displacement();
    const Eigen::Vector2d& t = quartic.trial_t();
    const beam::QuarticShape2d v{q(0), q(2), t(0)}, w{q(1), q(3), t(1)};
    const auto& imp = quartic.imperfection();
    const double x = L * at - 0.5 * L;
    // eq. 3.49 per plane plus the member loads' span moments.
    const Eigen::Vector2d span = span_moment(x);
    const double Mz = beam::quartic2d_moment(L, {f(0), f(2), f(4)}, v, imp.y, x) + span(0);
    const double My = beam::quartic2d_moment(L, {f(1), f(3), f(4)}, w, imp.z, x) + span(1);
    if (!section_->fibre_check.empty()) return section_->fibre_check.utilisation(f(4), Mz, My);
    return section_->extreme_fibre_stress(f(4), Mz, My) / section_->yield_stress;
  }

  Refinement refine(RefinementContext& ctx) override {
    Refinement r = check_.refine(
        local().length(), [this](double x) { return section_utilisation(x); },
        [&](const YieldedCells& checked) { return refine_cells(ctx, checked); });
    if (!r.elements.empty()) return r;
    // Geometric refinement: the element is the elastic 3D quartic (not yet under member
    // loads: the 3D indicator leaves them out, geometric_quartic3d.hpp).
    if (!geometric_.may_split(local().length()) || !member_loads().empty()) return {};
    const double eta =
        beam::quartic3d_geometric_indicator(local(), trial_chord_displacement(), local().trial_t())
            .eta;
    if (!(eta > geometric_.tolerance)) return {};
    return geometric_halves(ctx, eta);
  }

  /// Two quartic_spread halves from the committed state (as the 3D quartic's,
  /// geometric_quartic3d.hpp), each with the potential cubics it covers.
  Refinement geometric_halves(RefinementContext& ctx, double eta) {
    const beam::Quartic3d& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Quartic3dSubdivision parent(x1_, ctx.coordinates(n2), y0_, chord(), quartic,
                                            committed_chord_displacement(), quartic.committed_t(),
                                            ctx.displacements(n1), ctx.displacements(n2), 0.0);
    const Vector vel = 0.5 * (ctx.velocities(n1) + ctx.velocities(n2));
    const Vector acc = 0.5 * (ctx.accelerations(n1) + ctx.accelerations(n2));
    const int nn = ctx.add_node(parent.initial_point(0.0), parent.node_displacement(0.0), vel, acc);
    const Eigen::Vector3d ends[3] = {parent.end_position(0), parent.current_point(0.0),
                                     parent.end_position(1)};
    const beam::Triad3d triads[3] = {parent.end_triad(0), parent.triad_at(0.0),
                                     parent.end_triad(1)};
    const int at[3] = {n1, nn, n2};
    Refinement r;
    for (int k = 0; k < 2; ++k) {
      const double xa = (k - 1) * 0.5 * L, xb = k * 0.5 * L;
      const beam::QuarticChild3d g = parent.child(xa, xb);
      const double lc = g.chord.initial_length();
      beam::Quartic3d law(quartic.section(), lc, g.imperfection);
      law.start_from(parent.part_midside(g, xa, xb));
      auto e = std::make_unique<SpreadElement3d>(
          std::vector<int>{at[k], at[k + 1]}, g.chord, std::move(law), g.start, parent.initial_y(),
          section_, cells_within(check_.cells, 0.5 * k, 0.5 * (k + 1)), check_.subdivide,
          geometric_, check_.front_cell);
      const beam::ChildChordState3d st = parent.child_state(
          triads[k], triads[k + 1], ends[k], ends[k + 1], xa, xb, lc, 0.5 * parent.twist());
      e->take_member_loads(member_loads(), 0.5 * k, 0.5 * (k + 1));
      e->adopt(st.chord, st.y, st.q);
      r.elements.push_back({type, std::move(e)});
    }
    r.log.push_back(beam::geometric_split_note(eta, geometric_.tolerance, 0.5 * L));
    r.reason = beam::kGeometricReason;
    return r;
  }

  /// Replace the element (fig. 3.15): cubic elements over the `yielded` potential cubics,
  /// quartic_spread elements over the stretches between, from the committed state.
  Refinement refine_cells(RefinementContext& ctx, const YieldedCells& checked) {
    const auto& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Quartic3dSubdivision parent(x1_, ctx.coordinates(n2), y0_, chord(), quartic,
                                            chord().committed_q(), quartic.committed_t(),
                                            ctx.displacements(n1), ctx.displacements(n2));
    const std::vector<SpreadPiece> pieces = spread_pieces(checked.cells, checked.yielded);

    // New nodes at the pieces' boundaries, with their deflected positions and triads.
    const std::vector<int> at = piece_end_nodes(
        ctx, n1, n2, pieces, L, [&](double x) { return parent.initial_point(x); },
        [&](double x) { return parent.node_displacement(x); });
    std::vector<Eigen::Vector3d> current{parent.end_position(0)};
    std::vector<beam::Triad3d> triads{parent.end_triad(0)};
    for (std::size_t p = 1; p < pieces.size(); ++p) {
      const double x = (pieces[p].a - 0.5) * L;
      current.push_back(parent.current_point(x));
      triads.push_back(parent.triad_at(x));
    }
    current.push_back(parent.end_position(1));
    triads.push_back(parent.end_triad(1));

    Refinement r;
    for (std::size_t p = 0; p < pieces.size(); ++p) {
      const SpreadPiece& piece = pieces[p];
      const beam::QuarticChild3d g = parent.child((piece.a - 0.5) * L, (piece.b - 0.5) * L);
      const double lc = g.chord.initial_length();
      const beam::ChildChordState3d st = parent.child_state(
          triads[p], triads[p + 1], current[p], current[p + 1], (piece.a - 0.5) * L,
          (piece.b - 0.5) * L, lc, parent.twist() * (piece.b - piece.a));
      const std::vector<int> ends{at[p], at[p + 1]};
      if (piece.cubic) {
        auto e = std::make_unique<Cubic>(
            ends, g.chord,
            CubicPlastic3d(section_->points, section_->prototypes(), lc, quartic.section().GJ));
        e->take_member_loads(member_loads(), piece.a, piece.b);
        e->adopt(st.chord, st.y, st.q);
        r.elements.push_back({"cubic", std::move(e)});
      } else {
        auto e = std::make_unique<SpreadElement3d>(
            ends, g.chord, beam::Quartic3d(quartic.section(), lc, g.imperfection), g.start,
            parent.initial_y(), section_, piece.cells, true, geometric_, check_.front_cell);
        e->take_member_loads(member_loads(), piece.a, piece.b);
        e->adopt(st.chord, st.y, st.q);
        r.elements.push_back({type, std::move(e)});
      }
    }
    r.log.push_back(spread_yield_note(checked.worst, pieces, !section_->fibre_check.empty(),
                                      "eq. 3.49 biaxial"));
    return r;
  }

 private:
  // Configuration (fixed at creation); the mutable state (chord, mid-sides, trial and
  // committed forces) is the base's.
  Eigen::Vector3d x1_;  ///< initial position of end 1
  Eigen::Vector3d y0_;  ///< initial local y axis
  std::shared_ptr<const SpreadSection3d> section_;
  SpreadYieldCheck check_;  ///< the potential cubics still to check (3.4.2.1)
  beam::GeometricRefinement geometric_;
};

}  // namespace chord::cubic
