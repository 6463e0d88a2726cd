// Cantilever with a tip mass under P = P' sin(10 t) (thesis 6.5.1; verification catalogue):
// the steady-state amplitude and phase against linear SDOF theory, undamped and 5 % damped,
// and geometric nonlinearity at P' = 100 kN.

#include "run_chord.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

using namespace chord_test;

namespace {

constexpr double E = 210.0e9, L = 3.0, I = 0.1 * 0.1 * 0.1 * 0.1 / 12.0, M = 1000.0;
constexpr double Omega = 10.0, dt = 0.009;
const double k = 3.0 * E * I / (L * L * L);  // tip stiffness of the massless cantilever
const double omega = std::sqrt(k / M);       // 13.944 rad/s

/// Least-squares amplitudes of sin/cos at the given frequencies over t ≥ t0.
Eigen::VectorXd fit(const std::vector<double>& t, const std::vector<double>& u, double t0,
                    const std::vector<double>& frequencies) {
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= t0) rows.push_back(i);
  Eigen::MatrixXd A(rows.size(), 2 * frequencies.size());
  Eigen::VectorXd b(rows.size());
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double ti = t[rows[r]];
    for (std::size_t f = 0; f < frequencies.size(); ++f) {
      A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(2 * f)) = std::sin(frequencies[f] * ti);
      A(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(2 * f + 1)) = std::cos(frequencies[f] * ti);
    }
    b[static_cast<Eigen::Index>(r)] = u[rows[r]];
  }
  return A.colPivHouseholderQr().solve(b);
}

std::map<std::string, std::vector<double>> run(const std::string& config, const std::string& name,
                                               const std::string& edit_from = "",
                                               const std::string& edit_to = "") {
  std::string path = source_path(config);
  if (!edit_from.empty()) {
    std::string text = read_text(path);
    text.replace(text.find(edit_from), edit_from.size(), edit_to);
    path = write_file(name + ".yaml", text);
    // The run file moved: nothing in it is relative to its folder.
  }
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_history(out);
}

}  // namespace

TEST(CantileverTipMass, UndampedSteadyStateMatchesSdofTheory) {
  const auto h = run("configs/dynamic/cantilever_tip_mass.yaml", "tip_mass_undamped");
  // Undamped, the free vibration never decays: fit the forced part (frequency 10) together
  // with the free part at the trapezoidal rule's numerical frequency 2·atan(ωΔt/2)/Δt.
  const double omega_numerical = 2.0 * std::atan(omega * dt / 2.0) / dt;
  const Eigen::VectorXd c = fit(h.at("time"), h.at("node2.uy"), 0.0, {Omega, omega_numerical});
  const double r = Omega / omega;
  const double expected = (1000.0 / k) / (1.0 - r * r);  // in phase with the force
  const double amplitude = std::hypot(c[0], c[1]);
  const double phase = std::atan2(-c[1], c[0]);
  // 1 %: the acceptance; Newmark's own amplitude error at ΩΔt = 0.09 is ~0.1 %.
  std::cout << "undamped forced amplitude " << amplitude << " (SDOF " << expected << ", "
            << 100.0 * (amplitude / expected - 1.0) << " %), phase " << phase << " rad\n";
  EXPECT_NEAR(amplitude, expected, 0.01 * expected);
  EXPECT_NEAR(phase, 0.0, 0.01 * std::numbers::pi);
  // The free part of the response from rest: −r·(P/k)/(1 − r²) sin ωt.
  EXPECT_NEAR(std::hypot(c[2], c[3]), r * expected, 0.01 * r * expected);
}

