// The 2D elastic quartic beam-column (thesis 2.3, 2.4.1; docs theory-notes).

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <array>
#include <chord/errors.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::BeamSection2d;
using chord::beam::Chord2d;
using chord::beam::Matrix6d;
using chord::beam::Quartic2d;
using chord::beam::QuarticShape2d;
using chord::beam::Vector6d;
using Vector4d = Quartic2d::Vector4d;
using Matrix4d = Quartic2d::Matrix4d;

constexpr double kPi = std::numbers::pi;

// Exact stability functions (theory-notes): φ = L√(P/EI), compression P > 0.
double stability_s(double phi) {
  return phi * (std::sin(phi) - phi * std::cos(phi)) /
         (2.0 - 2.0 * std::cos(phi) - phi * std::sin(phi));
}
double stability_c(double phi) {
  return (phi - std::sin(phi)) / (std::sin(phi) - phi * std::cos(phi));
}

// Condensed 2x2 rotational stiffness of one perfect element under compression P,
// through the element's own path (t solved, eq. 2.29): F = EA·Δ/L at θ = 0.
Eigen::Matrix2d rotational_stiffness(double EA, double EI, double L, double P) {
  Quartic2d q({EA, EI}, L);
  const auto r = q.compute(Eigen::Vector3d(0.0, 0.0, -P * L / EA));
  EXPECT_NEAR(r.force(2), -P, 1e-12 * P + 1e-300);
  return r.tangent.topLeftCorner<2, 2>();
}

// Smallest P > 0 where det of `k(P)` vanishes: scan, then bisect.
double first_singular_load(const std::function<Eigen::Matrix2d(double)>& k, double dp,
                           double pmax) {
  double lo = 0.0, dlo = k(0.0).determinant();
  for (double p = dp; p <= pmax; p += dp) {
    const double d = k(p).determinant();
    if ((d > 0) != (dlo > 0)) {
      double hi = p;
      for (int i = 0; i < 200 && hi - lo > 1e-14 * hi; ++i) {
        const double mid = 0.5 * (lo + hi);
        if ((k(mid).determinant() > 0) == (dlo > 0))
          lo = mid;
        else
          hi = mid;
      }
      return 0.5 * (lo + hi);
    }
    lo = p;
    dlo = d;
  }
  return -1.0;
}

// Independent energy of the quartic element (eq. 2.18, U = ½EA·L·ε² + ½EI∫v''²): the
// polynomial through the boundary conditions solved here numerically, Gauss integration.
double quartic_energy(double EA, double EI, double L, const QuarticShape2d& imp,
                      const Vector4d& q4) {
  auto coefficients = [L](double th1, double th2, double t) {
    Eigen::Matrix<double, 5, 5> a;
    Eigen::Matrix<double, 5, 1> b;
    const double h = L / 2;
    a << 1, -h, h * h, -h * h * h, h * h * h * h,  //
        1, h, h * h, h * h * h, h * h * h * h,     //
        0, 1, -2 * h, 3 * h * h, -4 * h * h * h,   //
        0, 1, 2 * h, 3 * h * h, 4 * h * h * h,     //
        1, 0, 0, 0, 0;
    b << 0, 0, th1, th2, t;
    return Eigen::Matrix<double, 5, 1>(a.fullPivLu().solve(b));
  };
  const auto c = coefficients(q4(0), q4(1), q4(3));
  const auto c0 = coefficients(imp.theta1, imp.theta2, imp.t);
  auto d1 = [](const Eigen::Matrix<double, 5, 1>& k, double x) {
    return k(1) + 2 * k(2) * x + 3 * k(3) * x * x + 4 * k(4) * x * x * x;
  };
  auto d2 = [](const Eigen::Matrix<double, 5, 1>& k, double x) {
    return 2 * k(2) + 6 * k(3) * x + 12 * k(4) * x * x;
  };
  // 5-point Gauss–Legendre: exact for these degree ≤ 6 integrands.
  const double gx[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640,
                        0.9061798459386640};
  const double gw[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665,
                        0.2369268850561891, 0.2369268850561891};
  double bow = 0.0, bend = 0.0;
  for (int i = 0; i < 5; ++i) {
    const double x = gx[i] * L / 2, w = gw[i] * L / 2;
    bow += w * (0.5 * d1(c, x) * d1(c, x) + d1(c, x) * d1(c0, x));
    bend += w * d2(c, x) * d2(c, x);
  }
  const double eps = q4(2) / L + bow / L;
  return 0.5 * EA * L * eps * eps + 0.5 * EI * bend;
}

