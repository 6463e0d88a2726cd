#pragma once
/// \file geometric_quartic3d.hpp
/// The 3D elastic quartic with geometric adaptivity (docs/geometric-refinement.md): as
/// GeometricQuartic2d, with the 3D indicator (quartic3d_geometric_indicator) and the split
/// of the 3D plastic subdivision (thesis 3.4.1.2, quartic3d_subdivision.hpp): the new node on
/// the deflected shape, the halves' initial chords, orientation and imperfections from the
/// parent's initial shape, their end vectors from the parent's at the old nodes and the
/// deflected shape's tangent with the interpolated twist at the new node; each half's (ty, tz)
/// started from its part of the parent's shape.

#include <Eigen/Core>
#include <array>
#include <chord/element.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_beam/quartic3d_geometric.hpp>
#include <chord_beam/quartic3d_subdivision.hpp>
#include <memory>
#include <utility>
#include <vector>

namespace chord::quartic {

class GeometricQuartic3d final : public beam::BeamElement3d<beam::Quartic3d> {
 public:
  using Base = beam::BeamElement3d<beam::Quartic3d>;
  static constexpr const char* type = "quartic";

  /// `x1`, `y_initial`: end 1's initial position and the initial local y axis.
  GeometricQuartic3d(std::vector<int> nodes, const beam::Chord3d& chord, beam::Quartic3d quartic,
                     Eigen::Vector3d x1, Eigen::Vector3d y_initial,
                     beam::GeometricRefinement geometric)
      : Base(std::move(nodes), chord, std::move(quartic)),
        x1_(x1),
        y0_(y_initial),
        geometric_(geometric) {}

  /// The base's report, "eta", the indicator at the committed state, and "eta_field", the
  /// field estimate beside it (quartic3d_geometric.hpp).
  ElementReport report() const override {
    ElementReport out = Base::report();
    const auto& ind = indicator_at(committed_chord_displacement(), local().committed_t());
    out.emplace_back("eta", ind.eta);
    out.emplace_back("eta_field", ind.field_eta);
    return out;
  }

  Refinement refine(RefinementContext& ctx) override {
    // Not yet under member loads: the indicator's out-of-balance at the new node leaves the
    // loads out, so it would split for the load rather than for the geometry (issue 24).
    if (!member_loads().empty()) return {};
    if (!geometric_.may_split(local().length())) return {};
    const double eta = indicator_at(trial_chord_displacement(), local().trial_t()).eta;
    if (!(eta > geometric_.tolerance)) return {};
    return split_halves(ctx, eta);
  }

  /// Two halves from the committed state (the last equilibrium) and a new node between them.
  Refinement split_halves(RefinementContext& ctx, double eta) {
    const beam::Quartic3d& quartic = local();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const Eigen::Vector2d t = quartic.committed_t();
    const beam::Vector6d qe = committed_chord_displacement();
    const beam::Quartic3dSubdivision parent(x1_, ctx.coordinates(n2), y0_, chord(), quartic, qe, t,
                                            ctx.displacements(n1), ctx.displacements(n2), 0.0);
    const Vector vel = 0.5 * (ctx.velocities(n1) + ctx.velocities(n2));
    const Vector acc = 0.5 * (ctx.accelerations(n1) + ctx.accelerations(n2));
    const int nn = ctx.add_node(parent.initial_point(0.0), parent.node_displacement(0.0), vel, acc);
    const Eigen::Vector3d pc = parent.current_point(0.0);
    auto child = [&](int a, int b, double xa, double xb, const beam::Triad3d& tri_a,
                     const beam::Triad3d& tri_b, const Eigen::Vector3d& ca,
                     const Eigen::Vector3d& cb, double twist) {
      const beam::QuarticChild3d g = parent.child(xa, xb);
      const double lc = g.chord.initial_length();
      beam::Quartic3d law(quartic.section(), lc, g.imperfection);
      law.start_from(parent.part_midside(g, xa, xb));
      auto e = std::make_unique<GeometricQuartic3d>(std::vector<int>{a, b}, g.chord, std::move(law),
                                                    g.start, parent.initial_y(), geometric_);
      const beam::ChildChordState3d st =
          parent.child_state(tri_a, tri_b, ca, cb, xa, xb, lc, twist);
      e->take_member_loads(member_loads(), (xa + 0.5 * L) / L, (xb + 0.5 * L) / L);
      e->adopt(st.chord, st.y, st.q);
      return e;
    };
    const auto tri1 = parent.end_triad(0), tri2 = parent.end_triad(1), trin = parent.triad_at(0.0);
    const double twist = parent.twist();
    Refinement r;
    r.elements.push_back(
        {type, child(n1, nn, -0.5 * L, 0.0, tri1, trin, parent.end_position(0), pc, 0.5 * twist)});
    r.elements.push_back(
        {type, child(nn, n2, 0.0, 0.5 * L, trin, tri2, pc, parent.end_position(1), 0.5 * twist)});
    r.log.push_back(beam::geometric_split_note(eta, geometric_.tolerance, 0.5 * L));
    r.reason = beam::kGeometricReason;
    return r;
  }

 private:
  /// The state the indicator depends on, exactly: chord displacements and mid-sides.
  using IndicatorState = Eigen::Matrix<double, 8, 1>;

  /// The indicator at (q, t), computed once for a state (refine() at the converged trial,
  /// then report() at the same committed state).
  const beam::Quartic3dIndicator& indicator_at(const beam::Vector6d& q,
                                               const Eigen::Vector2d& t) const {
    IndicatorState key;
    key << q, t;
    return indicator_memo_.get(key,
                               [&] { return beam::quartic3d_geometric_indicator(local(), q, t); });
  }

  Eigen::Vector3d x1_;  ///< initial position of end 1
  Eigen::Vector3d y0_;  ///< initial local y axis
  beam::GeometricRefinement geometric_;
  beam::IndicatorMemo<IndicatorState, beam::Quartic3dIndicator> indicator_memo_;
};

}  // namespace chord::quartic
