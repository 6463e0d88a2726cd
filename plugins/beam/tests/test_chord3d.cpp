// The 3D chord system with incremental large rotations (thesis 2.2.2, Appendix A.1;
// docs/derivations/chord3d.md): rotation helpers, sign conventions, rigid-body
// invariance, T and G against finite differences of the full incremental update,
// commit/reset (eq. 2.12), planar reduction to the 2D chord.

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <chord/errors.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/chord3d.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace {

using chord::beam::Chord2d;
using chord::beam::Chord3d;
using chord::beam::Chord3dIndex;
using chord::beam::Chord3dState;
using chord::beam::Matrix12d;
using chord::beam::Matrix12x6d;
using chord::beam::Matrix6d;
using chord::beam::Vector12d;
using chord::beam::Vector6d;
using Eigen::Matrix3d;
using Eigen::Vector3d;

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-300);
}

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  return scale * Vector3d(d(rng), d(rng), d(rng));
}

Vector3d random_unit(std::mt19937& rng) {
  for (;;) {
    const Vector3d v = random_vector(rng, 1.0);
    if (v.norm() > 0.2 && v.norm() < 1.0) return v.normalized();
  }
}

Chord3d random_chord(std::mt19937& rng) {
  std::uniform_real_distribution<double> len(1.0, 5.0);
  const Vector3d x1 = random_vector(rng, 3.0);
  const Vector3d x2 = x1 + len(rng) * random_unit(rng);
  return Chord3d(x1, x2, random_unit(rng));
}

// Increments moving the committed chord rigidly: rotation ω about end 1, translation p.
Vector12d rigid_increment(const Chord3d& c, const Vector3d& omega, const Vector3d& p) {
  const Matrix3d r = chord::beam::rotation_matrix(omega);
  Vector12d u;
  u << p, omega, p + (r - Matrix3d::Identity()) * c.committed_chord(), omega;
  return u;
}

// A large rigid increment plus deformation of relative size `def`.
Vector12d random_increment(std::mt19937& rng, const Chord3d& c, double rot, double def) {
  const double L = c.initial_length();
  Vector12d u = rigid_increment(c, rot * random_unit(rng), random_vector(rng, 0.5 * L));
  for (int e = 0; e < 2; ++e) {
    u.segment<3>(6 * e) += random_vector(rng, def * L);
    u.segment<3>(6 * e + 3) += random_vector(rng, 3.0 * def);
  }
  return u;
}

// A random chord after `steps` committed steps with large rotations and deformation.
Chord3d random_committed_chord(std::mt19937& rng, int steps = 3) {
  Chord3d c = random_chord(rng);
  for (int s = 0; s < steps; ++s) {
    c.trial(random_increment(rng, c, 1.5, 0.04), false);
    c.commit();
  }
  return c;
}

double fd_step(int j, double L, double rel) { return (j % 6 < 3 ? L : 1.0) * rel; }

// Largest relative error of T and of each G_k against central differences of the
// full incremental update at increments u.
struct DerivativeErrors {
  double T = 0.0;
  double G_from_T = 0.0;  // G_k against differences of the analytic T
  double G_from_q = 0.0;  // G_k against second differences of q
};

DerivativeErrors derivative_errors(const Chord3d& c, const Vector12d& u) {
  const double L = c.initial_length();
  const Chord3dState st = c.evaluate(u, true);
  DerivativeErrors err;
  Matrix12x6d t_fd;
  std::array<Matrix12d, 6> g_fd_t, g_fd_q;
  for (int j = 0; j < 12; ++j) {
    const double h = fd_step(j, L, 1e-5);
    Vector12d up = u, um = u;
    up(j) += h;
    um(j) -= h;
    const Chord3dState sp = c.evaluate(up, false), sm = c.evaluate(um, false);
    t_fd.row(j) = ((sp.dq - sm.dq) / (2.0 * h)).transpose();
    for (int k = 0; k < 6; ++k) g_fd_t[k].col(j) = (sp.T.col(k) - sm.T.col(k)) / (2.0 * h);
  }
  for (int i = 0; i < 12; ++i)
    for (int j = i; j < 12; ++j) {
      const double hi = fd_step(i, L, 2e-4), hj = fd_step(j, L, 2e-4);
      Vector6d d = Vector6d::Zero();
      for (int si = -1; si <= 1; si += 2)
        for (int sj = -1; sj <= 1; sj += 2) {
          Vector12d w = u;
          w(i) += si * hi;
          w(j) += sj * hj;
          d += (si * sj) * c.evaluate(w, false).dq;
        }
      d /= 4.0 * hi * hj;
      for (int k = 0; k < 6; ++k) g_fd_q[k](i, j) = g_fd_q[k](j, i) = d(k);
    }
  err.T = rel_err(st.T, t_fd);
  for (int k = 0; k < 6; ++k) {
    err.G_from_T = std::max(err.G_from_T, rel_err(st.second_derivative(k), g_fd_t[k]));
    err.G_from_q = std::max(err.G_from_q, rel_err(st.second_derivative(k), g_fd_q[k]));
    EXPECT_LT(rel_err(st.second_derivative(k), st.second_derivative(k).transpose()), 1e-14)
        << "G_" << k << " not symmetric";
  }
  return err;
}

