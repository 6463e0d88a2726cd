// Unit tests of the joint curves (plugins/joint_curves) and the 2D joint element
// (plugins/joint): the asymmetric cyclic curve driven through cycles that visit every branch
// (hand values from the rules of docs/derivations/joint-curves.md), the gap curve, and the
// 2D joint's kinematics (eq. 5.2) and tangent (eq. 5.4, checked by finite differences).

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <numbers>
#include <utility>

#include <chord_joint/joint2d.hpp>
#include <chord_joint/joint3d.hpp>
#include <chord_joint_curves/joint_curves.hpp>

namespace {

using chord::JointCurveResponse;
using chord::Matrix;
using chord::Vector;
using namespace chord::joint_curves;

/// Drive a curve to total deformation `d` (from the committed `from`) and commit.
JointCurveResponse step(chord::JointCurve& c, double& at, double d) {
  const JointCurveResponse r = c.trial(d - at);
  c.commit();
  at = d;
  return r;
}

// Positive quadrant: k1 = 100, f1 = 10 (d1 = 0.1), k2 = 10, f2 = 12 (d2 = 0.3), k3 = 1.
// Negative quadrant: k1 = 50, f1 = 5 (d1 = 0.1), k2 = 5, f2 = 6 (d2 = 0.3), k3 = 0.5.
AsymmetricCyclicCurve test_curve() {
  return AsymmetricCyclicCurve(Envelope{100.0, 10.0, 10.0, 0.3, 1.0},
                               Envelope{50.0, 5.0, 5.0, 0.3, 0.5});
}

TEST(AsymmetricCyclicCurve, VirginEnvelopeHasItsThreeLinesInEachQuadrant) {
  AsymmetricCyclicCurve c = test_curve();
  double at = 0.0;
  auto r = step(c, at, 0.05);  // first line: 100 * 0.05
  EXPECT_DOUBLE_EQ(r.force, 5.0);
  EXPECT_DOUBLE_EQ(r.tangent, 100.0);
  r = step(c, at, 0.2);  // second line: 10 + 10 (0.2 - 0.1)
  EXPECT_DOUBLE_EQ(r.force, 11.0);
  EXPECT_DOUBLE_EQ(r.tangent, 10.0);
  r = step(c, at, 0.5);  // third line: 12 + 1 (0.5 - 0.3)
  EXPECT_DOUBLE_EQ(r.force, 12.2);
  EXPECT_DOUBLE_EQ(r.tangent, 1.0);

  AsymmetricCyclicCurve n = test_curve();
  at = 0.0;
  r = step(n, at, -0.06);  // first line: 50 * -0.06
  EXPECT_DOUBLE_EQ(r.force, -3.0);
  EXPECT_DOUBLE_EQ(r.tangent, 50.0);
  r = step(n, at, -0.2);  // second line: -(5 + 5 (0.2 - 0.1))
  EXPECT_DOUBLE_EQ(r.force, -5.5);
  EXPECT_DOUBLE_EQ(r.tangent, 5.0);
  r = step(n, at, -0.6);  // third line: -(6 + 0.5 (0.6 - 0.3))
  EXPECT_DOUBLE_EQ(r.force, -6.15);
  EXPECT_DOUBLE_EQ(r.tangent, 0.5);
}

TEST(AsymmetricCyclicCurve, CyclesFollowElasticUnloadingAndTheBoundingLines) {
  AsymmetricCyclicCurve c = test_curve();
  double at = 0.0;
  step(c, at, 0.2);
  step(c, at, 0.5);  // on the third positive line at 12.2
  // Unloading in the positive quadrant: elastic with k1+ = 100.
  auto r = step(c, at, 0.45);
  EXPECT_NEAR(r.force, 12.2 - 100.0 * 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 100.0);
  // Through zero (at 0.45 - 0.072) and on with k1- = 50 until the negative bounding line,
  // extended along its second line: -(5 + 5 (-0.3 - 0.1)) = -3 at d = 0.3.
  r = step(c, at, 0.3);
  EXPECT_NEAR(r.force, -3.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 5.0);
  // Along the negative bound into its third line.
  r = step(c, at, -0.2);
  EXPECT_NEAR(r.force, -5.5, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 5.0);
  r = step(c, at, -0.6);
  EXPECT_NEAR(r.force, -6.15, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 0.5);
  // Reloading in the negative quadrant: elastic with k1- = 50.
  r = step(c, at, -0.5);
  EXPECT_NEAR(r.force, -6.15 + 50.0 * 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 50.0);
  // Through zero and on with k1+ until the positive bound: 10 + 10 (-0.3 - 0.1) = 6.
  r = step(c, at, -0.3);
  EXPECT_NEAR(r.force, 6.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 10.0);
  // Far negative: the negative third line, -(6 + 0.5 (1.5 - 0.3)) = -6.6.
  r = step(c, at, -1.5);
  EXPECT_NEAR(r.force, -6.6, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 0.5);
  // Reloading to d = -1.2: the positive bound is 10 + 10 (-1.2 - 0.1) = -3 < 0 there, so
  // the force is held at zero (the bound never pulls the force negative).
  r = step(c, at, -1.2);
  EXPECT_NEAR(r.force, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 0.0);
  // ... and it leaves zero on the positive bound once that is positive (d > -0.9).
  r = step(c, at, -0.8);
  EXPECT_NEAR(r.force, 1.0, 1e-12);
  EXPECT_DOUBLE_EQ(r.tangent, 10.0);
}

TEST(AsymmetricCyclicCurve, TrialsStartFromTheCommittedStateAndRevert) {
  AsymmetricCyclicCurve c = test_curve();
  double at = 0.0;
  step(c, at, 0.2);       // 11 on the second line
  auto r = c.trial(0.3);  // would be 12.2 on the third line
  EXPECT_DOUBLE_EQ(r.force, 12.2);
  r = c.trial(-0.01);  // a new trial from the committed 0.2, not from 0.5
  EXPECT_NEAR(r.force, 10.0, 1e-12);
  c.revert();
  r = c.trial(0.0);
  EXPECT_DOUBLE_EQ(r.force, 11.0);
  auto copy = c.fresh_copy();  // virgin
  EXPECT_DOUBLE_EQ(copy->trial(0.05).force, 5.0);
}

TEST(GapCurve, FreeUntilTheGapClosesThenStiffAndFreeAgainOnTheWayBack) {
  AsymmetricCyclicCurve c = gap_curve(0.5, 1000.0, "both");
  double at = 0.0;
  auto r = step(c, at, 0.3);
  EXPECT_DOUBLE_EQ(r.force, 0.0);
  EXPECT_DOUBLE_EQ(r.tangent, 0.0);
  r = step(c, at, 0.6);
  EXPECT_NEAR(r.force, 100.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.tangent, 1000.0);
  r = step(c, at, 0.2);  // contact lost: back to zero force
  EXPECT_DOUBLE_EQ(r.force, 0.0);
  EXPECT_DOUBLE_EQ(r.tangent, 0.0);
  r = step(c, at, -0.7);  // the other side of the gap
  EXPECT_NEAR(r.force, -200.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.tangent, 1000.0);

  AsymmetricCyclicCurve one_sided = gap_curve(0.5, 1000.0, "positive");
  at = 0.0;
  EXPECT_DOUBLE_EQ(step(one_sided, at, -2.0).force, 0.0);
  EXPECT_NEAR(step(one_sided, at, 0.7).force, 200.0, 1e-9);
}

TEST(LinearCurve, ForceIsStiffnessTimesTotalDeformation) {
  LinearCurve c(7.0);
  double at = 0.0;
  step(c, at, 0.5);
  const auto r = c.trial(0.25);
  EXPECT_DOUBLE_EQ(r.force, 7.0 * 0.75);
  EXPECT_DOUBLE_EQ(r.tangent, 7.0);
}

// ---------------------------------------------------------------------------------------------
// 2D joint element

std::unique_ptr<chord::joint::Joint2d> make_joint(double angle) {
  chord::joint::JointCurves2d curves{
      std::make_unique<LinearCurve>(3.0e3), std::make_unique<LinearCurve>(2.0e3),
      std::make_unique<AsymmetricCyclicCurve>(Envelope{500.0, 5.0, 50.0, 0.2, 5.0},
                                              Envelope{400.0, 4.0, 40.0, 0.2, 4.0})};
  return std::make_unique<chord::joint::Joint2d>(std::vector<int>{0, 1}, angle, std::move(curves));
}

chord::ElementResponse compute(chord::joint::Joint2d& j, const Vector& total, bool tangent) {
  chord::ElementResponse r;
  const Vector zero = Vector::Zero(6);
  j.compute(chord::ElementTrial{total, zero, nullptr, tangent}, r);
  return r;
}

TEST(Joint2d, RigidBodyMotionGivesNoLocalDeformationOrForce) {
  auto j = make_joint(0.4);
  // Both nodes at (2, 1), rotated by 1.1 rad about the origin and translated.
  const double a = 1.1;
  const Eigen::Vector2d x(2.0, 1.0);
  const Eigen::Vector2d moved = Eigen::Rotation2Dd(a) * x + Eigen::Vector2d(0.3, -0.2);
  Vector g(6);
  g << moved - x, a, moved - x, a;
  EXPECT_LT(j->local_displacements(g).norm(), 1e-14);
  EXPECT_LT(compute(*j, g, false).force.norm(), 1e-10);
}

TEST(Joint2d, LocalDisplacementsFollowNodeOnesRotation) {
  auto j = make_joint(0.0);
  // Node 2 moved 0.01 along global Y with node 1 rotated by 90 degrees: that is along the
  // rotated local x axis (eq. 5.2 with ρ' = π/2): u = 0.01, v = 0.
  Vector g(6);
  g << 0.0, 0.0, std::numbers::pi / 2, 0.0, 0.01, std::numbers::pi / 2 + 0.003;
  const Eigen::Vector3d l = j->local_displacements(g);
  EXPECT_NEAR(l[0], 0.01, 1e-15);
  EXPECT_NEAR(l[1], 0.0, 1e-15);
  EXPECT_NEAR(l[2], 0.003, 1e-15);
}

TEST(Joint2d, TangentMatchesFiniteDifferencesOfTheForcesWithLargeRotation) {
  auto j = make_joint(0.7);
  Vector g(6);
  g << 0.01, -0.02, 0.9, 0.03, 0.015, 0.95;  // large rotation, all local freedoms loaded
  // Commit a state on the rotational curve's second line first, so the tangent there is k2.
  compute(*j, g, true);
  j->commit();
  g[5] += 0.01;
  g[3] += 0.002;
  const chord::ElementResponse r = compute(*j, g, true);
  ASSERT_EQ(r.stiffness.rows(), 6);
  Matrix fd(6, 6);
  const double h = 1e-7;
  for (int c = 0; c < 6; ++c) {
    Vector gp = g, gm = g;
    gp[c] += h;
    gm[c] -= h;
    fd.col(c) = (compute(*j, gp, false).force - compute(*j, gm, false).force) / (2 * h);
  }
  EXPECT_LT((r.stiffness - fd).norm() / fd.norm(), 1e-6) << r.stiffness << "\n\n" << fd;
  // Symmetric, as the thesis form T k Tᵀ + Σ G f is.
  EXPECT_LT((r.stiffness - r.stiffness.transpose()).norm(), 1e-9 * r.stiffness.norm());
}

TEST(Joint2d, GlobalForcesAreInEquilibriumAndRevertRestoresTheCommittedState) {
  auto j = make_joint(0.2);
  Vector g(6);
  g << 0.0, 0.0, 0.3, 0.01, 0.02, 0.35;
  const Vector f = compute(*j, g, false).force;
  // Equal and opposite translational forces; moments balance with the forces' lever arm
  // (node 2 has moved relative to node 1).
  EXPECT_NEAR(f[0] + f[3], 0.0, 1e-9);
  EXPECT_NEAR(f[1] + f[4], 0.0, 1e-9);
  const double moment = f[2] + f[5] + (g[3] - g[0]) * f[4] - (g[4] - g[1]) * f[3];
  EXPECT_NEAR(moment, 0.0, 1e-9);
  j->commit();
  const auto before = j->report();
  Vector g2 = g;
  g2[5] += 0.5;
  compute(*j, g2, true);
  j->revert();
  EXPECT_EQ(j->report(), before);
}

// ---------------------------------------------------------------------------------------------
// 3D joint element (thesis 5.2, Appendix A.2)

using chord::joint::Joint3dState;
using chord::joint::Vector12d;

/// A committed state away from the initial one: a general triad at node 1, node 2's bending
/// vectors twisted by 0.3 rad about x, a relative translation and committed rotations.
Joint3dState general_state() {
  Joint3dState s;
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, -1).normalized()).toRotationMatrix();
  s.x = R.col(0);
  s.y = R.col(1);
  s.z = R.col(2);
  const Eigen::Matrix3d twist = Eigen::AngleAxisd(0.3, s.x).toRotationMatrix();
  s.y2 = twist * s.y;
  s.z2 = twist * s.z;
  s.d = Eigen::Vector3d(0.01, -0.02, 0.015);
  s.local << s.x.dot(s.d), s.y.dot(s.d), s.z.dot(s.d), 0.3, 0.02, -0.04;
  return s;
}

