// Static 2D verification cases (issue 3 acceptance), run end to end from configs/ the way a
// user runs them: Lee's frame through its snap-back (thesis 7.6.1, Appendix B.3), the shallow
// elastic arch with 2 and 4 elements (7.6.2, Appendix B.4), the square diamond frame (2.4.2),
// the imperfect truss (2.4.3) and a one-element pinned strut approaching the quartic buckling
// load. References are the thesis's numbers or closed-form / independent solutions computed
// here (elastica, shallow-arch theory, second-order strut theory), never chord's own output.

#include "run_chord.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

using namespace chord_test;

namespace {

using History = std::map<std::string, std::vector<double>>;

constexpr double pi = std::numbers::pi;

History run_case(const std::string& config, const std::string& name) {
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + config + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed") << summary_field(out, "message");
  return read_history(out);
}

History run_config(const std::string& config, const std::string& name) {
  return run_case(source_path(config), "static2d_" + name);
}

/// Index of the first local maximum of a series (the limit point of a path).
std::size_t first_peak(const std::vector<double>& x) {
  for (std::size_t i = 0; i + 1 < x.size(); ++i)
    if (x[i + 1] < x[i]) return i;
  return x.empty() ? 0 : x.size() - 1;
}

/// Row whose load factor equals `lambda` (load-control paths step through exact values).
std::size_t row_at(const History& h, double lambda, std::size_t from = 0) {
  const auto& lf = h.at("load_factor");
  for (std::size_t i = from; i < lf.size(); ++i)
    if (std::abs(lf[i] - lambda) < 1e-9) return i;
  ADD_FAILURE() << "no row at load factor " << lambda;
  return 0;
}

// ---------------------------------------------------------------------------------------------
// Lee's frame

TEST(VerificationStatic2d, LeeFrame5FollowsTheSnapBackToTheStopCondition) {
  const std::string out = output_path("static2d_lee_frame_5");
  const History h = run_config("configs/lee_frame_5.yaml", "lee_frame_5");
  const auto& lf = h.at("load_factor");
  const auto& uy = h.at("node3.uy");
  const auto& ux = h.at("node3.ux");
  const auto& phase = h.at("phase");
  ASSERT_GT(lf.size(), 10u);

  // Load control (phase 1) hands over to automatic control (phase 2) at the limit point.
  EXPECT_EQ(phase.front(), 1.0);
  EXPECT_EQ(phase.back(), 2.0);
  const std::size_t peak = first_peak(lf);
  const double limit = lf[peak];
  // Issue 3 acceptance: limit load 1.85-1.87 (literature 1.853, Lee et al. 1968).
  EXPECT_GE(limit, 1.85);
  EXPECT_LE(limit, 1.87);
  // LEE_STAT_5.OUT (Appendix B.3.2.2) prints 1.8570528 as the highest load factor, the first
  // automatic step; 5e-4 is the thesis's quoted precision (1.857).
  EXPECT_NEAR(limit, 1.857, 5e-4);

  // After the peak the load factor falls below zero (fig. 7.11.c) ...
  const double lowest = *std::min_element(lf.begin() + static_cast<long>(peak), lf.end());
  EXPECT_LT(lowest, 0.0);
  // ... and the loaded node's vertical displacement reverses: the snap-back. Lee's frame snaps
  // back by about a tenth of the member length in uy (fig. 7.11.c); 5 (of L = 120) is a
  // reversal no step-size noise can produce.
  double deepest = uy[peak], snap_back = 0.0, deepest_before_reversal = uy[peak];
  for (std::size_t i = peak; i < uy.size(); ++i) {
    deepest = std::min(deepest, uy[i]);
    if (uy[i] - deepest > snap_back) {
      snap_back = uy[i] - deepest;
      deepest_before_reversal = deepest;
    }
  }
  EXPECT_GT(snap_back, 5.0) << "node 3 uy did not reverse after the limit point";
  // ... after which the path goes on downwards past the snap-back (the whole path is followed).
  EXPECT_LT(uy.back(), deepest_before_reversal - 5.0);

  // The run ends by a stop condition of the automatic phase, not by running out of steps.
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("phase 2 (automatic control): stop condition reached"), std::string::npos) << log;
  const bool outside = std::abs(lf.back()) > 2.0 || std::abs(uy.back()) > 120.0 || std::abs(ux.back()) > 120.0;
  EXPECT_TRUE(outside) << "last row inside every stop range: lambda " << lf.back();
  // The automatic control switched freedom on its own (thesis: node 2 ux -> node 5 ux -> node 2 uy).
  EXPECT_NE(log.find("control switched to"), std::string::npos) << log;
}