TEST(CantileverTipMass, DampedSteadyStateMatchesSdofTheory) {
  const auto h = run("configs/dynamic/cantilever_tip_mass_damped.yaml", "tip_mass_damped");
  const double xi = 1394.0 / (2.0 * std::sqrt(k * M));
  ASSERT_NEAR(xi, 0.05, 0.001);
  // After 10 s the transient has decayed by exp(−ξωt) = exp(−7): fit the forced part only.
  const Eigen::VectorXd c = fit(h.at("time"), h.at("node2.uy"), 10.0, {Omega});
  const double r = Omega / omega;
  const double expected = (1000.0 / k) / std::hypot(1.0 - r * r, 2.0 * xi * r);
  const double expected_phase = std::atan2(2.0 * xi * r, 1.0 - r * r);
  std::cout << "damped amplitude " << std::hypot(c[0], c[1]) << " (SDOF " << expected
            << "), phase " << std::atan2(-c[1], c[0]) << " rad (SDOF " << expected_phase << ")\n";
  EXPECT_NEAR(std::hypot(c[0], c[1]), expected, 0.01 * expected);
  EXPECT_NEAR(std::atan2(-c[1], c[0]), expected_phase, 0.01 * expected_phase + 0.005);
}

TEST(CantileverTipMass, LargeForceGeometricNonlinearityLowersTheResponse) {
  // P' = 100 kN: a tip deflection of about a third of the span; the stiffening of the
  // cantilever's large-deflection response lowers the tip's transverse motion per unit
  // load (thesis 6.5.1, fig. 6.3) compared with 100× the linear response.
  const auto linear = run("configs/dynamic/cantilever_tip_mass.yaml", "tip_mass_linear_ref");
  const auto big = run("configs/dynamic/cantilever_tip_mass.yaml", "tip_mass_100kN",
                       "force: 1000.0", "force: 100000.0");
  double peak_linear = 0.0, peak_big = 0.0;
  for (double u : linear.at("node2.uy")) peak_linear = std::max(peak_linear, std::abs(u));
  for (double u : big.at("node2.uy")) peak_big = std::max(peak_big, std::abs(u));
  std::cout << "peak at 100 kN / (100 x peak at 1 kN) = " << peak_big / (100.0 * peak_linear) << "\n";
  EXPECT_LT(peak_big, 0.97 * 100.0 * peak_linear) << "peak linear " << peak_linear << " big " << peak_big;
  EXPECT_GT(peak_big, 0.3 * 100.0 * peak_linear);
}

TEST(RayleighDamping, TargetRatioGivesTheThesisConstants) {
  // `damping: {ratio, omega, proportional}` on a rayleigh element is eq. 6.19 solved for the
  // constants: 5 % at 15.47 rad/s stiffness-proportional is a2 = 2ξ/ω = 0.0064641 — the
  // frame's response must equal the run with a2 given (to the 5 digits of a2 written).
  const std::string config = "configs/dynamic/rayleigh_frame_force.yaml";
  std::string text = read_text(source_path(config));
  for (const char* section : {"column", "beam"}) {
    const std::string from = std::string("section: ") + section + ", a2: 0.0064641";
    const std::string to = std::string("section: ") + section +
                           ", damping: {ratio: 0.05, omega: 15.47, proportional: stiffness}";
    text.replace(text.find(from), from.size(), to);
  }
  const std::string out_a = output_path("rayleigh_given_a2"), out_b = output_path("rayleigh_target");
  const RunResult a = run_chord("run '" + source_path(config) + "' --out '" + out_a + "' --quiet");
  const RunResult b = run_chord("run '" + write_file("rayleigh_target.yaml", text) + "' --out '" +
                                out_b + "' --quiet");
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const auto ha = read_history(out_a), hb = read_history(out_b);
  double peak = 0.0, worst = 0.0;
  for (const auto& [name, values] : ha) {
    if (name.rfind("node", 0) != 0) continue;
    for (std::size_t i = 0; i < values.size(); ++i) {
      peak = std::max(peak, std::abs(values[i]));
      worst = std::max(worst, std::abs(values[i] - hb.at(name)[i]));
    }
  }
  ASSERT_GT(peak, 0.0);
  EXPECT_LT(worst, 1e-4 * peak);  // a2 written to 5 digits: relative difference ~1e-5
}