TEST(Chord3d, RotationHelpersMatchFiniteDifferences) {
  std::mt19937 rng(11);
  double worst_j = 0.0, worst_h = 0.0, worst_gamma = 0.0, worst_orth = 0.0;
  // Magnitudes on both sides of the series/closed-form switch at |ω| = 1.
  for (double mag : {0.0, 1e-6, 0.3, 0.999, 1.001, 2.0, 3.0}) {
    for (int trial = 0; trial < 4; ++trial) {
      const Vector3d w = mag * random_unit(rng);
      const Vector3d v0 = random_vector(rng, 1.0);
      const Matrix3d r = chord::beam::rotation_matrix(w);
      worst_orth = std::max(worst_orth, (r.transpose() * r - Matrix3d::Identity()).norm());
      EXPECT_NEAR(r.determinant(), 1.0, 1e-14);
      // Against Eigen's angle-axis rotation.
      if (mag > 0.0) {
        const Matrix3d ref = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
        EXPECT_LT((r - ref).norm(), 1e-14);
      }
      const auto rv = chord::beam::rotate_vector(w, v0);
      EXPECT_LT((rv.value - r * v0).norm(), 1e-15);
      const double h = 1e-5;
      Matrix3d j_fd, gamma_fd;
      std::array<Matrix3d, 3> h_fd;
      for (int j = 0; j < 3; ++j) {
        Vector3d wp = w, wm = w;
        wp(j) += h;
        wm(j) -= h;
        const auto p = chord::beam::rotate_vector(wp, v0), m = chord::beam::rotate_vector(wm, v0);
        j_fd.col(j) = (p.value - m.value) / (2.0 * h);
        for (int a = 0; a < 3; ++a)
          h_fd[a].col(j) = (p.jacobian.row(a) - m.jacobian.row(a)) / (2.0 * h);
        // δR·Rᵀ = skew(Γ δω).
        const Matrix3d dr = (chord::beam::rotation_matrix(wp) - chord::beam::rotation_matrix(wm)) /
                            (2.0 * h) * r.transpose();
        gamma_fd.col(j) = Vector3d(dr(2, 1), dr(0, 2), dr(1, 0));
      }
      worst_j = std::max(worst_j, rel_err(rv.jacobian, j_fd));
      for (int a = 0; a < 3; ++a)
        worst_h =
            std::max(worst_h, (rv.hessian[a] - h_fd[a]).norm() / std::max(1.0, h_fd[a].norm()));
      const Matrix3d gamma = chord::beam::rotation_tangent(w);
      worst_gamma = std::max(worst_gamma, rel_err(gamma, gamma_fd));
      // Semi-tangential moments (eq. 2.8): Γ = R(ω/2)·D, D symmetric (along ω: 1; normal
      // to ω: sin(|ω|/2)/(|ω|/2)).
      if (mag > 0.0) {
        const Vector3d n = w.normalized();
        const double half = 0.5 * w.norm();
        const Matrix3d d = n * n.transpose() +
                           (std::sin(half) / half) * (Matrix3d::Identity() - n * n.transpose());
        EXPECT_LT((gamma - chord::beam::rotation_matrix(0.5 * w) * d).norm(), 1e-13);
      }
    }
  }
  std::printf("rotation helpers: |RᵀR − I| %.2e, J %.2e, H %.2e, Γ %.2e (rel.)\n", worst_orth,
              worst_j, worst_h, worst_gamma);
  EXPECT_LT(worst_orth, 1e-14);
  EXPECT_LT(worst_j, 1e-9);
  EXPECT_LT(worst_h, 1e-9);
  EXPECT_LT(worst_gamma, 1e-9);
}

