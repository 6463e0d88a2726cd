// Dynamic analysis acceptance (issue 5): energy conservation of the trapezoidal rule, HHT-α
// numerical dissipation, the elastic dome of Appendix B.6, the Rayleigh-damped frame of thesis
// 6.5.3 and Lee's frame under a slowly increasing force (Appendix B.3.3) or a prescribed
// displacement history (B.3.4). Every run goes through the `chord` executable.

#include "run_chord.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <numbers>
#include <utility>

using namespace chord_test;

namespace {

using History = std::map<std::string, std::vector<double>>;
using Edits = std::vector<std::pair<std::string, std::string>>;

/// Apply text replacements (each must match once at least) to a run file's text.
std::string edited(std::string text, const Edits& edits) {
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "no '" << from << "' in the run file";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

/// Run a run file given as text; expect success and a completed status.
History run_text(const std::string& text, const std::string& name) {
  const std::string path = write_file(name + ".yaml", text);
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed") << name;
  return read_history(out);
}

/// Run a shipped configuration, optionally edited (the edited copy lives in the test output
/// folder: none of the shipped dynamic files refers to a file relative to itself except the
/// building, which is not edited here).
History run_config(const std::string& config, const std::string& name, const Edits& edits = {}) {
  if (edits.empty()) {
    const std::string out = output_path(name);
    const RunResult r = run_chord("run '" + source_path(config) + "' --out '" + out + "' --quiet");
    EXPECT_EQ(r.exit_code, 0) << name << ": " << r.output;
    EXPECT_EQ(summary_field(out, "status"), "completed") << name;
    return read_history(out);
  }
  return run_text(edited(read_text(source_path(config)), edits), name);
}

/// A CSV file (header first) as rows of strings.
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

/// ω of every mode in modes.csv.
std::vector<double> read_omegas(const std::string& directory) {
  std::vector<double> omega;
  for (const auto& row : read_csv(directory + "/modes.csv")) omega.push_back(std::stod(row.at(1)));
  return omega;
}

/// Linear interpolation of y(x) on a monotonic table (x increasing or decreasing).
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double lo = std::min(x[i - 1], x[i]), hi = std::max(x[i - 1], x[i]);
    if (at >= lo && at <= hi && hi > lo)
      return y[i - 1] + (at - x[i - 1]) / (x[i] - x[i - 1]) * (y[i] - y[i - 1]);
  }
  return std::nan("");
}

int sign_changes(const std::vector<double>& v, std::size_t from, std::size_t to) {
  int n = 0;
  for (std::size_t i = from + 1; i < to && i < v.size(); ++i)
    if ((v[i] > 0.0) != (v[i - 1] > 0.0)) ++n;
  return n;
}

// ---------------------------------------------------------------------------------------
// Two-mass shear model: ground -k1- m1 -k2- m2 along x (springs; the other freedoms
// restrained), so that K = [[k1 + k2, -k2], [-k2, k2]] and M = diag(m1, m2) exactly.

std::string shear_model(double m1, double m2, double k1, double k2, const std::string& integrator,
                        double dt, int steps, double pulse_force) {
  std::ostringstream os;
  os.precision(17);
  os << "title: two-mass shear model\n"
        "dimension: 2\n"
        "nodes:\n  1: [0, 0]\n  2: [0, 1]\n  3: [0, 2]\n"
        "elements:\n"
        "  - {type: spring, nodes: [1, 2], k: [" << k1 << ", 0, 0]}\n"
        "  - {type: spring, nodes: [2, 3], k: [" << k2 << ", 0, 0]}\n"
        "  - {type: lumped_mass, node: 2, mass: " << m1 << "}\n"
        "  - {type: lumped_mass, node: 3, mass: " << m2 << "}\n"
        "restraints:\n  - {node: 1, dofs: all}\n  - {nodes: [2, 3], dofs: [uy, rz]}\n"
        "loads:\n  varying:\n"
        "    - {node: 3, dof: ux, force: " << pulse_force << ", curve: pulse}\n"
        "analysis:\n  type: dynamic\n  integrator: " << integrator << "\n"
        "  curves:\n    pulse: {points: [[0, 0], [" << 2 * dt << ", 1], [" << 4 * dt << ", 0], [1.0e6, 0]]}\n"
        "  stages:\n    - {end: " << dt * steps << ", steps: " << steps << "}\n"
        "  solution:\n    reference: {force: " << pulse_force << ", moment: " << pulse_force << "}\n"
        "output:\n  track:\n"
        "    - {node: 2, dof: ux}\n    - {node: 3, dof: ux}\n"
        "    - {velocity: {node: 2, dof: ux}}\n    - {velocity: {node: 3, dof: ux}}\n";
  return os.str();
}

