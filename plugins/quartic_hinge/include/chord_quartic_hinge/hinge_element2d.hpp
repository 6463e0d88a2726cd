#pragma once
/// \file hinge_element2d.hpp
/// The 2D plastic-hinge quartic element with automatic subdivision (thesis 3.4.1): after
/// equilibrium the interaction value along the length is checked with the bending moment of
/// eq. 3.49 (the axial force acting on the deflected and imperfect shape); if a section
/// inside the span is plastic, the element is split there into two plastic-hinge quartics
/// and a new node, all carrying the state of the last equilibrium (3.4.1.2): the new node's
/// displacements from the deflected shape with the nonlinear axial displacement of eq. 2.19,
/// the children's imperfections from the parent's initial shape, their chord displacements,
/// plastic hinge deformations and chord forces. Products do not split again.
/// With geometric refinement (docs/geometric-refinement.md) an element that has not yielded
/// also splits into halves when the elastic quartic's error indicator exceeds the tolerance;
/// the halves keep both kinds of refinement.

#include <array>
#include <chord/element.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_quartic_hinge/hinge_law.hpp>
#include <chord_quartic_hinge/hinge_split_note.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord::quartic_hinge {

class HingeElement2d final : public beam::BeamElement2d<HingeLaw<Plane>> {
 public:
  using Base = beam::BeamElement2d<HingeLaw<Plane>>;
  static constexpr const char* type = "quartic_hinge";

  HingeElement2d(std::vector<int> nodes, const beam::Chord2d& chord, HingeLaw<Plane> law,
                 Eigen::Vector2d x1, bool subdivide, beam::GeometricRefinement geometric = {})
      : Base(std::move(nodes), chord, std::move(law)),
        x1_(x1),
        subdivide_(subdivide),
        geometric_(geometric) {}

  /// Bending moment of eq. 3.49 at x for chord forces f and the elastic shape (qe, t):
  /// M(x) = (M2 − M1)/2 + (M1 + M2)·x/L + F·(v + v0)(x), plus the member loads' span
  /// moment at the trial (it peaks inside the member).
  double moment(const Eigen::Vector3d& f, const Eigen::Vector3d& qe, double t, double x) const {
    const auto& q = local().elastic();
    return beam::quartic2d_moment(q.length(), f, {qe(0), qe(1), t}, q.imperfection(), x) +
           span_moment(x);
  }

  /// The most plastic section inside the span at the trial (eq. 3.50): {x, φ}; φ < 0 when
  /// the largest |M| is at an end (the end hinges take care of those).
  std::pair<double, double> most_plastic_section() const {
    const auto& law = local();
    const double L = law.elastic().length();
    const Eigen::Vector3d f = law.trial_force(), qe = law.trial_elastic_displacement();
    const double t = law.elastic().trial_t();
    constexpr int n = 200;
    auto phi = [&](double x) { return law.surface().value(f(2), 0.0, moment(f, qe, t, x)); };
    int best = 0;
    double top = -1.0;
    for (int k = 0; k <= n; ++k) {
      const double value = phi(-0.5 * L + L * k / n);
      if (value > top) {
        top = value;
        best = k;
      }
    }
    if (best <= 1 || best >= n - 1) return {0.0, -1.0};
    // The polynomial's maximum: golden-section search in the bracketing samples.
    double a = -0.5 * L + L * (best - 1) / n, b = -0.5 * L + L * (best + 1) / n;
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    for (int it = 0; it < 60; ++it) {
      const double c = b - g * (b - a), d = a + g * (b - a);
      (phi(c) > phi(d) ? b : a) = phi(c) > phi(d) ? d : c;
    }
    const double x = 0.5 * (a + b);
    return {x, phi(x)};
  }

  Refinement refine(RefinementContext& ctx) override {
    if (subdivide_) {
      const auto [xd, phi] = most_plastic_section();
      if (phi >= 1.0) return split(ctx, xd, phi);
    }
    const auto& law = local();
    if (!geometric_.may_split(law.elastic().length()) || !law.hinge_free()) return {};
    const double angle = chord().angle() + trial_rotation();
    const beam::QuarticIndicator indicator = beam::quartic2d_geometric_indicator(
        law.elastic(), law.trial_elastic_displacement(), law.elastic().trial_t(),
        {&member_loads(), member_loads().trial_value(), angle});
    double share = -1.0;
    if (!beam::geometric_split_2d(geometric_, ctx, nodes(), indicator, angle, share)) return {};
    Refinement r = divide(ctx, 0.0, subdivide_, true);
    r.log.push_back(beam::geometric_split_note_2d(geometric_, indicator.eta, share,
                                                  0.5 * law.elastic().length()));
    r.reason = beam::kGeometricReason;
    return r;
  }

