// Member loads and self-weight (issue 21), end to end from run files: closed forms of the
// linear and second-order beam, the cantilever under its own weight in 2D and 3D, plastic
// collapse under a uniform load by the plastic-hinge and the spread-plasticity routes, and
// the input checks. References are closed forms, never chord's own output.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "run_chord.hpp"

using namespace chord_test;

namespace {

using History = std::map<std::string, std::vector<double>>;

History run_text(const std::string& name, const std::string& text, int expected_exit = 0) {
  const std::string path = write_file(name + ".yaml", text);
  const std::string out = output_path("member_loads_" + name);
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, expected_exit) << r.output;
  return read_history(out);
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("test setup: '" + from + "' not found");
  return text.replace(at, from.size(), to);
}

// Rectangular 0.1 x 0.3 m steel beam, span 6 m: EI = 2.1e11 * 2.25e-4 = 4.725e7 N m2,
// Mp = fy b d^2 / 4 = 562.5 kN m.
constexpr double E = 2.1e11, I = 0.1 * 0.3 * 0.3 * 0.3 / 12.0, EI = E * I, L = 6.0;
constexpr double Mp = 2.5e8 * 0.1 * 0.3 * 0.3 / 4.0;

std::string fixed_beam(int elements, const std::string& type, const std::string& element_keys,
                       double w, const std::string& phases, const std::string& extra_track) {
  std::string nodes = "  1: [0, 0]\n", list, ids;
  for (int i = 1; i <= elements; ++i) {
    nodes += "  " + std::to_string(i + 1) + ": [" + std::to_string(L * i / elements) + ", 0]\n";
    list += "  - {id: " + std::to_string(i) + ", type: " + type + ", section: beam, nodes: [" +
            std::to_string(i) + ", " + std::to_string(i + 1) + "]" + element_keys + "}\n";
    ids += (i > 1 ? ", " : "") + std::to_string(i);
  }
  return "dimension: 2\nmaterials:\n  steel: {type: bilinear, E: 2.1e11, fy: 2.5e8, hardening: "
         "0.0}\n"
         "sections:\n  beam: {type: rectangular, material: steel, width: 0.1, depth: 0.3}\n"
         "nodes:\n" +
         nodes + "elements:\n" + list +
         "restraints:\n  - {node: 1, dofs: [ux, uy, rz]}\n  - {node: " +
         std::to_string(elements + 1) +
         ", dofs: [uy, rz]}\n"
         "loads:\n  reference:\n    - {elements: [" +
         ids + "], distributed: [0, " + std::to_string(w) +
         "]}\n"
         "analysis:\n  type: static\n  phases:\n" +
         phases +
         "  solution: {iterations: 30, tolerance: 1.0e-10, norm: force}\n"
         "output:\n  vtk: false\n  plots: false\n  report: false\n  track:\n"
         "    - {reaction: {node: 1, dof: rz}}\n    - {reaction: {node: 1, dof: uy}}\n" +
         extra_track;
}

}  // namespace

// Fixed-fixed beam (one end free to slide axially), uniform load, linear range: end moment
// wL²/12 and mid-span deflection wL⁴/384EI. The quartic's field holds the exact quartic
// deflection, so one element is exact up to the geometric nonlinearity of the formulation,
// (δ/L)² ≈ 1e-10 here: 1e-6 relative is the tolerance with margin.
TEST(MemberLoads, FixedBeamUniformLoadIsExactWithOneAndTwoQuartics) {
  const double w = -100.0;
  const std::string phase = "    - {control: load, increment: 1.0, steps: 1}\n";
  const History one = run_text(
      "fixed_1", fixed_beam(1, "quartic", "", w, phase, "    - {element: 1, quantity: t}\n"));
  const History two =
      run_text("fixed_2", fixed_beam(2, "quartic", "", w, phase, "    - {node: 2, dof: uy}\n"));
  const double moment = std::abs(w) * L * L / 12.0, deflection = w * std::pow(L, 4) / (384.0 * EI);
  ASSERT_EQ(one.at("load_factor").size(), 1u);  // one step (no initial loads: no step 0 row)
  EXPECT_NEAR(std::abs(one.at("reaction.node1.rz").back()), moment, 1e-6 * moment);
  EXPECT_NEAR(one.at("reaction.node1.uy").back(), -w * L / 2.0, 1e-6 * std::abs(w) * L);
  EXPECT_NEAR(one.at("element1.t").back(), deflection, 1e-6 * std::abs(deflection));
  EXPECT_NEAR(std::abs(two.at("reaction.node1.rz").back()), moment, 1e-6 * moment);
  EXPECT_NEAR(two.at("node2.uy").back(), deflection, 1e-6 * std::abs(deflection));
}