TEST(Chord3d, InitialFrameAndErrors) {
  const Chord3d c(Vector3d(1, 2, 3), Vector3d(1, 2, 7), Vector3d(1, 0, 1));
  EXPECT_DOUBLE_EQ(c.initial_length(), 4.0);
  EXPECT_LT((c.committed_x() - Vector3d(0, 0, 1)).norm(), 1e-15);
  EXPECT_LT((c.committed_y(0) - Vector3d(1, 0, 0)).norm(), 1e-15);
  EXPECT_LT((c.committed_z(0) - Vector3d(0, 1, 0)).norm(), 1e-15);  // z = x × y
  EXPECT_THROW(Chord3d(Vector3d(1, 2, 3), Vector3d(1, 2, 3), Vector3d(1, 0, 0)),
               std::invalid_argument);
  EXPECT_THROW(Chord3d(Vector3d(0, 0, 0), Vector3d(0, 0, 2), Vector3d(0, 0, 1)),
               std::invalid_argument);
  Vector12d u = Vector12d::Zero();
  u(8) = -4.0;  // end 2 onto end 1
  EXPECT_THROW(c.evaluate(u), chord::SolutionError);
  u(8) = std::nan("");
  EXPECT_THROW(c.evaluate(u), chord::SolutionError);
}

// The signs of docs/derivations/chord3d.md on a chord along global X with local y = Y.
TEST(Chord3d, SignConventions) {
  const double L = 2.0, a = 0.3;
  const Chord3d c(Vector3d::Zero(), Vector3d(L, 0, 0), Vector3d(0, 1, 0));
  auto q_of = [&](int dof, double value) {
    Vector12d u = Vector12d::Zero();
    u(dof) = value;
    return c.evaluate(u, false).q;
  };
  Vector6d e;
  // End 1 rotated about +z (local z): θ1y = +a (slope dv/dx), exact.
  e << a, 0, 0, 0, 0, 0;
  EXPECT_LT((q_of(5, a) - e).norm(), 1e-15);
  // End 2 rotated about +y (local y): the slope dw/dx = −tan a, θ2z = −a.
  e << 0, 0, 0, -a, 0, 0;
  EXPECT_LT((q_of(10, a) - e).norm(), 1e-15);
  // End 2 rotated about +x: twist φ = +a; end 1: φ = −a.
  e << 0, 0, 0, 0, 0, a;
  EXPECT_LT((q_of(9, a) - e).norm(), 1e-15);
  EXPECT_LT((q_of(3, a) + e).norm(), 1e-15);
  // End 2 moved along local y by d: the chord turns by atan(d/L) about z, θ1y = θ2y = −atan(d/L).
  const double d = 0.7, r = std::atan(d / L), dl = std::hypot(L, d) - L;
  e << -r, 0, -r, 0, dl, 0;
  EXPECT_LT((q_of(7, d) - e).norm(), 1e-15);
  // ... along local z: θ1z = θ2z = −atan(d/L).
  e << 0, -r, 0, -r, dl, 0;
  EXPECT_LT((q_of(8, d) - e).norm(), 1e-15);
  // Elongation.
  e << 0, 0, 0, 0, 0.25, 0;
  EXPECT_LT((q_of(6, 0.25) - e).norm(), 1e-15);
}

TEST(Chord3d, RigidBodyMotionGivesNoDeformation) {
  std::mt19937 rng(7);
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Chord3d c = random_committed_chord(rng, trial % 4);
    for (double mag : {0.5, 1.5, 2.5, 3.1}) {
      const Vector12d u = rigid_increment(c, mag * random_unit(rng), random_vector(rng, 2.0));
      const Chord3dState st = c.evaluate(u, false);
      worst = std::max(worst, st.dq.cwiseAbs().maxCoeff());
      EXPECT_LT((st.q - c.committed_q()).norm(), 1e-12);
    }
  }
  std::printf("rigid body motion: max |δq| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-13);
}

