// End to end through `chord run`: cantilever_moment_cycles.yaml, a `cubic` cantilever of
// `rectangular` section in `menegotto_pinto` steel under a cyclic tip rotation (uniform
// moment). The tip reaction must equal the section moment M(kappa) = sum a_i y_i s_i(kappa y_i)
// over the 20 monitoring layers, each layer following the closed-form Menegotto-Pinto branches
// (virgin, first and second reversal, Filippou et al. 1983) written out here from the papers.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "run_chord.hpp"

namespace {

constexpr double fy = 250.0, E = 200000.0, b = 0.01, ey = fy / E;
constexpr double R0 = 20.0, cR1 = 0.925, cR2 = 0.15;
constexpr double width = 50.0, depth = 100.0, L = 200.0, amplitude = 0.025;
constexpr int layers = 20;

double gmp(double e, double er, double sr, double e0, double s0, double R) {
  const double x = (e - er) / (e0 - er);
  return sr + (s0 - sr) * (b * x + (1.0 - b) * x / std::pow(1.0 + std::pow(x, R), 1.0 / R));
}
double curvature(double xi) { return R0 * (1.0 - cR1 * xi / (cR2 + xi)); }

/// Stress of a fibre whose strain goes 0 -> e1 -> -e1 -> (current) e, at phase 1, 2 or 3.
double fibre_stress(double e1, int phase, double e) {
  if (e1 == 0.0) return 0.0;
  const double s = e1 > 0.0 ? 1.0 : -1.0;
  if (phase == 1) return gmp(e, 0.0, 0.0, s * ey, s * fy, R0);
  // First reversal at (e1, s1), heading to -s; no strain reached on that side before (0).
  const double s1 = gmp(e1, 0.0, 0.0, s * ey, s * fy, R0);
  const double a = (E * e1 - s1 - s * fy * (1.0 - b)) / (E * (1.0 - b));
  const double Ra = curvature(std::abs(0.0 - a) / ey);
  if (phase == 2) return gmp(e, e1, s1, a, s1 + E * (a - e1), Ra);
  // Second reversal at (-e1, s2), heading to +s; the extreme on that side is e1.
  const double s2 = gmp(-e1, e1, s1, a, s1 + E * (a - e1), Ra);
  const double c = (-E * e1 - s2 + s * fy * (1.0 - b)) / (E * (1.0 - b));
  const double Rc = curvature(std::abs(e1 - c) / ey);
  return gmp(e, -e1, s2, c, s2 + E * (c + e1), Rc);
}

/// Section moment for the curvature history of the run at pseudo-time t.
double section_moment(double t, double kappa) {
  const int phase = t <= 1.0 ? 1 : (t <= 3.0 ? 2 : 3);
  const double kappa_max = amplitude / L;
  const double h = depth / layers;
  double M = 0.0;
  for (int i = 0; i < layers; ++i) {
    const double y = -depth / 2.0 + (i + 0.5) * h;
    M += width * h * y * fibre_stress(kappa_max * y, phase, kappa * y);
  }
  return M;
}

TEST(ConcreteSteelRun, CantileverMomentCurvatureFollowsTheMenegottoPintoLayerSum) {
  const std::string out = chord_test::output_path("cantilever_moment_cycles");
  const chord_test::RunResult r =
      chord_test::run_chord("run '" + std::string(CONCRETE_STEEL_TEST_DIR) +
                            "/cantilever_moment_cycles.yaml' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  auto history = chord_test::read_history(out);
  const auto& time = history.at("time");
  const auto& rotation = history.at("node5.rz");
  const auto& moment = history.at("reaction.node5.rz");
  ASSERT_EQ(time.size(), 125u);  // one row per step
  double worst = 0.0, peak = 0.0;
  for (std::size_t i = 0; i < time.size(); ++i) {
    const double expected = section_moment(time[i], rotation[i] / L);
    worst = std::max(worst, std::abs(moment[i] - expected));
    peak = std::max(peak, std::abs(expected));
  }
  // 5 yield curvatures: the moment nears the plastic moment fy b d^2/4 = 3.125e7 (the 20
  // layers integrate |y| exactly) while the elastic-limit moment is fy b d^2/6 (1 + 1/20).
  EXPECT_GT(peak, 0.9 * fy * width * depth * depth / 4.0);
  EXPECT_LT(peak, fy * width * depth * depth / 4.0 * (1.0 + 5.0 * b));
  // Tolerance: with a uniform moment and no axial force the tip reaction is the section
  // moment whatever the geometry, and the cubic element represents a uniform curvature
  // exactly, so only the equilibrium tolerance (1e-10 of 1e6 N mm = 1e-4 N mm) and rounding
  // remain: measured 5e-5 N mm (1.6e-12 of the peak). 1e-9 of the peak (0.03 N mm) bounds it.
  EXPECT_LT(worst, 1e-9 * peak) << "worst |M - M_closed| = " << worst << " of " << peak;
  std::printf("cantilever_moment_cycles: worst |M - M_closed| = %.3g N mm, %.2e of the peak %.6g\n",
              worst, worst / peak, peak);
}

}  // namespace

namespace {

TEST(ConcreteSteelRun, PositiveConcreteStrengthIsRefusedWithItsPlace) {
  std::string text = chord_test::read_text(std::string(CONCRETE_STEEL_TEST_DIR) +
                                           "/cantilever_moment_cycles.yaml");
  const std::string steel = "steel: {type: menegotto_pinto, fy: 250, E: 200000, b: 0.01}";
  const auto at = text.find(steel);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, steel.size(), "steel: {type: concrete, fc: 30}");
  const std::string file = chord_test::write_file("concrete_positive_fc.yaml", text);
  const chord_test::RunResult r = chord_test::run_chord(
      "run '" + file + "' --quiet --out '" + chord_test::output_path("concrete_positive_fc") + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("concrete_positive_fc.yaml:11:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("material 'steel': 'fc': must be negative"), std::string::npos)
      << r.output;
}

}  // namespace
