// Subdivision of the 2D plastic-hinge quartic (thesis 3.4.1, plugins/quartic_hinge/
// hinge_element2d.hpp): the two children built from the parent's last equilibrium reproduce
// it — same end forces at the old nodes, balanced forces at the new node — so the refined
// model is in equilibrium before the step is re-applied.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/interaction_surface.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_quartic_hinge/hinge_element2d.hpp>
#include <chord_test/element_trials.hpp>
#include <chord_test/fake_refinement_context.hpp>
#include <cmath>
#include <memory>
#include <vector>

namespace {

using chord::Vector;
using chord::beam::Vector6d;
using chord::quartic_hinge::HingeElement2d;
using chord::quartic_hinge::HingeLaw;
using chord::quartic_hinge::Plane;

TEST(HingeSubdivision, ChildrenReproduceTheParentsEquilibrium) {
  // An inclined imperfect member (rectangle 100 x 200 mm, L = 5 m, imperfection L/500) in
  // compression and bending, elastic: displacements of a deflected, rotated state.
  const double E = 2.1e11, b = 0.1, d = 0.2, A = b * d, I = b * d * d * d / 12;
  const Eigen::Vector2d x1(0.0, 0.0), x2(3.0, 4.0);
  const chord::beam::Chord2d chord(x1, x2);
  const double L = chord.length();
  const auto surface =
      std::make_shared<const chord::beam::InteractionSurface>(chord::beam::InteractionSurface::fit(
          chord::beam::PlasticSectionShape::rectangle(b, d), 2.5e8));
  const auto imperfection = chord::beam::quartic2d_imperfection(L, {0.0075, 0.01, 0.0075});
  HingeElement2d parent(
      {0, 1}, chord,
      HingeLaw<Plane>(chord::beam::Quartic2d({E * A, E * I}, L, imperfection), surface), x1, true);
  chord_test::FakeRefinementContext ctx;
  ctx.position = {{0, 0, 0}, {3, 4, 0}};
  Vector d1(3), d2(3);
  d1 << 0.0, 0.0, 0.004;
  d2 << -0.0016, -0.0019, -0.002;  // shortening with a chord rotation, end rotations
  ctx.displacement = {d1, d2};
  const Vector6d u = chord_test::element_displacements(ctx, {0, 1});
  const Vector6d fp = chord_test::forces_at(parent, u);
  chord_test::commit_at(parent, u);
  // Compression: the member pushes node 1 away from node 2 (resistance along +e at end 1).
  ASSERT_GT(fp(0) * (x2 - x1).x() + fp(1) * (x2 - x1).y(), 0.0);

  const chord::Refinement r = parent.split(ctx, -0.1 * L, 1.0);
  ASSERT_EQ(r.elements.size(), 2u);
  ASSERT_EQ(ctx.position.size(), 3u);
  auto& a = *r.elements[0].element;
  auto& c = *r.elements[1].element;
  const Vector6d fa = chord_test::forces_at(a, chord_test::element_displacements(ctx, a.nodes()));
  const Vector6d fc = chord_test::forces_at(c, chord_test::element_displacements(ctx, c.nodes()));
  // Geometry and axial strain are transferred exactly to second order (eq. 2.19), so the
  // axial forces agree closely: measured 1.8e-4 of F here; without the nonlinear axial
  // displacement the bowing term (slope² ~ 1e-5 · EA) would put ~1e-2 of F out of balance.
  // Moments: each child solves its own mid-side equilibrium (T = 0 over its span, eq. 2.26),
  // which differs from the parent's single quartic by the quartic's discretization error
  // under axial load (F = 0.37 P_E here): measured 0.9-1.9 % of the end moments; 3 % bound.
  const double F = fp.head<2>().norm(), moment_scale = std::abs(fp(2)) + std::abs(fp(5));
  EXPECT_LT((fa.head<2>() - fp.head<2>()).norm(), 1e-3 * F);
  EXPECT_LT((fc.segment<2>(3) - fp.segment<2>(3)).norm(), 1e-3 * F);
  EXPECT_LT((fa.segment<2>(3) + fc.head<2>()).norm(), 1e-3 * F);  // out of balance, new node
  EXPECT_LT(std::abs(fa(2) - fp(2)), 0.03 * moment_scale);
  EXPECT_LT(std::abs(fc(5) - fp(5)), 0.03 * moment_scale);
  EXPECT_LT(std::abs(fa(5) + fc(2)), 0.03 * moment_scale);
  // The new node lies on the parent's imperfect initial shape at 0.4 L from end 1.
  const Eigen::Vector2d e0 = (x2 - x1) / L, n0(-e0.y(), e0.x());
  const double offset = chord::beam::quartic2d_shape(L, imperfection, -0.1 * L);
  const Eigen::Vector2d expected = x1 + 0.4 * L * e0 + offset * n0;
  EXPECT_NEAR((ctx.position[2].head<2>() - expected).norm(), 0.0, 1e-12);
}

}  // namespace
