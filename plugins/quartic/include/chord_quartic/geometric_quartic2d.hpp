#pragma once
/// \file geometric_quartic2d.hpp
/// The 2D elastic quartic with geometric adaptivity (docs/geometric-refinement.md): after a
/// converged step it checks its error indicator (chord_beam's quartic2d_geometric_indicator,
/// from the converged state) and, above the tolerance, splits into two such elements at its
/// middle. The new node and the halves take the state of the last equilibrium from the
/// deflected shape as plastic subdivision does (thesis 3.4.2.2: eq. 2.19 for the axial
/// displacement, the halves' imperfections from the initial shape); the new node's velocity
/// and acceleration from the ends' by the Hermite interpolation along the chord. The halves
/// may split again down to the minimum length.

#include <Eigen/Core>
#include <algorithm>
#include <chord/element.hpp>
#include <chord/errors.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace chord::quartic {

class GeometricQuartic2d final : public beam::BeamElement2d<beam::Quartic2d> {
 public:
  using Base = beam::BeamElement2d<beam::Quartic2d>;
  static constexpr const char* type = "quartic";

  /// `x1` the initial position of end 1.
  GeometricQuartic2d(std::vector<int> nodes, const beam::Chord2d& chord, beam::Quartic2d quartic,
                     Eigen::Vector2d x1, beam::GeometricRefinement geometric)
      : Base(std::move(nodes), chord, std::move(quartic)), x1_(x1), geometric_(geometric) {}

  /// The error indicator at the converged trial (with the member loads at their trial scales).
  beam::QuarticIndicator indicator() const {
    return indicator_at(trial_chord_displacement(), local().trial_t(), member_loads().trial_value(),
                        trial_rotation());
  }

  /// The base's report and "eta", the indicator at the committed state (the one refine()
  /// computed at the converged trial, when the step was committed without a split).
  ElementReport report() const override {
    ElementReport out = Base::report();
    out.emplace_back("eta", indicator_at(committed_chord_displacement(), local().committed_t(),
                                         member_loads().committed_value(), committed_rotation())
                                .eta);
    // The limit-load goal: the share refine() found at the converged trial (−1: no mode).
    if (geometric_.goal != beam::GeometricRefinement::Goal::none) out.emplace_back("share", share_);
    return out;
  }

  Refinement refine(RefinementContext& ctx) override {
    if (!geometric_.may_split(local().length())) return {};
    const beam::QuarticIndicator ind = indicator();
    if (!beam::geometric_split_2d(geometric_, ctx, nodes(), ind, chord().angle() + trial_rotation(),
                                  share_))
      return {};
    return split_halves(ctx, ind.eta, share_);
  }

  /// Two halves from the committed state (the last equilibrium) and a new node between them;
  /// `share` the limit-load share that called for it (negative: the goal is off).
  Refinement split_halves(RefinementContext& ctx, double eta, double share = -1.0) {
    const beam::Quartic2d& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Chord2dState st = beam::committed_chord_state(ctx, *this);
    const beam::Quartic2dSubdivision parent = beam::committed_parent(
        ctx, *this, st, x1_, quartic, committed_chord_displacement(), quartic.committed_t());
    const Eigen::Vector2d p0 = parent.initial_point(0.0);
    const Eigen::Vector2d along(st.c, st.s);
    auto mid = [&](const Vector& a, const Vector& b) {
      const Eigen::Vector3d m =
          beam::hermite_midpoint_2d(a.head<3>(), b.head<3>(), along, st.length);
      return Vector(m);
    };
    const int nn = ctx.add_node(Eigen::Vector3d(p0.x(), p0.y(), 0.0), parent.node_displacement(0.0),
                                mid(ctx.velocities(n1), ctx.velocities(n2)),
                                mid(ctx.accelerations(n1), ctx.accelerations(n2)));
    // The halves at the nodes' displacements from the deflected shape, their t started from
    // their part of it; the axial force they then carry differs from the parent's by the
    // parent's own axial error (the misfit of quartic2d_part, logged), which the re-applied
    // step removes.
    const double F = committed_chord_force()(2);
    double misfit = 0.0;
    auto child = [&](int a, int b, double xa, double xb) {
      const Vector da = ctx.displacements(a), db = ctx.displacements(b);
      beam::Vector6d uc;
      uc << da.head<3>(), db.head<3>();
      const beam::QuarticChild2d g = parent.child(xa, xb);
      try {
        const beam::QuarticPart2d part =
            beam::quartic2d_part(parent, quartic.section(), F, xa, xb, uc, committed_rotation());
        misfit = std::max(misfit, std::abs(part.misfit) / g.chord.length());
      } catch (const SolutionError&) {
        misfit = std::numeric_limits<double>::infinity();
      }
      beam::Quartic2d law(quartic.section(), g.chord.length(), g.imperfection);
      law.start_from(beam::quartic2d_part_midside(parent, g, xa, xb));
      auto e = std::make_unique<GeometricQuartic2d>(std::vector<int>{a, b}, g.chord, std::move(law),
                                                    g.start, geometric_);
      e->take_member_loads(member_loads(), (xa + 0.5 * L) / L, (xb + 0.5 * L) / L);
      e->adopt(uc, committed_rotation());
      return e;
    };
    Refinement r;
    r.elements.push_back({type, child(n1, nn, -0.5 * L, 0.0)});
    r.elements.push_back({type, child(nn, n2, 0.0, 0.5 * L)});
    r.log.push_back(beam::geometric_split_note_2d(geometric_, eta, share, 0.5 * L, misfit));
    r.reason = beam::kGeometricReason;
    return r;
  }

 private:
  /// The state the indicator depends on, exactly.
  struct IndicatorState {
    Eigen::Vector3d chord_displacement;
    double t = 0.0, rotation = 0.0;
    Vector load_scales;
    bool operator==(const IndicatorState& o) const {
      return chord_displacement == o.chord_displacement && t == o.t && rotation == o.rotation &&
             load_scales.size() == o.load_scales.size() && load_scales == o.load_scales;
    }
  };

  beam::QuarticIndicator indicator_at(const Eigen::Vector3d& chord_displacement, double t,
                                      const Vector& load_scales, double rotation) const {
    return indicator_memo_.get({chord_displacement, t, rotation, load_scales}, [&] {
      return beam::quartic2d_geometric_indicator(
          local(), chord_displacement, t,
          {&member_loads(), load_scales, chord().angle() + rotation});
    });
  }

  Eigen::Vector2d x1_;
  beam::GeometricRefinement geometric_;
  double share_ = -1.0;  // the limit-load share of the last refine() (report only)
  beam::IndicatorMemo<IndicatorState, beam::QuarticIndicator> indicator_memo_;
};

}  // namespace chord::quartic