struct ShearModel {
  Eigen::Matrix2d K, M;
  ShearModel(double m1, double m2, double k1, double k2) {
    K << k1 + k2, -k2, -k2, k2;
    M << m1, 0.0, 0.0, m2;
  }
  double energy(const Eigen::Vector2d& u, const Eigen::Vector2d& v) const {
    return 0.5 * v.dot(M * v) + 0.5 * u.dot(K * u);
  }
};

Eigen::Vector2d at(const History& h, const std::string& a, const std::string& b, std::size_t i) {
  return {h.at(a)[i], h.at(b)[i]};
}

}  // namespace

// ---------------------------------------------------------------------------------------

TEST(DynamicsEnergy, NewmarkTrapezoidalRuleConservesTheEnergyOfALinearSystem) {
  // m1 = 2, m2 = 1, k1 = 2000, k2 = 1000: ω² = 500 and 2000 (ω = 22.4, 44.7 rad/s).
  const double m1 = 2.0, m2 = 1.0, k1 = 2000.0, k2 = 1000.0, dt = 0.005;
  const int pulse_steps = 4, free_steps = 1000;
  const History h = run_text(shear_model(m1, m2, k1, k2, "{type: newmark, beta: 0.25, gamma: 0.5}",
                                         dt, pulse_steps + free_steps, 100.0),
                             "energy_newmark");
  ASSERT_EQ(h.at("time").size(), static_cast<std::size_t>(pulse_steps + free_steps));
  const ShearModel s(m1, m2, k1, k2);
  // Row pulse_steps - 1 is t = 4 dt, where the pulse has ended: free vibration from there on.
  const std::size_t first = pulse_steps - 1;
  const double e0 = s.energy(at(h, "node2.ux", "node3.ux", first),
                             at(h, "velocity.node2.ux", "velocity.node3.ux", first));
  ASSERT_GT(e0, 0.0);
  double worst = 0.0;
  for (std::size_t i = first; i < h.at("time").size(); ++i) {
    const double e = s.energy(at(h, "node2.ux", "node3.ux", i),
                              at(h, "velocity.node2.ux", "velocity.node3.ux", i));
    worst = std::max(worst, std::abs(e / e0 - 1.0));
  }
  std::cout << "free vibration energy " << e0 << ", largest relative change over " << free_steps
            << " steps " << worst << "\n";
  // 1e-8 (the acceptance): the trapezoidal rule conserves ½vᵀMv + ½uᵀKu exactly for a
  // linear system; what is left is round-off of the solves and of the 12-digit history.csv.
  EXPECT_LT(worst, 1e-8);
}

