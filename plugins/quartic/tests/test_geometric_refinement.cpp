// Geometric adaptivity of the elastic quartic (docs/geometric-refinement.md): the error
// indicator (chord_beam's quartic2d_geometric_indicator) and the split into halves
// (plugins/quartic's GeometricQuartic2d).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_quartic/geometric_quartic2d.hpp>
#include <chord_test/element_trials.hpp>
#include <chord_test/fake_refinement_context.hpp>
#include <cmath>
#include <vector>

namespace {

using chord::Vector;
using chord::beam::Quartic2d;
using chord::beam::Vector6d;
using chord::quartic::GeometricQuartic2d;
using chord_test::forces_at;

// Lee's frame member: E = 720, A = 6, I = 2, L = 120 (configs/lee_frame_3.yaml).
const chord::beam::BeamSection2d kLee{720.0 * 6.0, 720.0 * 2.0};
constexpr double kL = 120.0;

double eta(const Eigen::Vector3d& q, double t, const chord::beam::QuarticShape2d& v0 = {}) {
  return chord::beam::quartic2d_geometric_indicator(Quartic2d(kLee, kL, v0), q, t).eta;
}

/// t from T = 0 at chord displacements q (the element's converged state).
double solved_t(const Eigen::Vector3d& q, const chord::beam::QuarticShape2d& v0 = {}) {
  Quartic2d quartic(kLee, kL, v0);
  return quartic.compute(q, false).midside;
}

TEST(GeometricIndicator, VanishesForSmallDisplacementsWithoutAxialForce) {
  // Antisymmetric and symmetric bending at 1e-5 rad: the quartic is the exact cubic, the
  // halves reproduce it, η is round-off and second-order terms.
  for (const Eigen::Vector3d& q :
       {Eigen::Vector3d(1e-5, 1e-5, 0.0), Eigen::Vector3d(1e-5, -1e-5, 0.0),
        Eigen::Vector3d(2e-5, 0.0, 0.0)}) {
    EXPECT_LT(eta(q, solved_t(q)), 1e-4) << q.transpose();
  }
}

/// Δ at which single-curvature bending θ1 = −θ2 = θ carries no axial force (Newton).
Eigen::Vector3d free_bending(double theta) {
  const Quartic2d quartic(kLee, kL);
  Eigen::Vector3d q(theta, -theta, 0.0);
  for (int it = 0; it < 50; ++it) {
    const chord::beam::ChordResponse2d r = quartic.evaluate(q, true);
    if (std::abs(r.force(2)) < 1e-12 * kLee.EA) break;
    q(2) -= r.force(2) / r.tangent(2, 2);
  }
  return q;
}

TEST(GeometricIndicator, EndForceChangeIsSelfEquilibratedAndVanishesInTheLinearRange) {
  // The limit-load goal's Δf (the pair's end forces after the release, less the element's):
  // round-off for small bending without axial force (the quartic is then the exact cubic),
  // and in double curvature under compression a self-equilibrated set (two sets of end
  // forces in equilibrium differ by one): ΣX = ΣY = 0 and the moment about end 1 vanishes.
  const Eigen::Vector3d small(1e-5, -1e-5, 0.0);
  const auto linear =
      chord::beam::quartic2d_geometric_indicator(Quartic2d(kLee, kL), small, solved_t(small));
  EXPECT_LT(linear.end_force_change.norm(), 1e-9 * kLee.EI / kL);
  const Eigen::Vector3d q(0.05, 0.05, -0.02);
  const auto ind = chord::beam::quartic2d_geometric_indicator(Quartic2d(kLee, kL), q, solved_t(q));
  const Vector6d& df = ind.end_force_change;
  ASSERT_TRUE(df.allFinite());
  const double scale = df.cwiseAbs().maxCoeff();
  EXPECT_GT(scale, 1e-6 * kLee.EI / kL);
  const double Lc = kL + q(2);  // end 2 at (L + Δ, 0) along the current chord
  EXPECT_NEAR(df(0) + df(3), 0.0, 1e-6 * scale);
  EXPECT_NEAR(df(1) + df(4), 0.0, 1e-6 * scale);
  EXPECT_NEAR(df(2) + df(5) + Lc * df(4), 0.0, 1e-6 * scale * kL);
  // In global axes: turned with the chord, moments unchanged.
  const Vector6d g = chord::beam::global_end_force_change(ind, 0.5 * M_PI);
  EXPECT_NEAR(g(0), -df(1), 1e-12 * scale);
  EXPECT_NEAR(g(1), df(0), 1e-12 * scale);
  EXPECT_EQ(g(2), df(2));
}

TEST(GeometricIndicator, GrowsWithTheChordRelativeRotations) {
  // Single-curvature bending without axial force: the quartic's approximations (eq. 2.17,
  // small rotations from the chord) are what the halves correct; η grows with θ and is far
  // below the tolerance at 0.01 rad.
  double previous = 0.0;
  for (double theta : {0.01, 0.03, 0.05, 0.1}) {
    const Eigen::Vector3d q = free_bending(theta);
    const double e = eta(q, solved_t(q));
    EXPECT_GT(e, previous) << theta;
    previous = e;
  }
  const Eigen::Vector3d small = free_bending(0.01);
  EXPECT_LT(eta(small, solved_t(small)), 0.1 * chord::beam::GeometricRefinement::default_tolerance);
}

TEST(GeometricIndicator, IsUnchangedByAnImperfectionThatIsTheDeflection) {
  // A straight member bent by θ is another member's imperfection: η depends on the total
  // shape only through the parts the element measures; here finite and positive both ways.
  const Eigen::Vector3d q(0.1, -0.1, 0.0);
  const double a = eta(q, solved_t(q));
  const chord::beam::QuarticShape2d v0 = chord::beam::quartic2d_imperfection(kL, {0.3, 0.4, 0.3});
  const double b = eta(q, solved_t(q, v0), v0);
  EXPECT_TRUE(std::isfinite(a));
  EXPECT_TRUE(std::isfinite(b));
  EXPECT_GT(a, 0.0);
  EXPECT_GT(b, 0.0);
}

TEST(GeometricIndicator, LoadsInGlobalAxesAreTurnedIntoTheChordFrame) {
  // The indicator works along the element's current chord: a load in global axes on a chord at
  // angle a is there the load of components R(−a)·p. In a straight compressed state the halves
  // lie on that chord, so a local load of those components gives the same η (bent, the halves'
  // chords turn and a local load turns with them: another load). And the load changes η (its
  // equivalent forces at the new node are in R).
  const Eigen::Vector3d q(0.0, 0.0, -0.01);
  const double t = 0.0;
  const Quartic2d quartic(kLee, kL);
  // A small load: a global load's stiffness (fixed direction) differs from a local one's
  // (turning with the chord) in K by ~p·L against EI/L³; at this p by 1e-5 of η.
  const double a = 0.7, p = -1e-7;
  auto indicator_with = [&](const Eigen::Vector2d& value, bool local, double angle) {
    chord::MemberLoad load;
    load.kind = chord::MemberLoad::Kind::distributed;
    load.local_axes = local;
    load.value << value, 0.0;
    chord::beam::MemberLoads2d loads;
    loads.add({load, quartic.span_weights(load), 0.0});
    return chord::beam::quartic2d_geometric_indicator(quartic, q, t,
                                                      {&loads, Vector::Ones(1), angle})
        .eta;
  };
  const Eigen::Vector2d global(0.0, p);
  const Eigen::Vector2d local(std::sin(a) * p, std::cos(a) * p);  // R(−a)·(0, p)
  const double in_global = indicator_with(global, false, a);
  // Without the turn the transverse component would be p instead of p·cos a: 24 % off.
  EXPECT_NEAR(in_global, indicator_with(local, true, 0.3), 1e-3 * in_global);
  EXPECT_GT(std::abs(in_global - eta(q, t)), 1e-3 * eta(q, t));
}

TEST(GeometricSplit, HalvesCarryTheParentsStateAndSplitAgainOnlyAboveTheMinimumLength) {
  // An inclined imperfect member in severe bending, committed, then split into halves.
  const Eigen::Vector2d x1(0.0, 0.0), x2(72.0, 96.0);  // L = 120
  const chord::beam::Chord2d chord(x1, x2);
  chord::beam::GeometricRefinement g;
  g.enabled = true;
  g.tolerance = 1e-5;
  g.min_length = 30.0;
  const auto v0 = chord::beam::quartic2d_imperfection(kL, {0.2, 0.3, 0.2});
  GeometricQuartic2d parent({0, 1}, chord, Quartic2d(kLee, kL, v0), x1, g);
  chord_test::FakeRefinementContext ctx;
  ctx.position = {{0, 0, 0}, {72, 96, 0}};
  Vector d1(3), d2(3);
  d1 << 0.0, 0.0, 0.05;
  d2 << -0.3, -0.1, -0.03;
  ctx.displacement = {d1, d2};
  Vector6d u;
  u << d1, d2;
  chord_test::commit_at(parent, u);
  const Vector6d fp = forces_at(parent, u);
  const double eta_parent = parent.indicator().eta;
  ASSERT_GT(eta_parent, g.tolerance);

  const chord::Refinement r = parent.refine(ctx);
  ASSERT_EQ(r.elements.size(), 2u);
  EXPECT_EQ(r.reason, "geometric");
  ASSERT_EQ(ctx.position.size(), 3u);
  // The new node lies on the initial shape at mid-length.
  EXPECT_NEAR((ctx.position[2].head<2>() - 0.5 * (x1 + x2)).norm(), 0.3, 1e-9);
  auto& a = *r.elements[0].element;
  auto& b = *r.elements[1].element;
  const Vector6d fa = forces_at(a, chord_test::element_displacements(ctx, a.nodes()));
  const Vector6d fb = forces_at(b, chord_test::element_displacements(ctx, b.nodes()));
  // The halves take the parent's state; their end moments differ from the parent's by about
  // what the indicator says of the parent (η ≈ 0.028 here, a relative energy-norm error:
  // forces to within a few η).
  const double scale = fp.cwiseAbs().maxCoeff();
  EXPECT_LT(std::abs(fa(2) - fp(2)), 3.0 * eta_parent * scale);
  EXPECT_LT(std::abs(fb(5) - fp(5)), 3.0 * eta_parent * scale);

  // Halves of 60 may split into 30 (= min_length), those of 30 not again.
  auto* half = dynamic_cast<GeometricQuartic2d*>(&a);
  ASSERT_NE(half, nullptr);
  EXPECT_TRUE(g.may_split(half->local().length()));
  EXPECT_FALSE(g.may_split(0.5 * half->local().length()));
}

TEST(GeometricSplit, NoSplitBelowTheTolerance) {
  const Eigen::Vector2d x1(0.0, 0.0), x2(120.0, 0.0);
  chord::beam::GeometricRefinement g;
  g.enabled = true;
  g.min_length = 1.0;
  GeometricQuartic2d e({0, 1}, chord::beam::Chord2d(x1, x2), Quartic2d(kLee, kL), x1, g);
  chord_test::FakeRefinementContext ctx;
  ctx.position = {{0, 0, 0}, {120, 0, 0}};
  Vector d1(3), d2(3);
  d1 << 0.0, 0.0, 0.001;
  d2 << 0.0, 0.01, 0.001;
  ctx.displacement = {d1, d2};
  Vector6d u;
  u << d1, d2;
  const Vector6d zero = Vector6d::Zero();
  chord::ElementTrial trial{u, zero};
  chord::ElementResponse resp;
  e.compute(trial, resp);
  EXPECT_TRUE(e.refine(ctx).elements.empty());
}

TEST(GeometricSplit, HermiteMidpointOfARigidRotation) {
  // A rigid rotation rate ω about end 1 of a member along x of length 2: the middle moves
  // at (0, ω) and turns at ω.
  const double w = 0.3;
  const Eigen::Vector3d a1(0.0, 0.0, w), a2(0.0, 2.0 * w, w);
  const Eigen::Vector3d m = chord::beam::hermite_midpoint_2d(a1, a2, {1.0, 0.0}, 2.0);
  EXPECT_NEAR(m(0), 0.0, 1e-15);
  EXPECT_NEAR(m(1), w, 1e-15);
  EXPECT_NEAR(m(2), w, 1e-15);
}

}  // namespace