// Global displacements: chord at rotation ρ, node 1 moved by `move`, chord displacements q.
Vector6d configuration(const Chord2d& chord, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2,
                       double rho, const Eigen::Vector2d& move, const Eigen::Vector3d& q) {
  const double psi = chord.angle() + rho;
  const Eigen::Vector2d x2n =
      x1 + move + (chord.length() + q(2)) * Eigen::Vector2d(std::cos(psi), std::sin(psi));
  Vector6d u;
  u << move.x(), move.y(), rho + q(0), x2n.x() - x2.x(), x2n.y() - x2.y(), rho + q(1);
  return u;
}

TEST(Quartic2d, CondensedStiffnessAtZeroAxialForceIsTheCubicBeam) {
  // Property (theory-notes): condensed at F = 0 exactly 4EI/L and 2EI/L.
  const double EI = 3.7, L = 2.3, EA = 1234.0;
  Quartic2d q({EA, EI}, L);
  const auto r = q.compute(Eigen::Vector3d::Zero());
  const double k = EI / L;
  EXPECT_NEAR(r.tangent(0, 0) / (4 * k), 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(1, 1) / (4 * k), 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(0, 1) / (2 * k), 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(1, 0) / (2 * k), 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(2, 2) / (EA / L), 1.0, 1e-12);
  EXPECT_NEAR(r.tangent(0, 2), 0.0, 1e-12 * k);
  const Eigen::Matrix2d kb = chord::beam::quartic2d_bending_stiffness(EI, L, 0.0);
  EXPECT_NEAR(kb(0, 0) / (4 * k), 1.0, 1e-12);
  EXPECT_NEAR(kb(0, 1) / (2 * k), 1.0, 1e-12);
  std::printf("[ measured ] quartic F=0: k11 L/EI = %.15f, k12 L/EI = %.15f\n", r.tangent(0, 0) / k,
              r.tangent(0, 1) / k);
}