  /// Split at chord abscissa xd (x ∈ (−L/2, L/2)) from the committed state (3.4.1.2).
  Refinement split(RefinementContext& ctx, double xd, double phi) {
    Refinement r = divide(ctx, xd, false, false);
    const double L = local().elastic().length();
    r.log.push_back(plastic_split_note(phi, (xd + 0.5 * L) / L, ""));
    return r;
  }

  /// The two children at xd from the committed state; `children_subdivide` their plastic
  /// subdivision; `start_from_shape`: each child's t starts from its part of the parent's
  /// shape (geometric splits, where t = 0 may lead to another root of eq. 2.26).
  Refinement divide(RefinementContext& ctx, double xd, bool children_subdivide,
                    bool start_from_shape) {
    const auto& law = local();
    const auto& quartic = law.elastic();
    const double L = quartic.length();
    const int n1 = nodes()[0], n2 = nodes()[1];
    const beam::Chord2dState st = beam::committed_chord_state(ctx, *this);
    const Eigen::Vector3d qe = law.committed_elastic_displacement();
    const Eigen::Vector3d qp = law.committed_plastic_displacement();
    // The parent at the last equilibrium, its plastic elongation spread along the length.
    const beam::Quartic2dSubdivision parent =
        beam::committed_parent(ctx, *this, st, x1_, quartic, qe, quartic.committed_t(), qp(2));
    const Eigen::Vector2d p0 = parent.initial_point(xd);
    const double frac = (xd + 0.5 * L) / L;
    const Vector dn = parent.node_displacement(xd);
    const Vector vel = (1 - frac) * ctx.velocities(n1) + frac * ctx.velocities(n2);
    const Vector acc = (1 - frac) * ctx.accelerations(n1) + frac * ctx.accelerations(n2);
    const int nn = ctx.add_node(Eigen::Vector3d(p0.x(), p0.y(), 0.0), dn, vel, acc);

    // Children: imperfections of the parent's initial shape over each child's chord.
    auto child = [&](int a, int b, double xa, double xb, std::array<int, 2> suppression,
                     std::array<bool, 2> plastic, Eigen::Vector3d child_qp) {
      const beam::QuarticChild2d geometry = parent.child(xa, xb);
      const beam::Chord2d& chord_c = geometry.chord;
      beam::Quartic2d child_quartic(quartic.section(), chord_c.length(), geometry.imperfection);
      if (start_from_shape)
        child_quartic.start_from(beam::quartic2d_part_midside(parent, geometry, xa, xb));
      auto e = std::make_unique<HingeElement2d>(
          std::vector<int>{a, b}, chord_c, law.child_law(std::move(child_quartic), suppression),
          geometry.start, children_subdivide, geometric_);
      const Vector da = ctx.displacements(a), db = ctx.displacements(b);
      beam::Vector6d uc;
      uc << da.head<3>(), db.head<3>();
      // The plastic part, then the state at the chord displacements of the last equilibrium.
      e->take_member_loads(member_loads(), (xa + 0.5 * L) / L, (xb + 0.5 * L) / L);
      e->local().set_plastic_state(child_qp, plastic, law.committed_steps());
      e->adopt(uc, committed_rotation());
      return e;
    };
    const auto& sup = law.options().suppression;
    const auto hinges = law.committed_hinges();
    Refinement r;
    r.elements.push_back({type, child(n1, nn, -0.5 * L, xd, {sup[0], 0}, {hinges[0], false},
                                      Eigen::Vector3d(qp(0), 0.0, qp(2) * frac))});
    r.elements.push_back({type, child(nn, n2, xd, 0.5 * L, {1, sup[1]}, {false, hinges[1]},
                                      Eigen::Vector3d(0.0, qp(1), qp(2) * (1 - frac)))});
    return r;
  }

 private:
  Eigen::Vector2d x1_;  ///< initial position of end 1
  bool subdivide_;
  beam::GeometricRefinement geometric_;
};

}  // namespace chord::quartic_hinge
