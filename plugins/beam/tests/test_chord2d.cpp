// 2D chord transformations (thesis 2.1.2, eq. 2.1–2.3) against finite differences.

#include <chord/errors.hpp>
#include <chord_beam/chord2d.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace {

using chord::beam::Chord2d;
using chord::beam::Chord2dState;
using chord::beam::Matrix6d;
using chord::beam::Vector6d;

// Global displacements putting the chord at rotation ρ from the initial one, node 1
// translated by `move`, with chord displacements q = (θ1, θ2, Δ).
Vector6d configuration(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, double rho,
                       const Eigen::Vector2d& move, const Eigen::Vector3d& q) {
  const Eigen::Vector2d d0 = x2 - x1;
  const double psi = std::atan2(d0.y(), d0.x()) + rho;
  const Eigen::Vector2d x2n =
      x1 + move + (d0.norm() + q(2)) * Eigen::Vector2d(std::cos(psi), std::sin(psi));
  Vector6d u;
  u << move.x(), move.y(), rho + q(0), x2n.x() - x2.x(), x2n.y() - x2.y(), rho + q(1);
  return u;
}

// Step sizes: translations relative to the length, rotations absolute.
Vector6d steps(double L) {
  Vector6d h;
  h << 1e-5 * L, 1e-5 * L, 1e-5, 1e-5 * L, 1e-5 * L, 1e-5;
  return h;
}

struct RandomChord {
  Eigen::Vector2d x1, x2;
  Vector6d u;
  double rho;
};

RandomChord random_chord(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  RandomChord r;
  r.x1 = Eigen::Vector2d(10 * unit(rng), 10 * unit(rng));
  const double L = 1.0 + 9.0 * (unit(rng) + 1.0) / 2.0;
  const double psi = std::numbers::pi * unit(rng);
  r.x2 = r.x1 + L * Eigen::Vector2d(std::cos(psi), std::sin(psi));
  r.rho = 3.0 * unit(rng);  // large rigid rotation (within ±π of the initial chord)
  const Eigen::Vector3d q(0.2 * unit(rng), 0.2 * unit(rng), 0.05 * L * unit(rng));
  r.u = configuration(r.x1, r.x2, r.rho, Eigen::Vector2d(L * unit(rng), L * unit(rng)), q);
  return r;
}

double rel_error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).cwiseAbs().maxCoeff() / ref.cwiseAbs().maxCoeff();
}

TEST(Chord2d, InitialGeometry) {
  const Chord2d chord(Eigen::Vector2d(1, 2), Eigen::Vector2d(4, 6));
  EXPECT_DOUBLE_EQ(chord.length(), 5.0);
  EXPECT_DOUBLE_EQ(chord.angle(), std::atan2(4.0, 3.0));
  const Chord2dState st = chord.state(Vector6d::Zero());
  EXPECT_DOUBLE_EQ(st.length, 5.0);
  EXPECT_EQ(st.q, Eigen::Vector3d::Zero());
  EXPECT_THROW(Chord2d(Eigen::Vector2d(1, 1), Eigen::Vector2d(1, 1)), std::invalid_argument);
}

TEST(Chord2d, ChordDisplacementsOfKnownConfiguration) {
  // eq. 2.1: the configuration builder and the transformation agree.
  std::mt19937 rng(11);
  for (int n = 0; n < 20; ++n) {
    const RandomChord r = random_chord(rng);
    const Chord2d chord(r.x1, r.x2);
    const Chord2dState st = chord.state(r.u);
    EXPECT_NEAR(st.rotation, r.rho, 1e-12);
    EXPECT_NEAR(st.length - chord.length(), st.q(2), 1e-12 * chord.length());
  }
}

TEST(Chord2d, TransformationMatrixMatchesFiniteDifferences) {
  // T = ∂(θ1, θ2, Δ)/∂u (eq. 2.2.b) at random large-rotation configurations.
  std::mt19937 rng(1);
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    const RandomChord r = random_chord(rng);
    const Chord2d chord(r.x1, r.x2);
    const Chord2dState st = chord.state(r.u, 0.0);
    const Vector6d h = steps(chord.length());
    Eigen::Matrix<double, 6, 3> fd;
    for (int j = 0; j < 6; ++j) {
      Vector6d up = r.u, um = r.u;
      up(j) += h(j);
      um(j) -= h(j);
      fd.row(j) = ((chord.state(up, st.rotation).q - chord.state(um, st.rotation).q) / (2.0 * h(j)))
                      .transpose();
    }
    const double e = rel_error(fd, st.T);
    worst = std::max(worst, e);
    EXPECT_LT(e, 1e-6);
  }
  std::printf("[ measured ] chord2d T: worst relative FD error %.3e\n", worst);
}