Vector12d general_increment() {
  Vector12d g;
  g << 0.003, -0.002, 0.004, 0.05, -0.03, 0.02, -0.001, 0.005, 0.002, -0.04, 0.06, 0.03;
  return g;
}

TEST(Joint3d, TAndGMatchFiniteDifferencesOfTheLocalDisplacements) {
  const Joint3dState c = general_state();
  const Vector12d g = general_increment();
  const auto k = chord::joint::joint3d_kinematics(c, g);
  const double h = 1e-6;
  Eigen::Matrix<double, 12, 6> T_fd;
  std::array<Eigen::Matrix<double, 12, 12>, 6> G_fd;
  for (int j = 0; j < 12; ++j) {
    Vector12d gp = g, gm = g;
    gp[j] += h;
    gm[j] -= h;
    const auto kp = chord::joint::joint3d_kinematics(c, gp);
    const auto km = chord::joint::joint3d_kinematics(c, gm);
    T_fd.row(j) = ((kp.local - km.local) / (2 * h)).transpose();
    for (std::size_t i = 0; i < 6; ++i)
      G_fd[i].col(j) =
          (kp.T.col(static_cast<Eigen::Index>(i)) - km.T.col(static_cast<Eigen::Index>(i))) /
          (2 * h);
  }
  EXPECT_LT((k.T - T_fd).norm() / T_fd.norm(), 1e-8) << k.T << "\n\n" << T_fd;
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_LT((k.G[i] - G_fd[i]).norm(), 1e-7 * (1.0 + G_fd[i].norm())) << "G_" << i;
    EXPECT_LT((k.G[i] - k.G[i].transpose()).norm(), 1e-12 * (1.0 + k.G[i].norm()));
  }
}

