// The parent's shapes of a 2D quartic split (thesis 3.4.1.2, 3.4.2.2; quartic2d_subdivision.hpp):
// the slope of eq. 2.16.b, Simpson's rule for the axial displacement of eq. 2.19, and the
// points it keeps. Cheaper forms of these must give the same bits as the formulas they
// replace: the refinement indicator (eta in the ParaView files) and every split depend on them.

#include <gtest/gtest.h>

#include <array>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <cmath>
#include <random>
#include <vector>

namespace {

using chord::beam::BeamSection2d;
using chord::beam::Chord2d;
using chord::beam::Quartic2d;
using chord::beam::Quartic2dSubdivision;
using chord::beam::QuarticShape2d;
using chord::beam::Vector6d;

// Eq. 2.16.b's slope as the formula reads, evaluated directly.
double slope_formula(double L, const QuarticShape2d& s, double x) {
  const double xi = x / L, sum = s.theta1 + s.theta2, diff = s.theta1 - s.theta2;
  return -0.25 * sum + 2.0 * (0.5 * diff - 8.0 * s.t / L) * xi + 3.0 * sum * xi * xi +
         4.0 * (-2.0 * diff + 16.0 * s.t / L) * xi * xi * xi;
}

// Simpson's rule on 400 intervals, each value weighted as it is taken.
template <class G>
double simpson_formula(double a, double b, const G& g) {
  constexpr int m = 400;
  const double h = (b - a) / m;
  double sum = 0.0;
  for (int k = 0; k <= m; ++k) sum += g(a + h * k) * (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0));
  return sum * h / 3.0;
}

TEST(Quartic2dSubdivision, SlopeCoefficientsGiveTheFormulasBits) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> angle(-0.3, 0.3), fraction(-0.5, 0.5);
  for (int trial = 0; trial < 200; ++trial) {
    const double L = 40.0 + 100.0 * (fraction(random) + 0.5);
    const QuarticShape2d s{angle(random), angle(random), 0.01 * L * angle(random)};
    for (int k = 0; k < 20; ++k) {
      const double x = L * fraction(random);
      EXPECT_EQ(chord::beam::quartic2d_slope(L, s, x), slope_formula(L, s, x));
    }
  }
}

// The integral of values g(a + h·k) given by `g` (as the integrands' fill does).
template <class G>
double simpson_of(double a, double b, const G& g) {
  return chord::beam::simpson_integral(a, b, [&](double a0, double h, double* values, int points) {
    for (int k = 0; k < points; ++k) values[k] = g(a0 + h * k);
  });
}

TEST(Quartic2dSubdivision, SimpsonIsExactForTheDegreeSixIntegrandAndTheFormulasSum) {
  // ∫₀¹ x⁶ dx = 1/7 within Simpson's error bound (b − a)h⁴·max|g⁗|/180 = 2h⁴, h = 1/400.
  const auto g = [](double x) { return x * x * x * x * x * x; };
  EXPECT_NEAR(simpson_of(0.0, 1.0, g), 1.0 / 7.0, 2.0 * std::pow(1.0 / 400.0, 4));
  const auto wavy = [](double x) { return std::sin(3.0 * x) - 0.5 * x * x; };
  for (double b : {-2.5, -0.3, 0.7, 1.9})
    EXPECT_EQ(simpson_of(-1.0, b, wavy), simpson_formula(-1.0, b, wavy));
  // An empty interval: zero, without its sum; NaN stays NaN.
  EXPECT_EQ(simpson_of(0.4, 0.4, wavy), 0.0);
  EXPECT_TRUE(std::isnan(simpson_of(0.4, 0.4, [](double) { return std::nan(""); })));
}