TEST(DynamicsHht, AlphaMinusOneTenthDampsTheHighModeAndKeepsTheLowModePeriod) {
  // m1 = 1 on k1 = 40 to the ground, a light m2 = 0.01 on a stiff k2 = 400: ω1 = 6.29 and
  // ω2 = 201 rad/s. dt = 0.01 s: ω1 dt = 0.063 (100 steps a period), ω2 dt = 2.0.
  const double m1 = 1.0, m2 = 0.01, k1 = 40.0, k2 = 400.0, dt = 0.01;
  const int steps = 1000;
  const ShearModel s(m1, m2, k1, k2);
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> modes(s.K, s.M);
  const Eigen::Matrix2d phi = modes.eigenvectors();  // M-orthonormal, ascending ω
  const Eigen::Vector2d omega = modes.eigenvalues().cwiseSqrt();
  ASSERT_GT(omega[1] / omega[0], 30.0);

  struct Modal {
    std::vector<double> t, q1, e1, e2;
  };
  auto modal = [&](const History& h) {
    Modal m;
    for (std::size_t i = 0; i < h.at("time").size(); ++i) {
      const Eigen::Vector2d q = phi.transpose() * s.M * at(h, "node2.ux", "node3.ux", i);
      const Eigen::Vector2d qd =
          phi.transpose() * s.M * at(h, "velocity.node2.ux", "velocity.node3.ux", i);
      m.t.push_back(h.at("time")[i]);
      m.q1.push_back(q[0]);
      m.e1.push_back(0.5 * (qd[0] * qd[0] + omega[0] * omega[0] * q[0] * q[0]));
      m.e2.push_back(0.5 * (qd[1] * qd[1] + omega[1] * omega[1] * q[1] * q[1]));
    }
    return m;
  };
  const Modal hht = modal(run_text(shear_model(m1, m2, k1, k2, "{type: hht, alpha: -0.1}", dt, steps, 1.0),
                                   "hht_two_modes"));
  const Modal newmark = modal(run_text(
      shear_model(m1, m2, k1, k2, "{type: newmark, beta: 0.25, gamma: 0.5}", dt, steps, 1.0),
      "newmark_two_modes"));
  const std::size_t first = 4, last = hht.t.size() - 1;  // row 4: t = 5 dt, after the pulse
  const double hht_high = hht.e2[last] / hht.e2[first], hht_low = hht.e1[last] / hht.e1[first];
  const double newmark_high = newmark.e2[last] / newmark.e2[first];
  std::cout << "high-mode energy after " << last - first << " free steps: HHT x" << hht_high
            << ", Newmark x" << newmark_high << "; low-mode energy HHT x" << hht_low << "\n";
  ASSERT_GT(hht.e2[first], 1e-3 * hht.e1[first]) << "the pulse must excite the high mode";
  // The trapezoidal rule keeps each modal energy of a linear system (round-off only); HHT with
  // α = −0.1 has a spectral radius well below 1 at ω2·dt = 2 (0.818 at ω·dt → ∞): after ~1000
  // steps the high mode must have lost all but a trace, 1e-3 being a generous ceiling.
  EXPECT_NEAR(newmark_high, 1.0, 1e-8);
  EXPECT_LT(hht_high, 1e-3);
  // HHT's numerical damping vanishes like (ω·dt)³ at small ω·dt: at ω1·dt = 0.063 the low mode
  // must keep more than 90 % of its energy over 10 s (measured: it loses 0.03 %).
  EXPECT_GT(hht_low, 0.9);

  // Low-mode period from the zero crossings of its modal coordinate (linearly interpolated).
  std::vector<double> crossings;
  for (std::size_t i = first + 1; i < hht.q1.size(); ++i)
    if ((hht.q1[i] > 0.0) != (hht.q1[i - 1] > 0.0))
      crossings.push_back(hht.t[i - 1] + dt * hht.q1[i - 1] / (hht.q1[i - 1] - hht.q1[i]));
  ASSERT_GE(crossings.size(), 10u);
  const double period = 2.0 * (crossings.back() - crossings.front()) /
                        static_cast<double>(crossings.size() - 1);
  const double exact = 2.0 * std::numbers::pi / omega[0];
  std::cout << "low-mode period (HHT) " << period << " s, exact " << exact << " s ("
            << 100.0 * (period / exact - 1.0) << " %)\n";
  // 1 % (the acceptance); HHT's period elongation at ω1·dt = 0.063 is ~0.05 %, and the
  // interpolated crossings averaged over ~30 half periods add less than 0.01 %.
  EXPECT_NEAR(period, exact, 0.01 * exact);
}

// ---------------------------------------------------------------------------------------
// Elastic dome (thesis 7.6.5, Appendix B.6): 18 3D quartic elements.