TEST(Joint3d, RigidBodyMotionLeavesTheLocalDisplacementsUnchanged) {
  const Joint3dState c = general_state();
  Vector12d g = Vector12d::Zero();
  const Eigen::Vector3d w(0.4, -0.9, 0.6);  // a large rotation increment, 1.15 rad
  const Eigen::Vector3d t(0.2, 0.1, -0.3);
  g.segment<3>(3) = w;
  g.segment<3>(9) = w;
  g.segment<3>(0) = t;
  // Node 2 sits at d from node 1: the rigid motion carries it to t + R d.
  g.segment<3>(6) = t + (chord::beam::rotation_matrix(w) - Eigen::Matrix3d::Identity()) * c.d;
  const auto k = chord::joint::joint3d_kinematics(c, g);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(k.local[i], c.local[i], 1e-14) << i;
}

TEST(Joint3d, RelativeRotationsAboutEachLocalAxisAreMeasuredSeparately) {
  Joint3dState c;  // initial: axes = global, node 2's = node 1's
  for (int axis = 0; axis < 3; ++axis) {
    Vector12d g = Vector12d::Zero();
    Eigen::Vector3d w = Eigen::Vector3d::Zero();
    w[axis] = 0.01;
    g.segment<3>(9) = w;  // node 2 turns about local axis `axis`
    const auto k = chord::joint::joint3d_kinematics(c, g);
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(k.local[3 + i], i == axis ? std::sin(0.01) : 0.0, 1e-12)
          << "axis " << axis << " component " << i;
  }
  // Node 1 turning the other way gives the opposite relative rotation.
  Vector12d g = Vector12d::Zero();
  g[4] = 0.01;  // node 1 about y
  EXPECT_NEAR(chord::joint::joint3d_kinematics(c, g).local[4], -std::sin(0.01), 1e-12);
}