TEST(Quartic2d, StabilityFunctions) {
  // Thesis fig. 2.15.a: s = k11 L/EI and s·c = k12 L/EI of the condensed tangent against
  // the exact stability functions. theory-notes quotes "within 0.3 % at P = 0.5π²EI/L² and
  // 1.6 % at P = π²EI/L²"; the (checked) quartic gives, exactly, s: 0.280 % and 1.613 %,
  // s·c: 0.418 % and 1.558 %. So the bounds asserted here are 0.3 % (s) and 0.45 % (s·c)
  // at 0.5π², 1.65 % at π², and the values are pinned to the closed form of the
  // condensation, p = PL²/EI:
  //   k11 L/EI = 3(2240 − 128p + p²)/(40(42 − p)),  k12 L/EI = (3360 − 24p + p²)/(40(42 − p)).
  const double EI = 2.0, L = 120.0, EA = 6.0 * 720.0;
  struct Case {
    double factor, tolerance_s, tolerance_sc;
  };
  for (const Case c : {Case{0.5, 0.003, 0.0045}, Case{1.0, 0.0165, 0.0165}}) {
    const double P = c.factor * kPi * kPi * EI / (L * L);
    const double phi = L * std::sqrt(P / EI), p = phi * phi;
    const double s = stability_s(phi), sc = s * stability_c(phi);
    const Eigen::Matrix2d k = rotational_stiffness(EA, EI, L, P) * (L / EI);
    const Eigen::Matrix2d kb = chord::beam::quartic2d_bending_stiffness(EI, L, -P) * (L / EI);
    EXPECT_NEAR(k(0, 0), kb(0, 0), 1e-12);
    EXPECT_NEAR(k(0, 1), kb(0, 1), 1e-12);
    EXPECT_NEAR(k(1, 1), k(0, 0), 1e-12);
    EXPECT_NEAR(k(0, 0), 3 * (2240 - 128 * p + p * p) / (40 * (42 - p)), 1e-12);
    EXPECT_NEAR(k(0, 1), (3360 - 24 * p + p * p) / (40 * (42 - p)), 1e-12);
    const double es = std::abs(k(0, 0) / s - 1.0), esc = std::abs(k(0, 1) / sc - 1.0);
    std::printf(
        "[ measured ] P = %.1f pi^2 EI/L^2: s exact %.6f quartic %.6f (err %.4f %%), "
        "s*c exact %.6f quartic %.6f (err %.4f %%)\n",
        c.factor, s, k(0, 0), 100 * es, sc, k(0, 1), 100 * esc);
    EXPECT_LT(es, c.tolerance_s);
    EXPECT_LT(esc, c.tolerance_sc);
  }
}

TEST(Quartic2d, PinnedStrutBucklingLoad) {
  // One perfect pinned strut element: the 2x2 condensed rotational stiffness becomes
  // singular at P L²/EI = 90 − 2√1605 = 9.87510 (thesis 2.4.1: 9.875, +0.055 %).
  const double EI = 2.0, L = 120.0, EA = 4320.0;
  const double pcr = first_singular_load(
      [&](double p) { return rotational_stiffness(EA, EI, L, p * EI / (L * L)); }, 0.01, 30.0);
  std::printf("[ measured ] quartic pinned strut Pcr L^2/EI = %.10f (exact quartic %.10f)\n", pcr,
              90.0 - 2.0 * std::sqrt(1605.0));
  EXPECT_NEAR(pcr, 9.8751, 0.0005);
  EXPECT_NEAR(pcr, 90.0 - 2.0 * std::sqrt(1605.0), 1e-9);
}

TEST(Quartic2d, ForcesAreTheGradientOfAnIndependentEnergy) {
  // eq. 2.20/2.25 against U computed from the boundary conditions by Gauss integration.
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    const double L = 1.0 + 4.0 * (1.0 + unit(rng)), EI = 1.0 + unit(rng) * 0.5;
    const double EA = EI * 1e4 / (L * L);
    const QuarticShape2d imp{0.02 * unit(rng), 0.02 * unit(rng), 0.01 * L * unit(rng)};
    const Quartic2d q({EA, EI}, L, imp);
    const Vector4d q4(0.1 * unit(rng), 0.1 * unit(rng), 1e-3 * L * unit(rng), 0.02 * L * unit(rng));
    const Vector4d f = q.forces(q4);
    Vector4d fd;
    for (int j = 0; j < 4; ++j) {
      const double h = (j == 0 || j == 1) ? 1e-6 : 1e-6 * L;
      Vector4d p = q4, m = q4;
      p(j) += h;
      m(j) -= h;
      fd(j) = (quartic_energy(EA, EI, L, imp, p) - quartic_energy(EA, EI, L, imp, m)) / (2 * h);
    }
    EXPECT_LT((fd - f).cwiseAbs().maxCoeff() / f.cwiseAbs().maxCoeff(), 1e-6);
  }
}