// Pinned beam-column under a held thrust P = 0.5 P_E and a uniform load: the second-order
// mid-span deflection (5wL⁴/384EI)·12(2(sec u − 1) − u²)/(5u⁴), u = (L/2)√(P/EI).
// Issue 21 acceptance: 0.5 % with one quartic, 0.1 % with two. The closed form neglects the
// axial shortening under P (ε = P/EA = 1e-3 for the steel section, which lowers the answer of
// the converged chord model by 0.3 %): the member here has the beam's E and I and a 1e4 times
// larger area, axially rigid as the closed form assumes. Measured: −0.15 % (one), −0.007 %
// (two), −1.4e-6 (four).
TEST(MemberLoads, BeamColumnUnderThrustMatchesTheSecondOrderClosedForm) {
  const double PE = std::numbers::pi * std::numbers::pi * EI / (L * L), P = 0.5 * PE;
  const double w = -200.0, u = 0.5 * L * std::sqrt(P / EI);
  const double closed = 5.0 * w * std::pow(L, 4) / (384.0 * EI) * 12.0 *
                        (2.0 * (1.0 / std::cos(u) - 1.0) - u * u) / (5.0 * std::pow(u, 4));
  auto model = [&](int n, const std::string& track) {
    std::string text = fixed_beam(n, "quartic", "", w,
                                  "    - {control: load, increment: 0.25, steps: 4}\n", track);
    text = replace(text, "beam: {type: rectangular, material: steel, width: 0.1, depth: 0.3}",
                   "beam: {type: elastic, E: 2.1e11, A: 300.0, I: 2.25e-4}");
    text = replace(text, "  - {node: 1, dofs: [ux, uy, rz]}", "  - {node: 1, dofs: [ux, uy]}");
    text = replace(text, ", dofs: [uy, rz]}", ", dofs: [uy]}");
    text = replace(text, "loads:\n",
                   "loads:\n  initial:\n    - {node: " + std::to_string(n + 1) +
                       ", dof: ux, force: " + std::to_string(-P) + "}\n");
    text = replace(text, "    - {reaction: {node: 1, dof: rz}}\n", "");
    return text;
  };
  const History one = run_text("beam_column_1", model(1, "    - {element: 1, quantity: t}\n"));
  const History two = run_text("beam_column_2", model(2, "    - {node: 2, dof: uy}\n"));
  EXPECT_NEAR(one.at("element1.t").back(), closed, 5e-3 * std::abs(closed));
  EXPECT_NEAR(two.at("node2.uy").back(), closed, 1e-3 * std::abs(closed));
}