TEST(Joint3d, TangentMatchesFiniteDifferencesAndCommitResetsNodeTwosVectors) {
  chord::joint::JointCurves3d curves{
      std::make_unique<LinearCurve>(3.0e3),
      std::make_unique<LinearCurve>(2.0e3),
      std::make_unique<LinearCurve>(1.0e3),
      std::make_unique<LinearCurve>(50.0),
      std::make_unique<AsymmetricCyclicCurve>(Envelope{500.0, 5.0, 50.0, 0.2, 5.0},
                                              Envelope{400.0, 4.0, 40.0, 0.2, 4.0}),
      std::make_unique<LinearCurve>(70.0)};
  const Joint3dState c = general_state();
  chord::joint::Joint3d j({0, 1}, c.x, c.y, std::move(curves));
  auto compute3 = [&](const Vector12d& g, bool tangent) {
    chord::ElementResponse r;
    const Vector total = Vector::Zero(12);
    j.compute(chord::ElementTrial{total, g, nullptr, tangent}, r);
    return r;
  };
  // Take a first step and commit, so the state is general (twist, bending, d ≠ 0).
  Vector12d g0 = general_increment();
  compute3(g0, true);
  j.commit();
  const Joint3dState& s = j.committed_state();
  EXPECT_NEAR(s.y2.dot(s.x), 0.0, 1e-14);
  EXPECT_NEAR(s.z2.dot(s.x), 0.0, 1e-14);
  EXPECT_NEAR(s.x.cross(s.y).dot(s.z), 1.0, 1e-14);
  EXPECT_GT(std::abs(s.local[3]), 0.01);  // twisted, and bent:
  EXPECT_GT(std::abs(s.local[4]), 0.01);
  // At zero increment the rotations are exactly the committed ones.
  compute3(Vector12d::Zero(), false);
  j.commit();
  EXPECT_NEAR((j.committed_state().local - s.local).norm(), 0.0, 1e-14);

  const Vector12d g = 0.5 * general_increment();
  const chord::ElementResponse r = compute3(g, true);
  Eigen::Matrix<double, 12, 12> fd;
  const double h = 1e-7;
  for (int col = 0; col < 12; ++col) {
    Vector12d gp = g, gm = g;
    gp[col] += h;
    gm[col] -= h;
    fd.col(col) = (compute3(gp, false).force - compute3(gm, false).force) / (2 * h);
  }
  EXPECT_LT((r.stiffness - fd).norm() / fd.norm(), 1e-6) << r.stiffness << "\n\n" << fd;
}

}  // namespace