TEST(Quartic2d, UncondensedTangentMatchesFiniteDifferences) {
  // eq. 2.28 against differences of eq. 2.25.
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int n = 0; n < 20; ++n) {
    const double L = 3.0, EI = 2.0, EA = 5e3;
    const QuarticShape2d imp{0.03 * unit(rng), 0.03 * unit(rng), 0.02 * L * unit(rng)};
    const Quartic2d q({EA, EI}, L, imp);
    const Vector4d q4(0.1 * unit(rng), 0.1 * unit(rng), 1e-3 * L * unit(rng), 0.02 * L * unit(rng));
    Matrix4d fd;
    for (int j = 0; j < 4; ++j) {
      const double h = 1e-6 * ((j == 2 || j == 3) ? L : 1.0);
      Vector4d p = q4, m = q4;
      p(j) += h;
      m(j) -= h;
      fd.col(j) = (q.forces(p) - q.forces(m)) / (2 * h);
    }
    const Matrix4d k = q.tangent(q4);
    EXPECT_LT((fd - k).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff(), 1e-7);
    EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-12 * k.cwiseAbs().maxCoeff());
  }
}

TEST(Quartic2d, MidSideForceVanishesAndCommitRevertKeepT) {
  // eq. 2.26: after compute() the trial t makes T = 0; commit/revert manage t.
  const double L = 5.0;
  const QuarticShape2d imp = chord::beam::quartic2d_imperfection(L, {0.01, 0.015, 0.012});
  Quartic2d q({1e4, 10.0}, L, imp);
  const Eigen::Vector3d chord(0.05, -0.03, -2e-3);
  const auto r = q.compute(chord);
  const double t = q.trial_t();
  EXPECT_NE(t, 0.0);
  const Vector4d f = q.forces({chord(0), chord(1), chord(2), t});
  EXPECT_LT(std::abs(f(3)), 1e-12 * f.head<2>().cwiseAbs().maxCoeff());
  EXPECT_EQ(f.head<3>(), r.force);
  EXPECT_EQ(q.committed_t(), 0.0);
  q.revert();
  EXPECT_EQ(q.trial_t(), 0.0);
  q.compute(chord);
  q.commit();
  EXPECT_EQ(q.committed_t(), t);
  // From a committed t the same state gives the same t.
  q.compute(chord);
  EXPECT_NEAR(q.trial_t(), t, 1e-14 * L);
}

TEST(Quartic2d, ImperfectionOffsetsRoundTrip) {
  // The quartic through (θ1ⁱ, θ2ⁱ, tⁱ) passes through the offsets at 0.25L, 0.5L, 0.75L.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 50; ++n) {
    const double L = 0.5 + 100.0 * (1.0 + unit(rng));
    const std::array<double, 3> y = {0.01 * L * unit(rng), 0.01 * L * unit(rng),
                                     0.01 * L * unit(rng)};
    const QuarticShape2d s = chord::beam::quartic2d_imperfection(L, y);
    for (int i = 0; i < 3; ++i) {
      const double v = chord::beam::quartic2d_shape(L, s, (0.25 * (i + 1) - 0.5) * L);
      worst = std::max(worst, std::abs(v - y[i]) / L);
      EXPECT_NEAR(v, y[i], 1e-13 * L);
    }
    EXPECT_NEAR(chord::beam::quartic2d_shape(L, s, -0.5 * L), 0.0, 1e-13 * L);
    EXPECT_NEAR(chord::beam::quartic2d_shape(L, s, 0.5 * L), 0.0, 1e-13 * L);
    const double h = 1e-6 * L;
    const double slope1 = (chord::beam::quartic2d_shape(L, s, -0.5 * L + h) -
                           chord::beam::quartic2d_shape(L, s, -0.5 * L - h)) /
                          (2 * h);
    const double slope2 = (chord::beam::quartic2d_shape(L, s, 0.5 * L + h) -
                           chord::beam::quartic2d_shape(L, s, 0.5 * L - h)) /
                          (2 * h);
    EXPECT_NEAR(slope1, s.theta1, 1e-8);
    EXPECT_NEAR(slope2, s.theta2, 1e-8);
  }
  // A symmetric arch-like shape has antisymmetric end slopes.
  const QuarticShape2d arch = chord::beam::quartic2d_imperfection(431.8, {5.2, 6.93, 5.2});
  EXPECT_NEAR(arch.theta1, -arch.theta2, 1e-15);
  EXPECT_GT(arch.theta1, 0.0);
  EXPECT_EQ(arch.t, 6.93);
  std::printf("[ measured ] imperfection round trip: worst |v - offset|/L = %.3e\n", worst);
}