TEST(VerificationStatic2d, LeeFrame3LimitLoadWithinTwoAndAHalfPercent) {
  const History h = run_config("configs/lee_frame_3.yaml", "lee_frame_3");
  const auto& lf = h.at("load_factor");
  ASSERT_GT(lf.size(), 10u);
  const double limit = lf[first_peak(lf)];
  // Issue 3 acceptance: within 2.5 % of the literature's 1.853.
  EXPECT_NEAR(limit, 1.853, 0.025 * 1.853);
  // LEE_STAT_3.OUT (Appendix B.3.1.2): load control converges at 1.8952 and fails at level 3
  // for the next 0.0008, at 1.8960; the first automatic step reaches 1.8951791. The limit of
  // this model lies in that bracket (5e-5: half a unit of the printed 1.8952).
  EXPECT_GE(limit, 1.8952 - 5e-5);
  EXPECT_LE(limit, 1.8960);
  EXPECT_LT(*std::min_element(lf.begin(), lf.end()), 0.0);  // through the snap-back here too
}

// ---------------------------------------------------------------------------------------------
// Shallow arch

/// Shallow-arch (Marguerre) theory for the clamped circular arch of Appendix B.4 under a crown
/// load, by finite differences (n intervals) under crown-displacement control: returns the
/// crown load P(v) at the given crown deflections v (downwards, mm). EI w'''' + N (w0 + w)'' = q
/// with the thrust N = -(EA/L) ∫ (w0' w' + w'²/2) dx, w = w' = 0 at both ends.
std::vector<double> shallow_arch_load(const std::vector<double>& deflections, int n = 200) {
  const double E = 72395, b = 25.4, d = 4.7625, A = b * d, I = b * d * d * d / 12.0;
  const double L = 863.6, rise = 27.69, R = ((L / 2) * (L / 2) + rise * rise) / (2 * rise);
  const double h = L / n;
  Eigen::VectorXd w0(n + 1);
  for (int i = 0; i <= n; ++i) {
    const double x = i * h - L / 2;
    w0[i] = std::sqrt(R * R - x * x) - (R - rise);
  }
  const int m = n - 1;  // unknowns: w_1 .. w_{n-1}, then P
  Eigen::VectorXd z = Eigen::VectorXd::Zero(m + 1);
  std::vector<double> loads;
  for (const double v : deflections) {
    for (int iteration = 0; iteration < 50; ++iteration) {
      Eigen::VectorXd w = Eigen::VectorXd::Zero(n + 1);
      w.segment(1, m) = z.head(m);
      auto W = [&](int i) { return i < 0 ? w[-i] : i > n ? w[2 * n - i] : w[i]; };  // w' = 0 at ends
      double integral = 0.0;
      Eigen::VectorXd dN = Eigen::VectorXd::Zero(m);  // ∂N/∂w_j
      for (int i = 0; i < n; ++i) {
        const double s = (w[i + 1] - w[i]) / h, s0 = (w0[i + 1] - w0[i]) / h;
        integral += (s0 * s + 0.5 * s * s) * h;
        const double g = -E * A / L * (s0 + s);  // ∂N/∂s · h, s = (w_{i+1} − w_i)/h
        if (i + 1 <= m) dN[i] += g;
        if (i >= 1) dN[i - 1] -= g;
      }
      const double N = -E * A / L * integral;
      Eigen::VectorXd r(m + 1);
      Eigen::MatrixXd J = Eigen::MatrixXd::Zero(m + 1, m + 1);
      const double c4 = E * I / std::pow(h, 4), c2 = 1.0 / (h * h);
      const std::array<double, 5> stencil = {1, -4, 6, -4, 1};
      for (int i = 1; i < n; ++i) {
        const int row = i - 1;
        double d4 = 0.0;
        for (int k = -2; k <= 2; ++k) {
          d4 += stencil[static_cast<std::size_t>(k + 2)] * W(i + k);
          int j = i + k;  // mirror the ghost points onto the unknowns
          if (j < 0) j = -j;
          if (j > n) j = 2 * n - j;
          if (j >= 1 && j <= m) J(row, j - 1) += c4 * stencil[static_cast<std::size_t>(k + 2)];
        }
        const double d2 = c2 * ((w0[i - 1] + w[i - 1]) - 2 * (w0[i] + w[i]) + (w0[i + 1] + w[i + 1]));
        const double q = i == n / 2 ? -z[m] / h : 0.0;
        r[row] = c4 * d4 + N * d2 - q;
        for (int j : {i - 1, i + 1})
          if (j >= 1 && j <= m) J(row, j - 1) += N * c2;
        J(row, i - 1) -= 2 * N * c2;
        J.row(row).head(m) += d2 * dN.transpose();
        if (i == n / 2) J(row, m) = 1.0 / h;
      }
      r[m] = w[n / 2] + v;
      J(m, n / 2 - 1) = 1.0;
      if (r.norm() < 1e-10 * std::max(1.0, std::abs(z[m]))) break;
      z -= J.partialPivLu().solve(r);
    }
    loads.push_back(z[m]);
  }
  return loads;
}