// Cantilever under its own weight q = ρgA: tip deflection qL⁴/8EI (linear: δ/L ≈ 1e-3, so
// the formulation's geometric terms are ~1e-6; 1e-4 relative).
TEST(MemberLoads, CantileverUnderSelfWeightIn2dAnd3d) {
  const double rho = 7850.0, g = 9.81, A = 0.2 * 0.2, Is = 0.2 * 0.2 * 0.2 * 0.2 / 12.0;
  const double q = rho * g * A, tip = q * std::pow(L, 4) / (8.0 * E * Is);
  const std::string common =
      "materials:\n  steel: {type: elastic, E: 2.1e11, nu: 0.3, density: 7850}\n"
      "sections:\n  bar: {type: rectangular, material: steel, width: 0.2, depth: 0.2}\n";
  const std::string analysis =
      "analysis:\n  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 1}\n"
      "  solution: {iterations: 30, tolerance: 1.0e-10, norm: force}\n"
      "output:\n  vtk: false\n  plots: false\n  report: false\n  track:\n";
  const History h2 =
      run_text("self_weight_2d",
               "dimension: 2\n" + common +
                   "nodes:\n  1: [0, 0]\n  2: [6, 0]\nelements:\n"
                   "  - {id: 1, type: quartic, section: bar, nodes: [1, 2]}\n"
                   "restraints:\n  - {node: 1, dofs: all}\nloads:\n  initial:\n"
                   "    - {self_weight: [0, -9.81]}\n" +
                   analysis + "    - {node: 2, dof: uy}\n    - {reaction: {node: 1, dof: uy}}\n");
  EXPECT_NEAR(h2.at("node2.uy").back(), -tip, 1e-4 * tip);
  EXPECT_NEAR(h2.at("reaction.node1.uy").back(), q * L, 1e-9 * q * L);
  const History h3 =
      run_text("self_weight_3d",
               "dimension: 3\n" + common +
                   "nodes:\n  1: [0, 0, 0]\n  2: [6, 0, 0]\nelements:\n"
                   "  - {id: 1, type: quartic, section: bar, nodes: [1, 2]}\n"
                   "restraints:\n  - {node: 1, dofs: all}\nloads:\n  initial:\n"
                   "    - {self_weight: [0, 0, -9.81]}\n" +
                   analysis + "    - {node: 2, dof: uz}\n    - {reaction: {node: 1, dof: uz}}\n");
  EXPECT_NEAR(h3.at("node2.uz").back(), -tip, 1e-4 * tip);
  EXPECT_NEAR(h3.at("reaction.node1.uz").back(), q * L, 1e-9 * q * L);
}

// Plastic collapse of the fixed beam under a uniform load, 16 Mp / L², from ONE element.
// quartic_hinge: hinges at both ends (elastic moments wL²/12 > wL²/24), then the in-span check
// sees the load's span moment peak at mid-span and splits the element there; load control
// with step reduction stops at the mechanism: within 2 % (issue 21).
TEST(MemberLoads, PlasticCollapseFromOneHingeQuarticSplittingAtMidSpan) {
  const double collapse = 16.0 * Mp / (L * L);  // 250 kN/m
  const History h = run_text("collapse_hinge",
                             fixed_beam(1, "quartic_hinge", ", subdivide: true", -1.0e5,
                                        "    - {control: load, increment: 0.1, steps: 40}\n", ""),
                             1);
  const auto& lf = h.at("load_factor");
  const double top = *std::max_element(lf.begin(), lf.end()) * 1.0e5;
  EXPECT_NEAR(top, collapse, 0.02 * collapse);
  EXPECT_LE(top, collapse * 1.001);  // a mechanism cannot carry more (plastic theory)
  // The split hands each child its half of the load: by symmetry each support carries half of
  // λ·w·L at every step, before and after the subdivision (1e-9: equilibrium to the tolerance).
  const auto& reaction = h.at("reaction.node1.uy");
  for (std::size_t i = 0; i < lf.size(); ++i)
    EXPECT_NEAR(reaction[i], lf[i] * 1.0e5 * L / 2.0, 1e-9 * 1.0e5 * L) << "row " << i;
}

// The same beam from ONE quartic_spread element (elasto-plastic cubics inserted where the steel
// yields, 20 layers per Gauss section, no hardening). A Gauss section at a distance a from a
// support sees about (wL/2)·a less moment than the support, so coarse end cells overshoot the
// collapse load; with end cells of L/40 the first Gauss section is 0.0053 L from the support,
// 0.042 Mp less at collapse (about +2 % on the load), and the mid-span cells of L/10 sample the
// flat top of the parabola within 0.004 Mp. Measured +2.5 %; issue 21 asks for 3 %. Coarser
// patterns overshoot more ([1, 1, 2, 4, 12, 12, 4, 2, 1, 1]: +4.75 %, its mid-span cells of
// 0.3 L miss the peak by 0.03 Mp). The collapse load is the small-displacement one: the largest
// load while the sliding end has moved in by less than L/1000 (a sag of about L/50; the
// elastic sag at collapse is L/340). Beyond it the load rises slowly through large
// displacements, the span it acts across shortening as that end slides in (16 Mp/L'²; the
// cubics' tangents are consistent at the step's start since the bilinear law's zero-increment
// fix, so the run follows that branch to the end instead of stopping at the collapse).
TEST(MemberLoads, PlasticCollapseFromOneSpreadQuarticWithFineEndCells) {
  const double collapse = 16.0 * Mp / (L * L);
  const History h = run_text(
      "collapse_spread",
      fixed_beam(
          1, "quartic_spread",
          ", monitoring_points: 20, subdivision_pattern: [1, 1, 2, 4, 8, 4, 4, 8, 4, 2, 1, 1]",
          -1.0e5, "    - {control: load, increment: 0.1, steps: 40}\n",
          "    - {node: 2, dof: ux}\n"));
  const auto& lf = h.at("load_factor");
  const auto& slide = h.at("node2.ux");
  double top = 0.0;
  for (std::size_t i = 0; i < lf.size(); ++i)
    if (std::abs(slide[i]) < L / 1000.0) top = std::max(top, lf[i] * 1.0e5);
  EXPECT_NEAR(top, collapse, 0.03 * collapse);
}