namespace {

/// The skip reason when the 3D quartic element is not registered yet, else empty.
std::string dome_unavailable(const std::string& config) {
  const RunResult r = run_chord("check '" + source_path(config) + "'");
  if (r.exit_code != 0 && r.output.find("3D quartic is not available") != std::string::npos)
    return r.output;
  return {};
}

/// The first mode whose largest component is the crown's vertical translation (the
/// axisymmetric mode that the crown load excites), and its ω.
std::pair<int, double> first_axisymmetric_mode(const std::string& directory) {
  const auto omegas = read_omegas(directory);
  for (std::size_t m = 0; m < omegas.size(); ++m)
    for (const auto& row : read_csv(directory + "/mode_shapes.csv"))
      if (std::stoi(row.at(0)) == static_cast<int>(m) + 1 && row.at(1) == "13" && row.at(2) == "uz" &&
          std::abs(std::stod(row.at(3))) > 0.999)
        return {static_cast<int>(m) + 1, omegas[m]};
  return {0, 0.0};
}

void check_dome_period(const std::string& config, const std::string& name, bool linear) {
  std::string text = read_text(source_path(config));
  if (linear)  // every member an elastic_beam instead of a quartic element
    for (auto at = text.find("type: quartic,"); at != std::string::npos; at = text.find("type: quartic,", at))
      text.replace(at, 14, "type: elastic_beam,");
  const std::string path = write_file(name + ".yaml", text);
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto omegas = read_omegas(out);
  ASSERT_GE(omegas.size(), 6u);
  const auto [mode, omega] = first_axisymmetric_mode(out);
  ASSERT_GT(mode, 0) << "no mode with the crown's vertical translation largest among " << omegas.size();
  const double period = 2.0 * std::numbers::pi / omega;
  std::cout << name << ": mode 1 T = " << 2.0 * std::numbers::pi / omegas[0]
            << " s; first axisymmetric mode (" << mode << ") T = " << period << " s (thesis 0.155 s)\n";
  // ±2 % (the acceptance): the thesis's T1 is the period of the axisymmetric mode
  // (its dashpots are 5 % of critical at ω = 226827 / (0.1 × 56145.3) = 40.40 rad/s, T =
  // 0.1555 s); the twisting and swaying modes the crown load does not excite come lower.
  EXPECT_NEAR(period, 0.155, 0.02 * 0.155);
}

}  // namespace

TEST(ElasticDome, FirstAxisymmetricPeriodOfTheLinearModelIsTheThesisT1) {
  // The same geometry, sections and masses with linear elastic_beam members: at rest the
  // quartic's tangent is the linear Euler-Bernoulli stiffness, so this checks the data of
  // dome_eigen.yaml independently of the 3D quartic element.
  check_dome_period("configs/dynamic/dome_eigen.yaml", "dome_eigen_linear", true);
}

TEST(ElasticDome, EigenAnalysisFirstAxisymmetricPeriodIs0155s) {
  const std::string unavailable = dome_unavailable("configs/dynamic/dome_eigen.yaml");
  if (!unavailable.empty()) GTEST_SKIP() << unavailable;
  check_dome_period("configs/dynamic/dome_eigen.yaml", "dome_eigen", false);
}

TEST(ElasticDome, DynamicRunOfAppendixB6Completes200Steps) {
  const std::string unavailable = dome_unavailable("configs/dynamic/dome_dynamic.yaml");
  if (!unavailable.empty()) GTEST_SKIP() << unavailable;
  const History h = run_config("configs/dynamic/dome_dynamic.yaml", "dome_dynamic");
  ASSERT_EQ(h.at("time").size(), 200u);
  EXPECT_NEAR(h.at("time").back(), 0.5, 1e-12);
  double peak = 0.0;
  for (double u : h.at("node13.uz")) peak = std::max(peak, std::abs(u));
  std::cout << "dome: peak crown displacement " << peak << " m\n";
  EXPECT_GT(peak, 0.0);
}

// ---------------------------------------------------------------------------------------
// Frame with Rayleigh damping (thesis 6.5.3).