TEST(VerificationStatic2d, ArchTwoAndFourElementsAgreeAtThePeak) {
  const History h2 = run_config("configs/arch_2.yaml", "arch_2");
  const History h4 = run_config("configs/arch_4.yaml", "arch_4");
  const auto& lf2 = h2.at("load_factor");
  const auto& lf4 = h4.at("load_factor");
  ASSERT_GE(lf2.size(), 25u);
  ASSERT_GE(lf4.size(), 25u);
  // Nominal load 100 N: P = 100 λ.
  const std::size_t i2 = first_peak(lf2), i4 = first_peak(lf4);
  const double peak2 = 100.0 * lf2[i2], peak4 = 100.0 * lf4[i4];
  // Issue 3 acceptance: 2 and 4 quartic elements agree within 3 % at the peak load.
  EXPECT_NEAR(peak2 / peak4, 1.0, 0.03) << "2 elements " << peak2 << " N, 4 elements " << peak4 << " N";

  // Independent reference: shallow-arch theory on the same data (the appendix's circular arch).
  // Fine steps around the peak, refined by a parabola through the three highest points.
  std::vector<double> v;
  for (double x = 2.0; x < 7.9; x += 2.0) v.push_back(x);
  for (double x = 8.0; x <= 12.0001; x += 0.25) v.push_back(x);
  const std::vector<double> P = shallow_arch_load(v);
  const auto top = static_cast<std::size_t>(std::max_element(P.begin(), P.end()) - P.begin());
  ASSERT_GT(top, 0u);
  ASSERT_LT(top + 1, P.size());
  const double curvature = P[top - 1] - 2 * P[top] + P[top + 1];
  const double reference = P[top] - 0.125 * (P[top + 1] - P[top - 1]) * (P[top + 1] - P[top - 1]) / curvature;
  const double v_reference = v[top] - 0.5 * 0.25 * (P[top + 1] - P[top - 1]) / curvature;
  // Shallow-arch theory drops terms of order (rise/span)² ≈ 0.1 % and its 200-interval finite
  // differences are within 0.05 % of their h → 0 limit; 4 quartic elements are converged to
  // 0.2 % (32 elements: 159.3 N): 1 % bounds the sum with margin.
  EXPECT_NEAR(peak4 / reference, 1.0, 0.01) << "reference " << reference << " N at " << v_reference << " mm";
  // The peak is where theory puts it: within one 2 mm step of the crown deflection.
  EXPECT_NEAR(-h4.at("node2.uy")[i4], v_reference, 2.0);
  EXPECT_NEAR(-h2.at("node2.uy")[i2], v_reference, 2.0);
  // Beyond the peak the arch snaps through: the load falls below half its peak and recovers
  // (fig. 7.12.b; theory's minimum is 42 % of the peak at 34 mm).
  const double lowest4 = 100.0 * *std::min_element(lf4.begin() + static_cast<long>(i4), lf4.end());
  EXPECT_LT(lowest4, 0.5 * peak4);
  EXPECT_GT(100.0 * lf4.back(), peak4);
}