TEST(Chord2d, SecondDerivativesMatchFiniteDifferences) {
  // ∂²q_k/∂u∂u (eq. 2.3.b–d) against differences of T.
  std::mt19937 rng(2);
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    const RandomChord r = random_chord(rng);
    const Chord2d chord(r.x1, r.x2);
    const Chord2dState st = chord.state(r.u);
    const Vector6d h = steps(chord.length());
    for (int k = 0; k < 3; ++k) {
      Matrix6d fd;
      for (int j = 0; j < 6; ++j) {
        Vector6d up = r.u, um = r.u;
        up(j) += h(j);
        um(j) -= h(j);
        fd.col(j) =
            (chord.state(up, st.rotation).T.col(k) - chord.state(um, st.rotation).T.col(k)) /
            (2.0 * h(j));
      }
      const double e = rel_error(fd, st.second_derivative(k));
      worst = std::max(worst, e);
      EXPECT_LT(e, 1e-6) << "k = " << k;
    }
  }
  std::printf("[ measured ] chord2d second derivatives: worst relative FD error %.3e\n", worst);
}

TEST(Chord2d, GeometricAndGlobalTangentMatchFiniteDifferencesOfGlobalForces) {
  // eq. 2.3.a: (i) fixed chord forces: d(T f)/du = geometric stiffness;
  // (ii) a linear chord law f = f0 + k q: d(T f(q(u)))/du = T k Tᵀ + G f.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_geo = 0.0, worst_full = 0.0;
  for (int n = 0; n < 50; ++n) {
    const RandomChord r = random_chord(rng);
    const Chord2d chord(r.x1, r.x2);
    const Chord2dState st = chord.state(r.u);
    const double L = chord.length();
    const Eigen::Vector3d f0(10 * L * unit(rng), 10 * L * unit(rng), 100 * unit(rng));
    Eigen::Matrix3d a = Eigen::Matrix3d::Random();
    const Eigen::Matrix3d k = 50.0 * (a * a.transpose() + Eigen::Matrix3d::Identity());
    auto law = [&](const Chord2dState& s) -> Eigen::Vector3d { return f0 + k * s.q; };
    const Vector6d h = steps(L);
    Matrix6d fd_geo, fd_full;
    for (int j = 0; j < 6; ++j) {
      Vector6d up = r.u, um = r.u;
      up(j) += h(j);
      um(j) -= h(j);
      const Chord2dState sp = chord.state(up, st.rotation), sm = chord.state(um, st.rotation);
      fd_geo.col(j) = (sp.global_force(f0) - sm.global_force(f0)) / (2.0 * h(j));
      fd_full.col(j) = (sp.global_force(law(sp)) - sm.global_force(law(sm))) / (2.0 * h(j));
    }
    const double eg = rel_error(fd_geo, st.geometric_stiffness(f0));
    const double ef = rel_error(fd_full, st.global_tangent(law(st), k));
    worst_geo = std::max(worst_geo, eg);
    worst_full = std::max(worst_full, ef);
    EXPECT_LT(eg, 1e-6);
    EXPECT_LT(ef, 1e-6);
  }
  std::printf("[ measured ] chord2d geometric stiffness FD error %.3e, full tangent %.3e\n",
              worst_geo, worst_full);
}

TEST(Chord2d, RotationTrackedContinuouslyBeyondPi) {
  // Three full turns of a rigid element in 0.5 rad steps, committing each: ρ grows
  // continuously and the chord displacements stay zero.
  const Eigen::Vector2d x1(0.3, -0.2), x2(-2.0, 1.0);
  const Chord2d chord(x1, x2);
  double committed = 0.0;
  for (int i = 1; i <= 38; ++i) {
    const double rho = 0.5 * i;
    const Vector6d u =
        configuration(x1, x2, rho, Eigen::Vector2d(1.5, -4.0), Eigen::Vector3d::Zero());
    const Chord2dState st = chord.state(u, committed);
    EXPECT_NEAR(st.rotation, rho, 1e-12);
    EXPECT_LT(st.q.cwiseAbs().maxCoeff(), 1e-12);
    committed = st.rotation;
  }
  EXPECT_GT(committed, 6.0 * std::numbers::pi);
}

TEST(Chord2d, RigidBodyMotionGivesZeroChordDisplacements) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    const RandomChord r = random_chord(rng);
    const double rho = 3.1 * unit(rng);
    const Vector6d u = configuration(r.x1, r.x2, rho, Eigen::Vector2d(5 * unit(rng), 5 * unit(rng)),
                                     Eigen::Vector3d::Zero());
    const Chord2dState st = Chord2d(r.x1, r.x2).state(u);
    EXPECT_LT(st.q.cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(Chord2d, CollapsedChordIsASolutionError) {
  const Chord2d chord(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0));
  Vector6d u = Vector6d::Zero();
  u(3) = -1.0;
  EXPECT_THROW(chord.state(u), chord::SolutionError);
  u(3) = std::nan("");
  EXPECT_THROW(chord.state(u), chord::SolutionError);
}

}  // namespace
