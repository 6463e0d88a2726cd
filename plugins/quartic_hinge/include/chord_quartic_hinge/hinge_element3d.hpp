#pragma once
/// \file hinge_element3d.hpp
/// The 3D plastic-hinge quartic element with automatic subdivision (thesis 3.4.1): after
/// equilibrium the interaction value is checked at 9 abscissas along the span with the
/// biaxial moments of eq. 3.49 (the axial force on the deflected and imperfect shape in both
/// local planes); if one is plastic, the element is split there into two plastic-hinge
/// quartics and a new node, all carrying the state of the last equilibrium (3.4.1.2): the new
/// node's position from the deflected shape with the axial displacement of eq. 2.19 (both
/// planes), the children's initial chords, orientation and imperfections from the parent's
/// initial shape, their end vectors (the parent's at the old nodes, the deflected shape's
/// tangent and the interpolated twist at the new node, each reset onto the child's chord as in
/// eq. 2.12), chord displacements, plastic deformations and chord forces. Products do not
/// split again plastically.
/// With geometric refinement (docs/geometric-refinement.md) an element that has not yielded
/// also splits into halves when the 3D elastic quartic's error indicator
/// (quartic3d_geometric.hpp) exceeds the tolerance, as the 3D `quartic` does; the halves keep
/// both kinds of refinement.

#include <array>
#include <chord/element.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_beam/quartic3d_geometric.hpp>
#include <chord_beam/quartic3d_subdivision.hpp>
#include <chord_quartic_hinge/hinge_law.hpp>
#include <chord_quartic_hinge/hinge_split_note.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord::quartic_hinge {

class HingeElement3d final : public beam::BeamElement3d<HingeLaw<Space>> {
 public:
  using Base = beam::BeamElement3d<HingeLaw<Space>>;
  static constexpr const char* type = "quartic_hinge";

  /// `x1`, `y_initial`: end 1's initial position and the initial local y axis.
  HingeElement3d(std::vector<int> nodes, const beam::Chord3d& chord, HingeLaw<Space> law,
                 Eigen::Vector3d x1, Eigen::Vector3d y_initial, bool subdivide,
                 beam::GeometricRefinement geometric = {})
      : Base(std::move(nodes), chord, std::move(law)),
        x1_(x1),
        y0_(y_initial),
        subdivide_(subdivide),
        geometric_(geometric) {}

  /// Shapes of the two local planes at elastic chord displacements qe and mid-sides t:
  /// v (x–y plane: θ1y, θ2y, ty) and w (x–z plane: θ1z, θ2z, tz).
  static std::array<beam::QuarticShape2d, 2> shapes(const beam::Vector6d& qe,
                                                    const Eigen::Vector2d& t) {
    return {beam::QuarticShape2d{qe(0), qe(2), t(0)}, beam::QuarticShape2d{qe(1), qe(3), t(1)}};
  }

  /// Interaction value at x (eq. 3.49–3.50) for chord forces f and the elastic shape.
  double phi_at(const beam::Vector6d& f, const beam::Vector6d& qe, const Eigen::Vector2d& t,
                double x) const {
    const auto& q = local().elastic();
    const double L = q.length();
    const auto s = shapes(qe, t);
    const Eigen::Vector2d span = span_moment(x);  // the member loads' span moments
    const double Mxy =
        beam::quartic2d_moment(L, {f(0), f(2), f(4)}, s[0], q.imperfection().y, x) + span(0);
    const double Mxz =
        beam::quartic2d_moment(L, {f(1), f(3), f(4)}, s[1], q.imperfection().z, x) + span(1);
    return local().surface().value(f(4), Mxz, Mxy);
  }

  Refinement refine(RefinementContext& ctx) override {
    const auto& law = local();
    const double L = law.elastic().length();
    if (subdivide_) {
      const beam::Vector6d f = law.trial_force(), qe = law.trial_elastic_displacement();
      const Eigen::Vector2d t = law.elastic().trial_t();
      // 9 abscissas along the span (thesis 3.4.1.1); the worst one, if plastic.
      double best = -1.0, xd = 0.0;
      for (int k = 1; k <= 9; ++k) {
        const double x = -0.5 * L + L * k / 10.0;
        const double p = phi_at(f, qe, t, x);
        if (p > best) {
          best = p;
          xd = x;
        }
      }
      if (best >= 1.0) return split(ctx, xd, best);
    }
    // Geometric refinement while elastic, as the 3D quartic (not yet under member loads: the
    // 3D indicator leaves them out, geometric_quartic3d.hpp).
    if (!geometric_.may_split(L) || !law.hinge_free() || !member_loads().empty()) return {};
    const double eta = beam::quartic3d_geometric_indicator(
                           law.elastic(), law.trial_elastic_displacement(), law.elastic().trial_t())
                           .eta;
    if (!(eta > geometric_.tolerance)) return {};
    Refinement r = divide(ctx, 0.0, subdivide_, true);
    r.log.push_back(beam::geometric_split_note(eta, geometric_.tolerance, 0.5 * L));
    r.reason = beam::kGeometricReason;
    return r;
  }