// Large rotations: a cantilever (EI = 1, L = 1, axially stiff) under a uniform load of 3.6 per
// length, fixed in direction (global) or following the member (local axes), to a tip
// deflection of about 0.4 L; one quartic against 32. Measured: fixed direction, one element
// (ux, uy) = (−0.09334, −0.39355) against (−0.09289, −0.39282): +0.5 %, +0.19 %; follower,
// (−0.10849, −0.42155) against (−0.11051, −0.42500): −1.8 %, −0.8 %. Four elements agree with
// 32 to 0.02 %. The tolerances hold the single element to what it gives, with a margin.
TEST(MemberLoads, CantileverUnderFollowerAndFixedUniformLoadsAtLargeRotations) {
  auto cantilever = [](int n, const std::string& load) {
    std::string text =
        "dimension: 2\nmaterials:\n  m: {type: elastic, E: 1.0}\n"
        "sections:\n  s: {type: elastic, E: 1.0, A: 1.0e5, I: 1.0}\nnodes:\n";
    std::string ids;
    for (int i = 0; i <= n; ++i)
      text += "  " + std::to_string(i + 1) + ": [" + std::to_string(double(i) / n) + ", 0]\n";
    text += "elements:\n";
    for (int i = 0; i < n; ++i) {
      text += "  - {id: " + std::to_string(i + 1) + ", type: quartic, section: s, nodes: [" +
              std::to_string(i + 1) + ", " + std::to_string(i + 2) + "]}\n";
      ids += (i ? ", " : "") + std::to_string(i + 1);
    }
    text += "restraints:\n  - {node: 1, dofs: all}\nloads:\n  reference:\n    - {elements: [" +
            ids + "], distributed: " + load +
            "}\nanalysis:\n  type: static\n  phases:\n    - {control: load, increment: 0.05, "
            "steps: 20}\noutput:\n  vtk: false\n  plots: false\n  report: false\n  track:\n"
            "    - {node: " +
            std::to_string(n + 1) + ", dof: ux}\n    - {node: " + std::to_string(n + 1) +
            ", dof: uy}\n";
    return text;
  };
  for (const std::string& load : {std::string("[0, -3.6]"), std::string("{local: [0, -3.6]}")}) {
    const bool local = load[0] == '{';
    const History one = run_text(local ? "follower_1" : "fixed_dir_1", cantilever(1, load));
    const History fine = run_text(local ? "follower_32" : "fixed_dir_32", cantilever(32, load));
    const double ux1 = one.at("node2.ux").back(), uy1 = one.at("node2.uy").back();
    const double ux = fine.at("node33.ux").back(), uy = fine.at("node33.uy").back();
    EXPECT_GT(-uy, 0.38);  // the deflection asked for: about 0.4 L
    EXPECT_NEAR(uy1, uy, (local ? 0.012 : 0.004) * std::abs(uy)) << load;
    EXPECT_NEAR(ux1, ux, (local ? 0.025 : 0.008) * std::abs(ux)) << load;
  }
}