// ---------------------------------------------------------------------------------------------
// Square diamond frame

/// The elastica of a half member of the diamond frame: a cantilever of length a = L/2 clamped
/// at -45° with the force (0, f·EI) at its free end (an inflection point, zero moment), f > 0 in
/// compression. Extensible: axial strain N/EA. Returns the change of the loaded and of the other
/// diagonal (v, u) for p = P L²/EI, by shooting on the clamped-end curvature with continuation.
struct DiamondElastica {
  double L, EA_over_EI;
  double k0 = 0.0;  // clamped-end curvature of the last solution (continuation)

  std::array<double, 3> integrate(double kappa0, double fy) const {
    const int steps = 400;  // RK4 error ~ (a/steps)⁴: 1e-11 here
    const double a = L / 2, h = a / steps;
    std::array<double, 4> z = {0.0, 0.0, -pi / 4, kappa0};  // x, y, θ, θ'
    auto f = [&](const std::array<double, 4>& q) {
      const double c = std::cos(q[2]), s = std::sin(q[2]);
      const double stretch = 1.0 + fy * s / EA_over_EI;  // axial force / EA = (F·t)/EA
      return std::array<double, 4>{stretch * c, stretch * s, q[3], -stretch * c * fy};
    };
    for (int i = 0; i < steps; ++i) {  // classical Runge-Kutta
      std::array<double, 4> k1 = f(z), t{}, k2, k3, k4;
      for (int j = 0; j < 4; ++j) t[j] = z[j] + 0.5 * h * k1[j];
      k2 = f(t);
      for (int j = 0; j < 4; ++j) t[j] = z[j] + 0.5 * h * k2[j];
      k3 = f(t);
      for (int j = 0; j < 4; ++j) t[j] = z[j] + h * k3[j];
      k4 = f(t);
      for (int j = 0; j < 4; ++j) z[j] += h / 6 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return {z[0], z[1], z[3]};
  }

  /// p > 0: tension (the corners pulled apart), p < 0: compression.
  std::array<double, 2> solve(double p) {
    const double fy = -p / (L * L);  // force per EI at the inflection point
    for (int iteration = 0; iteration < 100; ++iteration) {
      const double r = integrate(k0, fy)[2];
      if (std::abs(r) < 1e-13) break;
      const double dk = 1e-7, r2 = integrate(k0 + dk, fy)[2];
      k0 -= r * dk / (r2 - r);
    }
    const auto end = integrate(k0, fy);
    const double diagonal = std::sqrt(2.0) * L;
    return {4 * std::abs(end[1]) - diagonal, 4 * end[0] - diagonal};
  }
};

TEST(VerificationStatic2d, DiamondFrameFollowsTheElastica) {
  const History h = run_config("configs/diamond_frame.yaml", "diamond_frame");
  const double L = 2.0, EA = 2.1e8, EI = 1.75e4;  // configs/diamond_frame.yaml
  const auto& v = h.at("node1.uy");
  const auto& u2 = h.at("node2.ux");
  const auto& u4 = h.at("node4.ux");
  // The reaction at the pinned corner is the load 2P = 2 p EI/L² (statics, any deformation).
  const std::size_t top = row_at(h, 10.0);
  EXPECT_NEAR(h.at("reaction.node3.uy")[top], -2.0 * 10.0 * EI / (L * L), 1e-6 * 2.0 * 10.0 * EI / (L * L));

  DiamondElastica tension{L, EA / EI}, compression{L, EA / EI};
  std::size_t from = 0;
  for (double p = 0.1; p < 10.05; p += 0.1) {
    const auto ref = tension.solve(p);
    const double k = std::round(p * 10.0) / 10.0;
    if (std::abs(k - std::round(k / 2) * 2) > 1e-9) continue;  // compare at p = 2, 4, .., 10
    const std::size_t i = row_at(h, k, from);
    from = i;
    // Thesis 2.4.2: one quartic per member agrees with the elliptic-integral solution over the
    // large-displacement range; the one-element-per-member error grows with the chord rotations
    // (0.3 % at p = 4, 1.2 % at p = 10; a 10-element-per-member mesh agrees to 1e-5, so this is
    // the discretisation): 0.75 % up to p = 4, 2 % beyond.
    const double tol = k <= 4.0 ? 0.0075 : 0.02;
    EXPECT_NEAR(v[i] / ref[0], 1.0, tol) << "tension p = " << k << ": v " << v[i] << " vs " << ref[0];
    EXPECT_NEAR((u2[i] - u4[i]) / ref[1], 1.0, tol) << "tension p = " << k << ": u " << u2[i] - u4[i] << " vs " << ref[1];
  }
  for (double p = 0.1; p < 8.05; p += 0.1) {
    const auto ref = compression.solve(-p);
    const double k = std::round(p * 10.0) / 10.0;
    if (std::abs(k - std::round(k / 2) * 2) > 1e-9) continue;  // p = -2, -4, -6, -8
    const std::size_t i = row_at(h, -k, top);
    // Compression bends the members harder (thesis: "slight disagreement at very large
    // compressive displacements"): 0.5 % at p = -4, 1.7 % at p = -8 for one quartic per member
    // (again 1e-5 with 10 per member): 0.75 % up to |p| = 4, 2.5 % beyond.
    const double tol = k <= 4.0 ? 0.0075 : 0.025;
    EXPECT_NEAR(v[i] / ref[0], 1.0, tol) << "compression p = " << -k << ": v " << v[i] << " vs " << ref[0];
    EXPECT_NEAR((u2[i] - u4[i]) / ref[1], 1.0, tol) << "compression p = " << -k << ": u " << u2[i] - u4[i] << " vs " << ref[1];
  }
}

// ---------------------------------------------------------------------------------------------
// Imperfect truss

TEST(VerificationStatic2d, ImperfectTrussStrutFollowsSecondOrderTheory) {
  const History h = run_config("configs/imperfect_truss.yaml", "imperfect_truss");
  // configs/imperfect_truss.yaml: tie 1-2 vertical, strut 3-2 at 45°, node 4 the strut's middle.
  const double EI = 3.5e6, L = 5.0 * std::sqrt(2.0), d0 = L / 500.0;
  const double Ncr = pi * pi * EI / (L * L), Pcr = Ncr / std::sqrt(2.0);  // the load's nominal value
  const Eigen::Vector2d A(0, 0), B(5, 0), C(0, 5), outward(1 / std::sqrt(2.0), 1 / std::sqrt(2.0));
  const Eigen::Vector2d M0 = Eigen::Vector2d(2.5, 2.5) + d0 * outward;
  const auto& lf = h.at("load_factor");
  ASSERT_EQ(lf.size(), 50u);
  // Second-order theory of a pinned strut with a parabolic imperfection: its sine series
  // a_n = 32 d0/(n π)³ (odd n), each term amplified by 1/(1 − N/(n² N_cr)).
  auto amplified = [&](double r) {
    double mid = 0.0;
    for (int k = 1; k < 200; k += 2)
      mid += 32.0 * d0 / std::pow(k * pi, 3) * (k % 4 == 1 ? 1.0 : -1.0) / (1.0 - r / (k * k));
    return mid;
  };
  int compared = 0;
  double r_last = 0.0;
  for (std::size_t i = 0; i < lf.size(); ++i) {
    const Eigen::Vector2d c = C + Eigen::Vector2d(h.at("node2.ux")[i], h.at("node2.uy")[i]);
    const Eigen::Vector2d m = M0 + Eigen::Vector2d(h.at("node4.ux")[i], h.at("node4.uy")[i]);
    // Both members are pin-ended and unloaded along their length: their forces act along their
    // chords. Joint equilibrium at the deformed node 2: −T·t_tie + N·t_strut + (P, 0) = 0.
    const Eigen::Vector2d t_tie = (c - A).normalized(), t_strut = (c - B).normalized();
    Eigen::Matrix2d G;
    G << -t_tie, t_strut;
    const Eigen::Vector2d TN = G.partialPivLu().solve(Eigen::Vector2d(-lf[i] * Pcr, 0.0));
    const double r = TN[1] / Ncr;
    // Mid-span deflection from the deformed chord.
    const Eigen::Vector2d n(-t_strut[1], t_strut[0]);
    const double delta = std::abs((m - 0.5 * (c + B)).dot(n));
    EXPECT_LT(r, 1.0) << "the imperfect strut cannot reach the Euler load at row " << i;
    if (r <= 0.9) {
      // The linear amplification neglects the large-deflection term (π²/8)(δ/L)²/(1 − N/N_cr),
      // 0.5 % at δ/L = 0.02 and N/N_cr = 0.9, and a 0.05 % error in N_cr (one quartic element,
      // thesis 2.4.1; two are closer) moves 1/(1 − N/N_cr) by 0.5 % there: 1.5 %.
      EXPECT_NEAR(delta / amplified(r), 1.0, 0.015) << "N/Ncr = " << r;
      ++compared;
    }
    r_last = r;
  }
  EXPECT_GE(compared, 10);
  // At 50 mm the strut is deep in its buckled range, close to the Euler load from below
  // (fig. 2.17.b): 1 − N/N_cr ≈ a_1/δ ≈ 0.047 by the same theory; 0.94 leaves the margin of
  // the large-deflection stiffening (π²/8)(δ/L)² = 0.24 %.
  EXPECT_GT(r_last, 0.94);
}

// ---------------------------------------------------------------------------------------------
// One-element pinned strut

TEST(VerificationStatic2d, PinnedStrutRunApproachesTheQuarticBucklingLoad) {
  // One quartic element, EI = 1, L = 1, a symmetric imperfection of 1e-9 L, shortened under
  // end-displacement control: the load rises to the element's buckling load and stays there
  // while the strut bows out. Quartic: P_cr L²/EI = 9.8751 (thesis 2.4.1; exact π² = 9.8696).
  const std::string config = write_file("static2d_pinned_strut.yaml", R"(title: pinned strut, one quartic element
dimension: 2
sections:
  s: {type: elastic, E: 1.0, A: 1.0e4, I: 1.0}
nodes:
  1: [0, 0]
  2: [1, 0]
elements:
  - {id: 1, type: quartic, section: s, nodes: [1, 2], imperfection: [7.0710678e-10, 1.0e-9, 7.0710678e-10]}
restraints:
  - {node: 1, dofs: [ux, uy]}
  - {node: 2, dofs: [uy]}
loads:
  reference:
    - {node: 2, dof: ux, force: -1.0}
analysis:
  type: static
  phases:
    - {control: displacement, node: 2, dof: ux, increment: -1.0e-4, steps: 9, sign: keep}
    - {control: displacement, node: 2, dof: ux, increment: -1.0e-5, steps: 8, sign: keep}
    - {control: displacement, node: 2, dof: ux, increment: -1.0e-7, steps: 150, sign: keep}
  solution: {iterations: 10, reformations: 10, step_reduction: 5, divergence_check_after: 6,
             tolerance: 1.0e-10, norm: force, reference: {force: 1.0, moment: 1.0}, max_norm: 1.0e6}
output:
  track:
    - {node: 2, dof: ux}
    - {node: 1, dof: rz}
)");
  const History h = run_case(config, "static2d_pinned_strut");
  const auto& lf = h.at("load_factor");
  const auto& rz = h.at("node1.rz");
  ASSERT_FALSE(lf.empty());
  // Issue 3: P_cr L²/EI = 9.8751 ± 0.0005. The imperfection (1e-9 of L against an end rotation
  // of 5e-3) and the post-buckling rise (π²/8)(δ/L)² ≈ 3e-6 are far inside that band, which
  // excludes the exact π² (the element's known 0.056 % overestimate).
  EXPECT_NEAR(lf.back(), 9.8751, 5e-4);
  EXPECT_LE(*std::max_element(lf.begin(), lf.end()), 9.8751 + 5e-4);
  // It has buckled: the end rotation grew by orders of magnitude over the imperfection's.
  EXPECT_GT(std::abs(rz.back()), 1e-3);
}

}  // namespace