namespace {

const Edits mass_proportional = {
    {"  - {type: rayleigh, section: column, a2", "  # - {type: rayleigh, section: column, a2"},
    {"  - {type: rayleigh, section: beam, a2", "  # - {type: rayleigh, section: beam, a2"},
    {"  # - {type: rayleigh, mass_per_length: 1000, a1", "  - {type: rayleigh, mass_per_length: 1000, a1"}};

/// Static drift of the frame under 2 × 15 kN at the beam level (one load step, no masses);
/// `name` keeps the output folders of tests that ctest runs in parallel apart.
double static_drift(const std::string& name) {
  std::string text = read_text(source_path("configs/dynamic/rayleigh_frame_force.yaml"));
  text = text.substr(0, text.find("  - {type: cubic_mass"));
  text += "restraints:\n  - {nodes: [1, 5], dofs: all}\n"
          "loads:\n  reference:\n    - {nodes: [2, 4], dof: ux, force: 15000.0}\n"
          "analysis:\n  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 1}\n"
          "output:\n  track:\n    - {node: 2, dof: ux}\n";
  const History h = run_text(text, name);
  return h.at("node2.ux").back();
}

double peak(const std::vector<double>& v) {
  double p = 0.0;
  for (double x : v) p = std::max(p, std::abs(x));
  return p;
}

}  // namespace

TEST(RayleighFrame, ForceExcitationMassAndStiffnessProportionalGiveTheSameResponse) {
  const History k = run_config("configs/dynamic/rayleigh_frame_force.yaml", "rayleigh_force_stiffness");
  const History m = run_config("configs/dynamic/rayleigh_frame_force.yaml", "rayleigh_force_mass", mass_proportional);
  ASSERT_EQ(k.at("node2.ux").size(), m.at("node2.ux").size());
  double difference = 0.0;
  for (std::size_t i = 0; i < k.at("node2.ux").size(); ++i)
    difference = std::max(difference, std::abs(k.at("node2.ux")[i] - m.at("node2.ux")[i]));
  const double p = peak(k.at("node2.ux")), drift = static_drift("rayleigh_force_static");
  std::cout << "force excitation: peak drift " << p << " m (static " << drift
            << "), largest mass/stiffness difference " << difference << " m ("
            << 100.0 * difference / p << " % of the peak)\n";
  // 0.5 % of the peak: both give ξ1 = 5 % (to 0.06 %: ω1 = 15.465 rad/s against the 15.47 used
  // for a1 and a2) and differ only in the damping of the higher modes (≥ 131 rad/s), which
  // forces at the beam level hardly excite; a 10 % error in ξ1 would move the peak by 0.7 %.
  EXPECT_LT(difference, 0.005 * p);
  // The step response overshoots the static drift by exp(−ξπ/√(1−ξ²)) = 85.5 % at 5 %; ±0.02
  // (1 %) leaves room for the one-step ramp (ω1·dt = 0.077: < 0.1 %), Newmark's period error
  // and the geometric nonlinearity of the dynamic run against its static counterpart.
  EXPECT_NEAR(p / drift, 1.855, 0.02);
}

TEST(RayleighFrame, SupportExcitationStiffnessProportionalSettlesMassProportionalDrifts) {
  const History k = run_config("configs/dynamic/rayleigh_frame_support.yaml", "rayleigh_support_stiffness");
  const History m = run_config("configs/dynamic/rayleigh_frame_support.yaml", "rayleigh_support_mass", mass_proportional);
  const double drift = static_drift("rayleigh_support_static");
  auto relative = [](const History& h, std::size_t i) { return h.at("node2.ux")[i] - h.at("node1.ux")[i]; };
  const auto& t = k.at("time");
  const std::size_t n = t.size();
  // Stiffness-proportional: K times a rigid-body motion is zero, so the drift relative to the
  // moving ground settles at the static drift, as under the equivalent forces.
  double worst = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (t[i] >= 8.0) worst = std::max(worst, std::abs(relative(k, i) / drift - 1.0));
  // 0.5 %: by t = 8 s the transient has decayed to exp(−ξ ω1 t) = 2e-3 of its initial 85 %
  // overshoot, 0.2 % of the static drift.
  std::cout << "support excitation, stiffness-proportional: drift at 10 s " << relative(k, n - 1)
            << " m, static " << drift << " m, largest deviation after 8 s " << 100.0 * worst << " %\n";
  EXPECT_LT(worst, 0.005);
  // Mass-proportional: the damping force a1·m·v acts on the absolute velocity, here the
  // ground's −6t, and pushes the frame ever further: quasi-static linear theory gives a drift
  // δ(1 − a1²/ω1² + a1 t) growing at a1·δ per second (a1 = 1.547 1/s).
  const double a1 = 1.547;
  std::size_t i8 = 0;
  while (t[i8] < 8.0) ++i8;
  const double slope = (relative(m, n - 1) - relative(m, i8)) / (t[n - 1] - t[i8]);
  std::cout << "support excitation, mass-proportional: drift at 10 s " << relative(m, n - 1)
            << " m (" << relative(m, n - 1) / drift << " x static), growing at " << slope
            << " m/s (linear theory " << a1 * drift << ")\n";
  EXPECT_GT(relative(m, n - 1), 10.0 * drift);
  // 10 %: the linear rate a1·δ, less the geometric nonlinearity of drifts of 0.37–0.41 m
  // (12–14 % of the storey height) in chord's quartic members (measured: 4 % slower).
  EXPECT_NEAR(slope, a1 * drift, 0.1 * a1 * drift);
}