// `analysis.mass: from_density`: the same density that gives the self-weight gives the
// members' consistent mass (the dynamic elements plugin's cubic_mass between their ends).
// Cantilever 0.2 × 0.2 m steel, L = 6 m, 8 quartics: first natural frequency
// ω1 = 1.8751² √(EI/(ρA L⁴)); the consistent cubic mass converges as h⁴ (8 elements: ~1e-5),
// so 1e-4 relative.
TEST(MemberLoads, MassFromDensityGivesTheCantileversFirstFrequency) {
  std::string text =
      "dimension: 2\nmaterials:\n  steel: {type: elastic, E: 2.1e11, nu: 0.3, density: 7850}\n"
      "sections:\n  bar: {type: rectangular, material: steel, width: 0.2, depth: 0.2}\nnodes:\n";
  for (int i = 0; i <= 8; ++i)
    text += "  " + std::to_string(i + 1) + ": [" + std::to_string(0.75 * i) + ", 0]\n";
  text += "elements:\n  - {type: quartic, section: bar, connect: [";
  for (int i = 0; i < 8; ++i)
    text += (i ? ", [" : "[") + std::to_string(i + 1) + ", " + std::to_string(i + 2) + "]";
  text +=
      "]}\nrestraints:\n  - {node: 1, dofs: all}\n"
      "analysis:\n  type: eigen\n  modes: 2\n  mass: from_density\n"
      "output:\n  vtk: false\n  plots: false\n  report: false\n";
  const std::string path = write_file("mass_from_density.yaml", text);
  const std::string out = output_path("member_loads_mass_from_density");
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::ifstream modes(out + "/modes.csv");
  std::string header, first;
  std::getline(modes, header);
  std::getline(modes, first);
  const double omega = std::stod(first.substr(first.find(',') + 1));
  const double EI = 2.1e11 * std::pow(0.2, 4) / 12.0, m = 7850.0 * 0.04, beta = 1.87510407;
  const double exact = beta * beta * std::sqrt(EI / (m * std::pow(6.0, 4)));
  EXPECT_NEAR(omega, exact, 1e-4 * exact);
  // Without a density anywhere the option is refused, naming it.
  const std::string bare = write_file(
      "mass_from_density_bare.yaml",
      text.replace(text.find(", density: 7850"), std::string(", density: 7850").size(), ""));
  const RunResult bad = run_chord("check '" + bare + "'");
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
  EXPECT_NE(bad.output.find("analysis.mass"), std::string::npos) << bad.output;
}

// Geometric refinement does not split for the load itself: its indicator's halves carry their
// stretch of the loads, and a fixed beam's small-displacement deflection under a uniform load
// is a quartic, which one element represents exactly (large deflections:
// GeometricRefinement.AMemberUnderAUniformLoadRefinesToTheFineMeshAnswer).
TEST(MemberLoads, GeometricRefinementDoesNotSplitForTheLoad) {
  const History h =
      run_text("geometric", fixed_beam(1, "quartic", ", geometric_refinement: true", -100.0,
                                       "    - {control: load, increment: 0.5, steps: 2}\n",
                                       "    - {element: 1, quantity: t}\n"));
  const std::string summary = read_text(output_path("member_loads_geometric") + "/summary.json");
  EXPECT_NE(summary.find("\"quartic\": 1"), std::string::npos) << summary;
  EXPECT_NEAR(h.at("element1.t").back(), -100.0 * std::pow(L, 4) / (384.0 * EI), 1e-9);
}

TEST(MemberLoads, InputErrorsNameTheLoad) {
  const std::string base =
      fixed_beam(1, "quartic", "", -1.0, "    - {control: load, increment: 1.0, steps: 1}\n", "");
  auto check = [](const std::string& name, const std::string& text) {
    return run_chord("check '" + write_file(name, text) + "'");
  };
  RunResult r = check("ml_at.yaml",
                      replace(base, "distributed: [0, -1.000000]", "point: [0, -1.0], at: 1.5"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ml_at.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("[0, 1]"), std::string::npos) << r.output;
  r = check("ml_dim.yaml", replace(base, "distributed: [0, -1.000000]", "distributed: [0, -1, 0]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("takes 2 components"), std::string::npos) << r.output;
  r = check("ml_weight.yaml", replace(base, "{elements: [1], distributed: [0, -1.000000]}",
                                      "{self_weight: [0, -9.81]}"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no member has a density"), std::string::npos) << r.output;
  r = check("ml_spring.yaml", replace(base, "type: quartic, section: beam, nodes: [1, 2]",
                                      "type: spring, k: [1, 1, 1], nodes: [1, 2]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("element 1 (spring) takes no member loads"), std::string::npos)
      << r.output;
  r = check("ml_missing.yaml", replace(base, "elements: [1]", "elements: [7]"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no element 7"), std::string::npos) << r.output;
}