  /// Split at chord abscissa xd from the committed state (3.4.1.2).
  Refinement split(RefinementContext& ctx, double xd, double phi) {
    Refinement r = divide(ctx, xd, false, false);
    const double L = local().elastic().length();
    r.log.push_back(plastic_split_note(phi, (xd + 0.5 * L) / L, ", 9 abscissas"));
    return r;
  }

  /// The two children at xd from the committed state; `children_subdivide` their plastic
  /// subdivision; `start_from_shape`: each child's (ty, tz) starts from its part of the
  /// parent's shape (geometric splits, as the 3D quartic's halves).
  Refinement divide(RefinementContext& ctx, double xd, bool children_subdivide,
                    bool start_from_shape) {
    const auto& law = local();
    const auto& quartic = law.elastic();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Vector6d qp = law.committed_plastic_displacement();
    const beam::Quartic3dSubdivision parent(
        x1_, ctx.coordinates(n2), y0_, chord(), quartic, law.committed_elastic_displacement(),
        quartic.committed_t(), ctx.displacements(n1), ctx.displacements(n2), qp(4));
    const double frac = parent.fraction(xd);
    const Vector vel = (1 - frac) * ctx.velocities(n1) + frac * ctx.velocities(n2);
    const Vector acc = (1 - frac) * ctx.accelerations(n1) + frac * ctx.accelerations(n2);
    const int nn = ctx.add_node(parent.initial_point(xd), parent.node_displacement(xd), vel, acc);
    const Eigen::Vector3d pc = parent.current_point(xd);

    auto child = [&](int a, int b, double xa, double xb, std::array<int, 2> suppression,
                     std::array<bool, 2> plastic, const beam::Vector6d& child_qp,
                     const beam::Triad3d& tri_a, const beam::Triad3d& tri_b,
                     const Eigen::Vector3d& ca, const Eigen::Vector3d& cb, double twist) {
      const beam::QuarticChild3d g = parent.child(xa, xb);
      const double lc = g.chord.initial_length();
      beam::Quartic3d child_quartic(quartic.section(), lc, g.imperfection);
      if (start_from_shape) child_quartic.start_from(parent.part_midside(g, xa, xb));
      auto e = std::make_unique<HingeElement3d>(
          std::vector<int>{a, b}, g.chord, law.child_law(std::move(child_quartic), suppression),
          g.start, parent.initial_y(), children_subdivide, geometric_);
      const beam::ChildChordState3d st =
          parent.child_state(tri_a, tri_b, ca, cb, xa, xb, lc, twist);
      e->take_member_loads(member_loads(), (xa + 0.5 * L) / L, (xb + 0.5 * L) / L);
      e->local().set_plastic_state(child_qp, plastic, law.committed_steps());
      e->adopt(st.chord, st.y, st.q);
      return e;
    };
    const auto& sup = law.options().suppression;
    const auto hinges = law.committed_hinges();
    const auto tri1 = parent.end_triad(0), tri2 = parent.end_triad(1), trin = parent.triad_at(xd);
    beam::Vector6d qpa = beam::Vector6d::Zero(), qpb = beam::Vector6d::Zero();
    qpa(0) = qp(0);
    qpa(1) = qp(1);
    qpa(4) = qp(4) * frac;
    qpb(2) = qp(2);
    qpb(3) = qp(3);
    qpb(4) = qp(4) * (1 - frac);
    const double twist = parent.twist();
    Refinement r;
    r.elements.push_back({type, child(n1, nn, -0.5 * L, xd, {sup[0], 0}, {hinges[0], false}, qpa,
                                      tri1, trin, parent.end_position(0), pc, twist * frac)});
    r.elements.push_back({type, child(nn, n2, xd, 0.5 * L, {1, sup[1]}, {false, hinges[1]}, qpb,
                                      trin, tri2, pc, parent.end_position(1), twist * (1 - frac))});
    return r;
  }

 private:
  Eigen::Vector3d x1_;  ///< initial position of end 1
  Eigen::Vector3d y0_;  ///< initial local y axis
  bool subdivide_;
  beam::GeometricRefinement geometric_;
};

}  // namespace chord::quartic_hinge