TEST(Chord3d, FirstAndSecondDerivativesMatchFiniteDifferences) {
  std::mt19937 rng(2024);
  DerivativeErrors worst;
  for (int trial = 0; trial < 12; ++trial) {
    const Chord3d c = random_committed_chord(rng, trial % 4);
    // Large rigid rotation increments (up to 2.5 rad) plus chord deformation.
    const Vector12d u = random_increment(rng, c, 0.2 + 0.2 * trial, 0.05);
    const DerivativeErrors e = derivative_errors(c, u);
    worst.T = std::max(worst.T, e.T);
    worst.G_from_T = std::max(worst.G_from_T, e.G_from_T);
    worst.G_from_q = std::max(worst.G_from_q, e.G_from_q);
  }
  // Also at zero increment (the committed configuration).
  {
    const Chord3d c = random_committed_chord(rng);
    const DerivativeErrors e = derivative_errors(c, Vector12d::Zero());
    worst.T = std::max(worst.T, e.T);
    worst.G_from_T = std::max(worst.G_from_T, e.G_from_T);
    worst.G_from_q = std::max(worst.G_from_q, e.G_from_q);
  }
  std::printf(
      "chord 3D derivatives (norm-relative): T %.2e, G vs FD of T %.2e, G vs 2nd FD of q %.2e\n",
      worst.T, worst.G_from_T, worst.G_from_q);
  EXPECT_LT(worst.T, 1e-6);
  EXPECT_LT(worst.G_from_T, 1e-6);
  EXPECT_LT(worst.G_from_q, 1e-6);
}