// ---------------------------------------------------------------------------------------
// Lee's frame (thesis 7.6.1, Appendix B.3.3 and B.3.4).

namespace {

struct StaticPath {
  std::vector<double> load, deflection;  // up to the limit load or up to the snap-back
};

/// configs/lee_frame_5.yaml's path of node 3: up to the limit load (load increasing) or up
/// to the snap-back (deflection increasing downwards).
StaticPath lee_static_path(bool to_snap_back, const std::string& name) {
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + source_path("configs/lee_frame_5.yaml") + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const History h = read_history(out);
  StaticPath p{{0.0}, {0.0}};
  for (std::size_t i = 0; i < h.at("load_factor").size(); ++i) {
    const double lambda = h.at("load_factor")[i], u = h.at("node3.uy")[i];
    if (to_snap_back ? u > p.deflection.back() : lambda < p.load.back()) break;
    p.load.push_back(lambda);
    p.deflection.push_back(u);
  }
  return p;
}

/// ω1 of Lee's frame with its cubic masses (eigen analysis of the dynamic run file's model).
double lee_omega1() {
  std::string text = read_text(source_path("configs/dynamic/lee_frame_slow_force.yaml"));
  text = text.substr(0, text.find("loads:")) + "analysis:\n  type: eigen\n  modes: 1\n";
  const std::string path = write_file("lee_frame_eigen.yaml", text);
  const std::string out = output_path("lee_frame_eigen");
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return read_omegas(out).at(0);
}

}  // namespace

