// The 2D elastic cubic beam-column (Jennings 1968; thesis 2.4.1, 3.3).

#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/cubic2d.hpp>

#include <Eigen/LU>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::Chord2d;
using chord::beam::Cubic2d;
using chord::beam::Matrix6d;
using chord::beam::Vector6d;

// Independent energy U = ½EA·L·ε² + ½EI∫v''² of the cubic shape (eq. 3.33), by
// 3-point Gauss integration (exact for these degree-4 integrands).
double cubic_energy(double EA, double EI, double L, const Eigen::Vector3d& q) {
  const double t1 = q(0), t2 = q(1);
  auto d1 = [&](double x) {
    return -(t1 + t2) / 4 + (t2 - t1) * x / L + 3 * (t1 + t2) * x * x / (L * L);
  };
  auto d2 = [&](double x) { return (t2 - t1) / L + 6 * (t1 + t2) * x / (L * L); };
  const double gx[3] = {0.0, -std::sqrt(0.6), std::sqrt(0.6)};
  const double gw[3] = {8.0 / 9.0, 5.0 / 9.0, 5.0 / 9.0};
  double bow = 0.0, bend = 0.0;
  for (int i = 0; i < 3; ++i) {
    const double x = gx[i] * L / 2, w = gw[i] * L / 2;
    bow += w * 0.5 * d1(x) * d1(x);
    bend += w * d2(x) * d2(x);
  }
  const double eps = q(2) / L + bow / L;
  return 0.5 * EA * L * eps * eps + 0.5 * EI * bend;
}

TEST(Cubic2d, StiffnessAtZeroAxialForce) {
  const double EI = 3.0, L = 1.7, EA = 500.0;
  const Cubic2d c({EA, EI}, L);
  const auto r = c.compute(Eigen::Vector3d::Zero());
  EXPECT_NEAR(r.tangent(0, 0) / (4 * EI / L), 1.0, 1e-14);
  EXPECT_NEAR(r.tangent(0, 1) / (2 * EI / L), 1.0, 1e-14);
  EXPECT_NEAR(r.tangent(2, 2) / (EA / L), 1.0, 1e-14);
}

TEST(Cubic2d, AxialStrainWithBowing) {
  // eq. 3.35.a: ε = Δ/L + (2θ1² + 2θ2² − θ1θ2)/30.
  const Cubic2d c({1.0, 1.0}, 2.0);
  EXPECT_DOUBLE_EQ(c.axial_strain({0.1, -0.2, 0.004}), 0.002 + (2 * 0.01 + 2 * 0.04 + 0.02) / 30.0);
}

TEST(Cubic2d, PinnedStrutBucklingLoad) {
  // One perfect pinned element: det of the 2x2 rotational stiffness vanishes at
  // P L²/EI = 12 (thesis 2.4.1: +21.6 % on π²).
  const double EI = 2.0, L = 120.0, EA = 4320.0;
  const Cubic2d c({EA, EI}, L);
  auto det = [&](double p) {
    const double P = p * EI / (L * L);
    return c.compute({0.0, 0.0, -P * L / EA}).tangent.topLeftCorner<2, 2>().determinant();
  };
  double lo = 0.0, hi = 0.0;
  for (double p = 0.01; p < 30.0; p += 0.01)
    if (det(p) <= 0.0) {
      hi = p;
      lo = p - 0.01;
      break;
    }
  ASSERT_GT(hi, 0.0);
  for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
    const double mid = 0.5 * (lo + hi);
    (det(mid) > 0.0 ? lo : hi) = mid;
  }
  const double pcr = 0.5 * (lo + hi);
  std::printf("[ measured ] cubic pinned strut Pcr L^2/EI = %.10f\n", pcr);
  EXPECT_NEAR(pcr, 12.0, 1e-6);
}