// An element brought to (rho, move, q) through steps of at most 0.6 rad, committed.
struct Walk {
  double rho;
  Eigen::Vector2d move;
  Eigen::Vector3d q;
};

Vector6d walk_to(BeamElement2d<Quartic2d>& e, const Eigen::Vector2d& x1, const Eigen::Vector2d& x2,
                 const Walk& w) {
  const int n = 1 + static_cast<int>(std::abs(w.rho) / 0.6);
  Vector6d u, f;
  for (int i = 1; i <= n; ++i) {
    const double a = static_cast<double>(i) / n;
    u = configuration(e.chord(), x1, x2, a * w.rho, a * w.move, a * w.q);
    e.compute_global(u, false, f, nullptr);
    e.commit();
  }
  return u;
}

TEST(Quartic2d, GlobalTangentMatchesFiniteDifferencesOfGlobalForces) {
  // eq. 2.1–2.3 with 2.26/2.29: the element tangent is the derivative of its global
  // forces, t re-solved at each perturbed state, at large-displacement imperfect states.
  // Steps are small (1e-7) because in slender elements t is stiffly coupled to Δ
  // (dt/dΔ ~ EA·L²/EI · O(t/L)), so the forces curve on a displacement scale ~1e-3 L.
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0, worst_sym = 0.0;
  for (int n = 0; n < 40; ++n) {
    const double L = 1.0 + 4.5 * (1.0 + unit(rng));
    const double psi = kPi * unit(rng);
    const Eigen::Vector2d x1(10 * unit(rng), 10 * unit(rng));
    const Eigen::Vector2d x2 = x1 + L * Eigen::Vector2d(std::cos(psi), std::sin(psi));
    const double EI = 1.0 + 0.5 * unit(rng);
    const double slenderness = 115.0 + 85.0 * unit(rng);  // L/r
    const double EA = EI * slenderness * slenderness / (L * L);
    const double strain = 25.0 / (slenderness * slenderness);  // |Δ|/L: P up to 25 EI/L²
    const std::array<double, 3> offsets = {0.01 * L * unit(rng), 0.01 * L * unit(rng),
                                           0.01 * L * unit(rng)};
    const QuarticShape2d imp = chord::beam::quartic2d_imperfection(L, offsets);
    BeamElement2d<Quartic2d> e({0, 1}, Chord2d(x1, x2), Quartic2d({EA, EI}, L, imp));
    const Walk w{5.0 * unit(rng), Eigen::Vector2d(2 * L * unit(rng), 2 * L * unit(rng)),
                 Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), strain * L * unit(rng))};
    walk_to(e, x1, x2, w);
    // A trial off the committed state.
    const Vector6d u =
        configuration(e.chord(), x1, x2, w.rho + 0.3 * unit(rng),
                      w.move + 0.1 * L * Eigen::Vector2d(unit(rng), unit(rng)),
                      Eigen::Vector3d(0.1 * unit(rng), 0.1 * unit(rng), strain * L * unit(rng)));
    Vector6d f;
    Matrix6d k;
    e.compute_global(u, true, f, &k);
    Matrix6d fd;
    for (int j = 0; j < 6; ++j) {
      const double h = 1e-7 * ((j == 2 || j == 5) ? 1.0 : L);
      Vector6d up = u, um = u, fp, fm;
      up(j) += h;
      um(j) -= h;
      e.compute_global(up, false, fp, nullptr);
      e.compute_global(um, false, fm, nullptr);
      fd.col(j) = (fp - fm) / (2 * h);
    }
    const double err = (fd - k).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
    const double sym = (k - k.transpose()).cwiseAbs().maxCoeff() / k.cwiseAbs().maxCoeff();
    worst = std::max(worst, err);
    worst_sym = std::max(worst_sym, sym);
    EXPECT_LT(err, 1e-6) << "case " << n;
    EXPECT_LT(sym, 1e-10);
  }
  std::printf("[ measured ] quartic global tangent: worst FD rel error %.3e, asymmetry %.3e\n",
              worst, worst_sym);
}