// f_g = T·f, K_g = T·k·Tᵀ + Σ f_k G_k against differences of f_g for a linear chord law.
TEST(Chord3d, GlobalTangentOfLinearChordLawMatchesFiniteDifferences) {
  std::mt19937 rng(99);
  double worst = 0.0;
  for (int trial = 0; trial < 8; ++trial) {
    const Chord3d c = random_committed_chord(rng);
    Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Random();
    const Matrix6d k = a * a.transpose() + Matrix6d::Identity();
    auto fg = [&](const Vector12d& u) {
      const Chord3dState st = c.evaluate(u, false);
      return Vector12d(st.global_force(k * st.q));
    };
    const Vector12d u = random_increment(rng, c, 1.0, 0.05);
    const Chord3dState st = c.evaluate(u, true);
    const Matrix12d kg = st.global_tangent(k * st.q, k);
    Matrix12d fd;
    for (int j = 0; j < 12; ++j) {
      const double h = fd_step(j, c.initial_length(), 1e-5);
      Vector12d up = u, um = u;
      up(j) += h;
      um(j) -= h;
      fd.col(j) = (fg(up) - fg(um)) / (2.0 * h);
    }
    worst = std::max(worst, rel_err(kg, fd));
    EXPECT_LT(rel_err(kg, kg.transpose()), 1e-14);
  }
  std::printf("linear chord law: global tangent vs FD %.2e\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(Chord3d, CommitResetsEndVectorsAndRevertDiscards) {
  std::mt19937 rng(5);
  Chord3d c = random_committed_chord(rng);
  const Vector6d q0 = c.committed_q();
  const Vector12d u = random_increment(rng, c, 1.2, 0.05);
  const Chord3dState st = c.trial(u);
  EXPECT_TRUE(c.has_trial());
  c.revert();
  EXPECT_FALSE(c.has_trial());
  c.commit();  // no trial: no-op
  EXPECT_EQ(c.committed_q(), q0);
  EXPECT_LT((c.evaluate(Vector12d::Zero()).dq).norm(), 1e-15);

  c.trial(u);
  c.commit();
  EXPECT_LT((c.committed_q() - st.q).norm(), 1e-15);
  EXPECT_LT((c.committed_chord() - st.chord).norm(), 1e-15);
  const Vector3d x = c.committed_x();
  for (int e = 0; e < 2; ++e) {
    const Vector3d y = c.committed_y(e), z = c.committed_z(e);
    EXPECT_NEAR(y.dot(x), 0.0, 1e-15);
    EXPECT_NEAR(z.dot(x), 0.0, 1e-15);
    EXPECT_NEAR(y.dot(z), 0.0, 1e-15);
    EXPECT_NEAR(y.norm(), 1.0, 1e-15);
    EXPECT_NEAR(x.cross(y).dot(z), 1.0, 1e-15);  // right-handed (x, y, z)
    // Reset by the smallest rotation: the twist about the tangent is kept, so y, z
    // stay closest to the rotated end vectors (their x-components removed).
    const Vector3d yp = (st.y[e] - st.y[e].dot(x) * x).normalized();
    EXPECT_LT((y - yp).norm(),
              0.5 * std::abs(st.dq(2 * e)) + 0.5 * std::abs(st.dq(2 * e + 1)) + 1e-12);
  }
  // The relative twist of the reset end frames is the accumulated twist.
  const double twist =
      std::atan2(c.committed_z(0).dot(c.committed_y(1)), c.committed_y(0).dot(c.committed_y(1)));
  EXPECT_NEAR(std::remainder(twist - c.committed_q()(Chord3dIndex::twist), 2.0 * std::numbers::pi),
              0.0, 0.05);
  // After commit, a zero increment gives no change.
  EXPECT_LT(c.evaluate(Vector12d::Zero()).dq.norm(), 1e-15);
}

// Pure twist in several steps accumulates exactly; planar paths reduce to the 2D chord.
TEST(Chord3d, TwistAccumulatesExactly) {
  Chord3d c(Vector3d(0, 0, 0), Vector3d(1, 1, 1), Vector3d(0, 1, 0));
  const Vector3d x = c.committed_x();
  double total = 0.0;
  for (double step : {0.4, 0.9, -0.3, 1.2, 1.1}) {
    Vector12d u = Vector12d::Zero();
    u.segment<3>(3) = -0.25 * step * x;
    u.segment<3>(9) = 0.75 * step * x;
    total += step;
    c.trial(u);
    c.commit();
    EXPECT_NEAR(c.committed_q()(Chord3dIndex::twist), total, 1e-14);
    EXPECT_LT(c.committed_q().head<5>().norm(), 1e-14);
  }
  EXPECT_GT(total, std::numbers::pi);  // beyond a half turn: the cumulative twist (eq. 2.11)
}

TEST(Chord3d, PlanarMotionMatchesChord2d) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  const Eigen::Vector2d a(0.3, -0.2), b(2.8, 1.4);
  const Chord2d c2(a, b);
  const double psi = c2.angle();
  // Local y 90° anticlockwise from the chord, local z = global Z (as in 2D).
  Chord3d c3(Vector3d(a.x(), a.y(), 0.0), Vector3d(b.x(), b.y(), 0.0),
             Vector3d(-std::sin(psi), std::cos(psi), 0.0));
  Vector6d u2 = Vector6d::Zero();  // 2D totals (u1, v1, a1, u2, v2, a2)
  double rho_ref = 0.0;
  double worst = 0.0;
  for (int step = 0; step < 12; ++step) {
    // Rigid in-plane turn of 0.35 rad about end 1 plus deformation.
    const double w = 0.35;
    const Eigen::Vector2d c = c3.committed_chord().head<2>();
    const Eigen::Vector2d rc(std::cos(w) * c.x() - std::sin(w) * c.y() - c.x(),
                             std::sin(w) * c.x() + std::cos(w) * c.y() - c.y());
    Vector6d du;
    du << 0.1 * d(rng), 0.1 * d(rng), w + 0.05 * d(rng), 0.0, 0.0, w + 0.05 * d(rng);
    du(3) = du(0) + rc.x() + 0.03 * d(rng);
    du(4) = du(1) + rc.y() + 0.03 * d(rng);
    Vector12d u = Vector12d::Zero();
    u << du(0), du(1), 0, 0, 0, du(2), du(3), du(4), 0, 0, 0, du(5);
    u2 += du;
    const auto s2 = c2.state(u2, rho_ref);
    const Chord3dState& s3 = c3.trial(u);
    const Eigen::Vector3d q3(s3.q(Chord3dIndex::theta1y), s3.q(Chord3dIndex::theta2y),
                             s3.q(Chord3dIndex::delta));
    worst = std::max(worst, (q3 - s2.q).cwiseAbs().maxCoeff());
    EXPECT_LT(std::abs(s3.q(Chord3dIndex::theta1z)) + std::abs(s3.q(Chord3dIndex::theta2z)) +
                  std::abs(s3.q(Chord3dIndex::twist)),
              1e-14);
    c3.commit();
    rho_ref = s2.rotation;
  }
  std::printf("planar path of 12 steps (4.2 rad chord turn): max |q3D − q2D| = %.2e\n", worst);
  EXPECT_LT(worst, 1e-12);
}

}  // namespace