TEST(Cubic2d, StabilityFunctionsForComparison) {
  // Recorded for comparison with the quartic (fig. 2.15.a); pinned to the closed form
  // s = 4 − 2p/15, s·c = 2 + p/30 (p = PL²/EI).
  const double pi = std::numbers::pi;
  for (double factor : {0.5, 1.0}) {
    const double phi = pi * std::sqrt(factor);
    const double s = phi * (std::sin(phi) - phi * std::cos(phi)) /
                     (2.0 - 2.0 * std::cos(phi) - phi * std::sin(phi));
    const double c = (phi - std::sin(phi)) / (std::sin(phi) - phi * std::cos(phi));
    const Eigen::Matrix2d k = chord::beam::cubic2d_bending_stiffness(1.0, 1.0, -phi * phi);
    std::printf("[ measured ] cubic P = %.1f pi^2 EI/L^2: s err %.3f %%, s*c err %.3f %%\n", factor,
                100 * std::abs(k(0, 0) / s - 1), 100 * std::abs(k(0, 1) / (s * c) - 1));
    EXPECT_NEAR(k(0, 0), 4.0 - 2.0 * phi * phi / 15.0, 1e-13);
    EXPECT_NEAR(k(0, 1), 2.0 + phi * phi / 30.0, 1e-13);
  }
}

TEST(Cubic2d, ForcesAreTheGradientOfTheEnergyAndTangentItsHessian) {
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    const double L = 2.0 + unit(rng), EI = 1.5, EA = 1e4 / (L * L);
    const Cubic2d c({EA, EI}, L);
    const Eigen::Vector3d q(0.1 * unit(rng), 0.1 * unit(rng), 1e-3 * L * unit(rng));
    const auto r = c.compute(q);
    Eigen::Vector3d fd_f;
    Eigen::Matrix3d fd_k;
    for (int j = 0; j < 3; ++j) {
      const double h = 1e-6 * (j == 2 ? L : 1.0);
      Eigen::Vector3d p = q, m = q;
      p(j) += h;
      m(j) -= h;
      fd_f(j) = (cubic_energy(EA, EI, L, p) - cubic_energy(EA, EI, L, m)) / (2 * h);
      fd_k.col(j) = (c.compute(p, false).force - c.compute(m, false).force) / (2 * h);
    }
    EXPECT_LT((fd_f - r.force).cwiseAbs().maxCoeff() / r.force.cwiseAbs().maxCoeff(), 1e-6);
    EXPECT_LT((fd_k - r.tangent).cwiseAbs().maxCoeff() / r.tangent.cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(Cubic2d, GlobalTangentMatchesFiniteDifferencesAndRigidMotionIsFree) {
  std::mt19937 rng(22);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 20; ++n) {
    const Eigen::Vector2d x1(unit(rng), unit(rng)), x2 = x1 + Eigen::Vector2d(2.0, 1.0);
    const double L = (x2 - x1).norm();
    BeamElement2d<Cubic2d> e({0, 1}, Chord2d(x1, x2), Cubic2d({2e3, 1.0}, L));
    // Rigid rotation ρ (committed in steps) plus translation: zero forces.
    const double rho = 7.0 * unit(rng);
    const Eigen::Vector2d move(3 * unit(rng), 3 * unit(rng));
    Vector6d u, f;
    Matrix6d k;
    for (int i = 1; i <= 14; ++i) {
      const double a = rho * i / 14.0;
      const double psi = std::atan2(1.0, 2.0) + a;
      const Eigen::Vector2d x2n =
          x1 + move * (i / 14.0) + L * Eigen::Vector2d(std::cos(psi), std::sin(psi));
      u << move.x() * (i / 14.0), move.y() * (i / 14.0), a, x2n.x() - x2.x(), x2n.y() - x2.y(), a;
      e.compute_global(u, false, f, nullptr);
      e.commit();
    }
    EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-12 * 2e3);
    for (int j = 0; j < 6; ++j) u(j) += 0.05 * unit(rng);
    e.compute_global(u, true, f, &k);
    Matrix6d fd;
    for (int j = 0; j < 6; ++j) {
      Vector6d up = u, um = u, fp, fm;
      up(j) += 1e-6;
      um(j) -= 1e-6;
      e.compute_global(up, false, fp, nullptr);
      e.compute_global(um, false, fm, nullptr);
      fd.col(j) = (fp - fm) / 2e-6;
    }
    const double err = (fd - k).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    EXPECT_LT(err, 1e-6);
  }
  std::printf("[ measured ] cubic global tangent: worst FD rel error %.3e\n", worst);
}

}  // namespace