TEST(Quartic2d, RigidBodyMotionOfUnloadedElementGivesZeroForces) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (int n = 0; n < 20; ++n) {
    const double L = 2.0, EI = 1.0, EA = 1e4;
    const Eigen::Vector2d x1(unit(rng), unit(rng)), x2 = x1 + Eigen::Vector2d(1.2, -1.6);
    const QuarticShape2d imp =
        n % 2 ? QuarticShape2d{} : chord::beam::quartic2d_imperfection(L, {0.02, 0.03, 0.01});
    BeamElement2d<Quartic2d> e({0, 1}, Chord2d(x1, x2), Quartic2d({EA, EI}, L, imp));
    const Walk w{8.0 * unit(rng), Eigen::Vector2d(5 * unit(rng), 5 * unit(rng)),
                 Eigen::Vector3d::Zero()};
    const Vector6d u = walk_to(e, x1, x2, w);
    Vector6d f;
    Matrix6d k;
    e.compute_global(u, true, f, &k);
    const double size = f.cwiseAbs().maxCoeff() / EA;
    worst = std::max(worst, size);
    EXPECT_LT(size, 1e-12) << "rotation " << w.rho;
    EXPECT_NEAR(e.committed_rotation(), w.rho, 1e-12);
    EXPECT_LT(std::abs(e.local().trial_t()), 1e-12 * L);
  }
  std::printf("[ measured ] quartic rigid-body motion: worst |f|/EA = %.3e\n", worst);
}

TEST(Quartic2d, ElementInterfaceAndReport) {
  // chord::Element path: total displacements in, force and stiffness out; report names.
  const Eigen::Vector2d x1(0, 0), x2(0, 3);
  BeamElement2d<Quartic2d> e({4, 7}, Chord2d(x1, x2), Quartic2d({1e3, 1.0}, 3.0));
  EXPECT_EQ(e.nodes(), (std::vector<int>{4, 7}));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u(4) = -1e-3;  // shorten the column
  u(2) = 0.01;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(6);
  chord::ElementTrial trial{u, zero};
  chord::ElementResponse response;
  e.compute(trial, response);
  ASSERT_EQ(response.force.size(), 6);
  ASSERT_EQ(response.stiffness.rows(), 6);
  e.commit();
  const chord::ElementReport report = e.report();
  std::map<std::string, double> r(report.begin(), report.end());
  for (const char* name : {"M1", "M2", "F", "t", "Fx1", "Fy1", "Mz1", "Fx2", "Fy2", "Mz2"})
    EXPECT_EQ(r.count(name), 1u) << name;
  EXPECT_LT(r["F"], 0.0);
  EXPECT_DOUBLE_EQ(r["Mz1"], r["M1"]);
  EXPECT_DOUBLE_EQ(r["Fy2"], response.force(4));
  // Forces only, into the same response (ElementResponse: it holds the element's previous
  // one): the forces are set again, the stiffness is left (not read without the tangent).
  trial.want_tangent = false;
  const Eigen::VectorXd forces = response.force;
  const double* storage = response.force.data();
  e.compute(trial, response);
  ASSERT_EQ(response.force.size(), 6);
  EXPECT_EQ(response.force.data(), storage);
  EXPECT_LT((response.force - forces).norm(), 1e-9 * forces.norm());
}

}  // namespace