TEST(LeeFrameDynamic, SlowForceFollowsTheStaticPathThenOscillatesAfterTheLimit) {
  const StaticPath path = lee_static_path(false, "lee_slow_force_static");
  const double limit = path.load.back(), limit_deflection = path.deflection.back();
  ASSERT_NEAR(limit, 1.857, 0.01);
  const double omega1 = lee_omega1();
  const History h = run_config("configs/dynamic/lee_frame_slow_force.yaml", "lee_slow_force");
  const auto& t = h.at("time");
  const auto& u = h.at("node3.uy");
  ASSERT_NEAR(t.back(), 4.0, 1e-9);
  // Before buckling: the load the static path needs for the dynamic deflection, against the
  // load applied (λ = t, a rate r = 1 per second), up to λ = 1.5.
  double worst = 0.0, at_worst = 0.0, worst_deflection = 0.0;
  for (std::size_t i = 0; i < t.size() && t[i] <= 1.5; ++i) {
    const double lambda = interpolate(path.deflection, path.load, u[i]);
    ASSERT_FALSE(std::isnan(lambda)) << "t = " << t[i] << ": deflection " << u[i] << " off the static path";
    if (std::abs(lambda - t[i]) > worst) {
      worst = std::abs(lambda - t[i]);
      at_worst = t[i];
    }
    if (t[i] >= 0.5) {
      const double u_static = interpolate(path.load, path.deflection, t[i]);
      worst_deflection = std::max(worst_deflection, std::abs(u[i] / u_static - 1.0));
    }
  }
  std::cout << "Lee's frame, slow force: omega1 " << omega1 << " rad/s; largest load difference"
            << " from the static path up to lambda 1.5: " << worst << " at t = " << at_worst
            << " (bound r/omega1 = " << 1.0 / omega1 << "); deflections within "
            << 100.0 * worst_deflection << " % from lambda 0.5\n";
  // r/ω1: the dynamic and static paths differ by the inertia forces; for a linear oscillator
  // under a ramp from rest these are (r/ω) sin ωt, and as the frame softens before its limit
  // the oscillation's force amplitude k·A ∝ k^(3/4) only shrinks (adiabatic A ∝ k^(−1/4)).
  EXPECT_LT(worst, 1.0 / omega1);
  // After the limit (λ = 1.857 at t = 1.857 s) the frame snaps through to the far stable
  // branch and oscillates about it: it stays beyond the static limit deflection and crosses
  // its own mean deflection again and again in the last 1.5 s.
  std::size_t i25 = 0;
  while (t[i25] < 2.5) ++i25;
  double mean = 0.0, least = -1e300;
  for (std::size_t i = i25; i < t.size(); ++i) {
    mean += u[i];
    least = std::max(least, u[i]);  // the smallest downward deflection
  }
  mean /= static_cast<double>(t.size() - i25);
  std::vector<double> about_mean;
  for (double x : u) about_mean.push_back(x - mean);
  const int crossings = sign_changes(about_mean, i25, t.size());
  std::cout << "after the limit: mean deflection " << mean << ", smallest " << least
            << " (static limit deflection " << limit_deflection << "), " << crossings
            << " crossings of the mean in 2.5-4 s\n";
  EXPECT_LT(least, limit_deflection);  // never back on the pre-buckling branch (downwards < 0)
  EXPECT_GE(crossings, 6);             // at least 3 full oscillations
}

TEST(LeeFrameDynamic, PrescribedDisplacementFollowsTheStaticPathBeforeTheLimit) {
  const StaticPath path = lee_static_path(true, "lee_displacement_static");
  const double limit_deflection = lee_static_path(false, "lee_displacement_static").deflection.back();
  const History h = run_config("configs/dynamic/lee_frame_displacement.yaml", "lee_displacement");
  const auto& t = h.at("time");
  const auto& u = h.at("node3.uy");
  const auto& reaction = h.at("reaction.node3.uy");
  ASSERT_NEAR(t.back(), 4.0, 1e-9);
  // The prescribed motion: a triangular acceleration pulse of 100 over 0.5 s, then 25 per s.
  // 0.01: the pulse's peak at 0.25 s falls inside a step (0.25 / 0.004 = 62.5), where the
  // trapezoidal velocity update misses a·dt/4 = 0.1 at most (measured 0.0016).
  EXPECT_NEAR(h.at("velocity.node3.uy").back(), -25.0, 0.01);
  double worst = 0.0;
  std::size_t i_snap = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (u[i] >= limit_deflection) {  // up to the deflection of the static limit load
      const double lambda = interpolate(path.deflection, path.load, u[i]);
      worst = std::max(worst, std::abs(-reaction[i] - lambda));
    }
    if (u[i] > path.deflection.back()) i_snap = i + 1;  // past the snap-back's deflection
  }
  const double total_mass = 2.1e-6 * 240.0, peak_acceleration = 100.0;
  std::cout << "Lee's frame, prescribed displacement: largest load difference from the static "
            << "path before the limit " << worst << " (bound " << total_mass * peak_acceleration << ")\n";
  // The carried load differs from the static one by inertia forces: at most the frame's whole
  // mass (2.1e-6 × 240) at the largest prescribed acceleration (100).
  EXPECT_LT(worst, total_mass * peak_acceleration);
  // Past the snap-back's deflection the frame jumps: the carried load swings in sign.
  ASSERT_GT(i_snap, 0u);
  EXPECT_GE(sign_changes(reaction, i_snap, t.size()), 4);
}