// The integrands' vectorized loops (whichever width this machine runs) give the formula's
// values bit for bit: ε − ½v'² − v'v0' (2D), ε − ½(v'² + w'²) − (v'v0' + w'w0') (3D).
TEST(Quartic2dSubdivision, VectorizedIntegrandsGiveTheFormulasBits) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> angle(-0.3, 0.3), unit(0.0, 1.0);
  std::array<double, chord::beam::kSimpsonIntervals + 1> values2, values3;
  for (int trial = 0; trial < 100; ++trial) {
    const double L = 30.0 + 200.0 * unit(random), eps = 1e-3 * angle(random);
    const QuarticShape2d v{angle(random), angle(random), 0.01 * L * angle(random)};
    const QuarticShape2d v0{0.0, 0.0, 0.003 * L * angle(random)};
    const QuarticShape2d w{angle(random), angle(random), 0.01 * L * angle(random)};
    const QuarticShape2d w0{0.0, 0.0, 0.003 * L * angle(random)};
    const double a = -0.5 * L, h = (L * unit(random)) / chord::beam::kSimpsonIntervals;
    const chord::beam::QuarticSlope2d sv(L, v), sv0(L, v0), sw(L, w), sw0(L, w0);
    chord::beam::axial_integrand_2d(a, h, L, eps, sv, sv0, values2.data());
    chord::beam::axial_integrand_3d(a, h, L, eps, sv, sv0, sw, sw0, values3.data());
    for (int k = 0; k <= chord::beam::kSimpsonIntervals; ++k) {
      const double x = a + h * k;
      const double dv = slope_formula(L, v, x), dv0 = slope_formula(L, v0, x);
      const double dw = slope_formula(L, w, x), dw0 = slope_formula(L, w0, x);
      ASSERT_EQ(values2[static_cast<std::size_t>(k)], eps - 0.5 * dv * dv - dv * dv0) << k;
      ASSERT_EQ(values3[static_cast<std::size_t>(k)],
                eps - 0.5 * (dv * dv + dw * dw) - (dv * dv0 + dw * dw0))
          << k;
    }
  }
}

Quartic2dSubdivision bent_parent(double L) {
  const BeamSection2d section{2.0e5 * 100.0, 2.0e5 * 1000.0};
  const Chord2d chord(Eigen::Vector2d::Zero(), Eigen::Vector2d(L, 0.0));
  const Quartic2d quartic(section, L, QuarticShape2d{0.0, 0.0, 0.002 * L});
  const Eigen::Vector3d q(0.05, -0.03, -0.001 * L);
  Vector6d u;
  u << 0.0, 0.0, q(0), q(2), 0.0, q(1);
  return Quartic2dSubdivision(Eigen::Vector2d::Zero(), chord, quartic, q, 0.004 * L,
                              chord.state(u, 0.0), Eigen::Vector2d::Zero());
}

TEST(Quartic2dSubdivision, KeptAxialDisplacementsAreTheComputedOnes) {
  const double L = 120.0;
  const Quartic2dSubdivision parent = bent_parent(L);
  // More points than are kept, asked for in turns: each value the one a fresh parent gives.
  const std::vector<double> xs{-0.5 * L, -0.25 * L, 0.0,     0.25 * L, 0.5 * L,
                               -0.4 * L, 0.1 * L,   0.3 * L, -0.1 * L};
  for (int round = 0; round < 3; ++round)
    for (double x : xs) {
      const Quartic2dSubdivision fresh = bent_parent(L);
      EXPECT_EQ(parent.axial_displacement(x), fresh.axial_displacement(x)) << x;
      EXPECT_EQ(parent.current_point(x), fresh.current_point(x)) << x;
    }
  EXPECT_EQ(parent.axial_displacement(-0.5 * L), 0.0);  // from end 1
  // Eq. 2.19 by the formulas: u(x) = ∫ ε − ½v'² − v'v0' from −L/2.
  const QuarticShape2d v = parent.shape(), v0 = parent.imperfection();
  const double eps =
      parent.axial_displacement(0.5 * L) - simpson_formula(-0.5 * L, 0.5 * L, [&](double s) {
        const double dv = slope_formula(L, v, s), dv0 = slope_formula(L, v0, s);
        return -0.5 * dv * dv - dv * dv0;
      });
  for (double x : xs)
    EXPECT_NEAR(parent.axial_displacement(x),
                simpson_formula(-0.5 * L, x,
                                [&](double s) {
                                  const double dv = slope_formula(L, v, s),
                                               dv0 = slope_formula(L, v0, s);
                                  return eps / L - 0.5 * dv * dv - dv * dv0;
                                }),
                1e-12 * L);
}

}  // namespace
