// Geometric adaptivity of the elastic quartic (docs/geometric-refinement.md), end to end: the
// acceptance benchmarks of configs/geometric/ and a run in the formulation's range that never
// refines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "run_chord.hpp"

namespace {

using namespace chord_test;

/// The first local maximum of the load factor (the limit load).
double limit_load(const std::map<std::string, std::vector<double>>& h) {
  const std::vector<double>& lf = h.at("load_factor");
  for (std::size_t i = 1; i + 1 < lf.size(); ++i)
    if (lf[i] >= lf[i - 1] && lf[i] > lf[i + 1]) return lf[i];
  return std::nan("");
}

std::string run_config(const std::string& config, const std::string& name) {
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + source_path(config) + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}

/// A run file of `quartic` elements as `type` (quartic_hinge, quartic_spread) elements that
/// never yield: its section `bar` and material `{type: elastic, E: 720, nu: 0.3}` (Lee's).
std::string as_elastic(std::string text, const std::string& type) {
  for (std::size_t at = 0; (at = text.find("type: quartic,", at)) != std::string::npos;
       at += type.size())
    text.replace(at, 14, "type: " + type + ",");
  if (type == "quartic_hinge")
    for (std::size_t at = 0; (at = text.find("section: bar,", at)) != std::string::npos; at += 30)
      text.replace(at, 13, "section: bar, yield_stress: 1.0e9,");
  else if (type == "quartic_spread")
    text.replace(text.find("{type: elastic, E: 720, nu: 0.3}"), 32,
                 "{type: bilinear, E: 720, fy: 1.0e9, hardening: 0.001, nu: 0.3}");
  return text;
}

/// `config`'s quartics as quartic_hinge and as quartic_spread elements that never yield
/// (as_elastic): each run reaches the converged limit load, 1.8557 within the issue's 0.1 %,
/// after `subdivisions` splits, as the quartics do.
void expect_hinge_and_spread_refine_as_the_quartic(const std::string& config,
                                                   const std::string& name,
                                                   const std::string& subdivisions) {
  const std::string quartic = read_text(source_path(config));
  for (const std::string type : {"quartic_hinge", "quartic_spread"}) {
    const std::string out = output_path(name + type);
    const RunResult r =
        run_chord("run '" + write_file(name + type + ".yaml", as_elastic(quartic, type)) +
                  "' --out '" + out + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NEAR(limit_load(read_history(out)), 1.8557, 0.001 * 1.8557) << type;
    EXPECT_EQ(summary_field(out, "subdivisions"), subdivisions) << type;
  }
}

TEST(GeometricRefinement, LeesFrameFromOneElementPerMemberReachesTheConvergedLimitLoad) {
  // 1.8557: 8 and 16 elements per member give 1.85566 (docs/geometric-refinement.md); one
  // element per member 1.8952 (+2.1 %). Acceptance: within 0.1 %.
  const std::string out = run_config("configs/geometric/lee_frame_adaptive.yaml", "geo_lee");
  EXPECT_NEAR(limit_load(read_history(out)), 1.8557, 0.001 * 1.8557);
  EXPECT_EQ(summary_field(out, "status"), "completed");
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("subdivision of element 3 (quartic), geometric"), std::string::npos);
  EXPECT_NE(read_text(out + "/summary.json").find("\"subdivisions_by_reason\": {\"geometric\": "),
            std::string::npos);
  // With halves at least 40 long: the mesh of lee_frame_5 (5 elements), within 0.1 % too.
  const std::string five = run_config("configs/geometric/lee_frame_adaptive_5.yaml", "geo_lee_5");
  EXPECT_NEAR(limit_load(read_history(five)), 1.8557, 0.001 * 1.8557);
  EXPECT_NE(read_text(five + "/summary.json").find("\"elements\": {\"quartic\": 5}"),
            std::string::npos);
}

TEST(GeometricRefinement, ElasticaFromOneElement) {
  // Cantilever, PL²/EI = 10: tip (u, v) = (−0.55500, −0.81061) L (Mattiasson 1981). One
  // quartic without refinement: (−0.53693, −0.79881), 3.3 % off. Acceptance: 0.5 %.
  const std::string out = run_config("configs/geometric/elastica_adaptive.yaml", "geo_elastica");
  const auto h = read_history(out);
  EXPECT_NEAR(h.at("load_factor").back(), 10.0, 1e-12);
  EXPECT_NEAR(h.at("node2.ux").back(), -0.55500, 0.005 * 0.55500);
  EXPECT_NEAR(h.at("node2.uy").back(), -0.81061, 0.005 * 0.81061);
}

TEST(GeometricRefinement, ARunInTheFormulationsRangeNeverRefines) {
  // A quartic cantilever and portal under small loads: the key changes nothing, to the last
  // digit of history.csv, and no element splits.
  const std::string base = R"(dimension: 2
materials:
  steel: {type: elastic, E: 2.1e11, nu: 0.3}
sections:
  bar: {type: rectangular, material: steel, width: 0.1, depth: 0.2}
nodes:
  1: [0, 0]
  2: [0, 3]
  3: [4, 3]
  4: [4, 0]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 2]KEY}
  - {id: 2, type: quartic, section: bar, nodes: [2, 3]KEY}
  - {id: 3, type: quartic, section: bar, nodes: [3, 4]KEY}
restraints:
  - {nodes: [1, 4], dofs: all}
loads:
  reference:
    - {node: 2, dof: ux, force: 1.0e3}
    - {node: 3, dof: uy, force: -2.0e4}
analysis:
  type: static
  phases:
    - {control: load, increment: 0.25, steps: 4}
output:
  track:
    - {node: 2, dof: ux}
    - {node: 3, dof: uy}
)";
  auto with = [&](const std::string& key) {
    std::string text = base;
    for (std::size_t at; (at = text.find("KEY")) != std::string::npos;) text.replace(at, 3, key);
    return text;
  };
  const std::string plain = output_path("geo_portal_plain"),
                    refined = output_path("geo_portal_geo");
  ASSERT_EQ(run_chord("run '" + write_file("geo_portal_plain.yaml", with("")) + "' --out '" +
                      plain + "' --quiet")
                .exit_code,
            0);
  ASSERT_EQ(
      run_chord("run '" + write_file("geo_portal_geo.yaml", with(", geometric_refinement: true")) +
                "' --out '" + refined + "' --quiet")
          .exit_code,
      0);
  EXPECT_EQ(summary_field(refined, "subdivisions"), "0");
  EXPECT_EQ(read_text(plain + "/history.csv"), read_text(refined + "/history.csv"));
}

TEST(GeometricRefinement, TheHingeAndSpreadElementsRefineAsTheQuarticWhileElastic) {
  // Lee's frame of quartic_hinge and quartic_spread elements that never yield: the same
  // splits and limit load as configs/geometric/lee_frame_adaptive.yaml's quartics.
  expect_hinge_and_spread_refine_as_the_quartic("configs/geometric/lee_frame_adaptive.yaml",
                                                "geo_lee_", "9");
}

TEST(GeometricRefinement, TheThreeDimensionalHingeAndSpreadElementsRefineAsTheQuartic) {
  // configs/geometric/lee_frame_adaptive.yaml as a 3D model (in its plane; docs/geometric-
  // refinement.md "3D": 13 splits, 16 elements at the end, limit +0.09 %), of quartic,
  // quartic_hinge and quartic_spread elements that never yield: while elastic the hinge and
  // spread elements are the 3D quartic, with the same indicator and the same halves, so the
  // three histories are the same to the last digit.
  std::string quartic = read_text(source_path("configs/geometric/lee_frame_adaptive.yaml"));
  quartic.replace(quartic.find("dimension: 2"), 12, "dimension: 3");
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"1: [0, 0]", "1: [0, 0, 0]"},
                                 {"2: [0, 120]", "2: [0, 120, 0]"},
                                 {"3: [24, 120]", "3: [24, 120, 0]"},
                                 {"4: [120, 120]", "4: [120, 120, 0]"}})
    quartic.replace(quartic.find(from), from.size(), to);
  for (std::size_t at; (at = quartic.find("dofs: [ux, uy]}")) != std::string::npos;)
    quartic.replace(at, 15, "dofs: [ux, uy, uz, rx, ry]}");
  // local y in the frame's plane for every member
  for (std::size_t at = 0;
       (at = quartic.find("geometric_refinement: true}", at)) != std::string::npos; at += 30)
    quartic.replace(at, 27, "geometric_refinement: true, orientation: [1, 1, 0]}");
  std::string histories[3];
  int k = 0;
  for (const std::string type : {"quartic", "quartic_hinge", "quartic_spread"}) {
    const std::string text = as_elastic(quartic, type);
    const std::string out = output_path("geo_lee_3d_" + type);
    const RunResult r = run_chord("run '" + write_file("geo_lee_3d_" + type + ".yaml", text) +
                                  "' --out '" + out + "' --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
    // the issue's 0.1 % of the converged 1.8557 (3D measured +0.09 %)
    EXPECT_NEAR(limit_load(read_history(out)), 1.8557, 0.001 * 1.8557) << type;
    EXPECT_EQ(summary_field(out, "subdivisions"), "13") << type;
    histories[k++] = read_text(out + "/history.csv");
  }
  EXPECT_EQ(histories[1], histories[0]) << "quartic_hinge";
  EXPECT_EQ(histories[2], histories[0]) << "quartic_spread";
}

TEST(GeometricRefinement, SplitsDuringAnUndampedTimeHistoryKeepItsEnergy) {
  // A cantilever (L = 1, EI = 1, EA = 1e4) with a unit tip mass under a suddenly applied tip
  // load P = 2 (trapezoidal rule, no damping) from one quartic with geometric refinement: it
  // splits twice during the first swing. With E = KE + U − P·v constant (0 at the start), the
  // tip returns to v ≈ 0 at each upper turning point: there U ≈ 0 and KE = 0, so
  // P·|v| measures the energy the splits changed. Measured: v = −0.0017 (0.2 % of P·v_max)
  // and the same each cycle after the splits; without refinement −0.0001.
  const std::string out = output_path("geo_dynamic");
  const RunResult r =
      run_chord("run '" + write_file("geo_dynamic.yaml", R"(title: step-loaded cantilever, undamped
dimension: 2
sections:
  strip: {type: elastic, E: 1.0e6, A: 0.01, Iz: 1.0e-6}
nodes:
  1: [0.0, 0.0]
  2: [1.0, 0.0]
elements:
  - {id: 1, type: quartic, section: strip, nodes: [1, 2], geometric_refinement: true}
  - {id: 100, type: lumped_mass, node: 2, mass: 1.0}
restraints:
  - {node: 1, dofs: all}
loads:
  varying:
    - {node: 2, dof: uy, force: -2.0, curve: step}
analysis:
  type: dynamic
  integrator: {type: newmark, beta: 0.25, gamma: 0.5}
  curves:
    step: {points: [[0.0, 1.0], [100.0, 1.0]]}
  stages:
    - {end: 12.0, steps: 1200}
  solution:
    iterations: 30
    tolerance: 1.0e-9
output:
  track:
    - {node: 2, dof: ux}
    - {node: 2, dof: uy}
    - {velocity: {node: 2, dof: ux}}
    - {velocity: {node: 2, dof: uy}}
)") + "' --out '" +
                out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "subdivisions"), "2");
  const auto h = read_history(out);
  const std::vector<double>& v = h.at("node2.uy");
  double lowest = 0.0;
  std::vector<double> tops;
  for (std::size_t i = 1; i + 1 < v.size(); ++i) {
    lowest = std::min(lowest, v[i]);
    if (v[i] >= v[i - 1] && v[i] > v[i + 1] && v[i] > 0.5 * lowest) tops.push_back(v[i]);
  }
  ASSERT_GE(tops.size(), 3u);
  for (double top : tops) EXPECT_LT(std::abs(top), 0.005 * std::abs(lowest)) << top;
  // After the splits (all in the first swing) the energy stays: the tops agree to 2e-4 of the
  // amplitude.
  for (std::size_t k = 1; k < tops.size(); ++k)
    EXPECT_NEAR(tops[k], tops[0], 2e-4 * std::abs(lowest));
}

TEST(GeometricRefinement, ThreeDimensionalElasticaFromOneElement) {
  // configs/geometric/elastica_adaptive.yaml as a 3D model (bending about local z only), the
  // 3D indicator (end response, docs/geometric-refinement.md "3D"): 3 splits (4 elements) and
  // the tip within 0.1 % of the elastica (measured −0.011 %, −0.004 %; one element −3.3 %,
  // 4 uniform elements −0.05 %).
  std::string text = read_text(source_path("configs/geometric/elastica_adaptive.yaml"));
  text.replace(text.find("dimension: 2"), 12, "dimension: 3");
  text.replace(text.find("Iz: 1.0e-6}"), 11, "Iz: 1.0e-6, Iy: 1.0e-6, J: 2.0e-6, G: 4.0e5}");
  text.replace(text.find("1: [0.0, 0.0]"), 13, "1: [0.0, 0.0, 0.0]");
  text.replace(text.find("2: [1.0, 0.0]"), 13, "2: [1.0, 0.0, 0.0]");
  const std::string out = output_path("geo_elastica_3d");
  const RunResult r = run_chord("run '" + write_file("geo_elastica_3d.yaml", text) + "' --out '" +
                                out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = read_history(out);
  EXPECT_EQ(summary_field(out, "subdivisions"), "3");
  EXPECT_NEAR(h.at("load_factor").back(), 10.0, 1e-12);
  EXPECT_NEAR(h.at("node2.ux").back(), -0.55500, 0.001 * 0.55500);
  EXPECT_NEAR(h.at("node2.uy").back(), -0.81061, 0.001 * 0.81061);
}

/// A catalogue run with `geometric_refinement: true` on every quartic.
std::string with_the_key(const std::string& config) {
  std::string text = read_text(source_path(config));
  int keys = 0;
  const std::string key = "type: quartic, geometric_refinement: true,";
  for (std::size_t at = 0; (at = text.find("type: quartic,", at)) != std::string::npos;
       at += key.size(), ++keys)
    text.replace(at, 14, key);
  EXPECT_GT(keys, 0) << config;
  return text;
}

TEST(GeometricRefinement, DomeWithTheKeyNeverRefines) {
  // configs/dome_static.yaml with the key on its 18 quartics: the end-response indicator
  // stays at or below 0.0051 over the 2.5 m crown travel (the field estimate reaches 0.039,
  // docs/geometric-refinement.md "3D"), so nothing splits and history.csv is the plain run's
  // to the last digit.
  const std::string out = output_path("geo_dome");
  const RunResult r =
      run_chord("run '" + write_file("geo_dome.yaml", with_the_key("configs/dome_static.yaml")) +
                "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string plain = output_path("geo_dome_plain");
  ASSERT_EQ(run_chord("run '" + source_path("configs/dome_static.yaml") + "' --out '" + plain +
                      "' --quiet")
                .exit_code,
            0);
  EXPECT_EQ(summary_field(out, "subdivisions"), "0");
  EXPECT_EQ(read_text(out + "/history.csv"), read_text(plain + "/history.csv"));
}

TEST(GeometricRefinement, BendRefinesForTheFlexureTorsionCouplingAndConverges) {
  // configs/bend_45.yaml (2 imperfect quartics, 1.86 % of |u| from the converged tip) with
  // the key: the halves' 3D states see the coupling of bending and torsion that the curved
  // chord-system quartic leaves out (η 0.045 and 0.106 from the first increment); 13 splits
  // (15 elements) and the tip at 600 lb within 0.1 % of |u| of 64 straight quartics
  // (−24.2744, −13.9998, 53.8459; 32 give 0.008 % from it; measured 0.035 %, 16 uniform curved
  // quartics 0.045 %).
  const std::string out = output_path("geo_bend");
  const RunResult r =
      run_chord("run '" + write_file("geo_bend.yaml", with_the_key("configs/bend_45.yaml")) +
                "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "subdivisions"), "13");
  const auto h = read_history(out);
  EXPECT_NEAR(h.at("load_factor").back(), 600.0, 1e-9);
  const double ref[3] = {-24.2744, -13.9998, 53.8459};
  const char* names[3] = {"node3.ux", "node3.uy", "node3.uz"};
  double err = 0.0, norm = 0.0;
  for (int i = 0; i < 3; ++i) {
    err += std::pow(h.at(names[i]).back() - ref[i], 2);
    norm += ref[i] * ref[i];
  }
  EXPECT_LT(std::sqrt(err / norm), 0.001);
}

/// A fixed-ended beam (L = 1, EI = 1, EA = 1e4) of n quartics under a uniform load of
/// `total` (global −y), in 20 load steps; `key` appended to every element.
std::string fixed_beam_under_uniform_load(int n, double total, const std::string& key) {
  std::string t =
      "dimension: 2\nsections:\n  strip: {type: elastic, E: 1.0e4, A: 1.0, Iz: 1.0e-4}\n"
      "nodes:\n";
  for (int i = 0; i <= n; ++i)
    t += "  " + std::to_string(i + 1) + ": [" + std::to_string(static_cast<double>(i) / n) +
         ", 0.0]\n";
  t += "elements:\n";
  for (int i = 1; i <= n; ++i)
    t += "  - {id: " + std::to_string(i) + ", type: quartic, section: strip, nodes: [" +
         std::to_string(i) + ", " + std::to_string(i + 1) + "]" + key + "}\n";
  t += "restraints:\n  - {nodes: [1, " + std::to_string(n + 1) + "], dofs: all}\n";
  t += "loads:\n  reference:\n";
  for (int i = 1; i <= n; ++i)
    t += "    - {element: " + std::to_string(i) + ", distributed: [0, -1.0]}\n";
  t += "analysis:\n  type: static\n  phases:\n    - {control: load, increment: " +
       std::to_string(total / 20.0) +
       ", steps: 20}\n  solution:\n    iterations: 30\n    tolerance: 1.0e-8\n"
       "output:\n  track:\n    - {reaction: {node: 1, dof: ux}}\n"
       "    - {reaction: {node: 1, dof: rz}}\n";
  return t;
}

TEST(GeometricRefinement, AMemberUnderAUniformLoadRefinesToTheFineMeshAnswer) {
  // Load 400 EI/L³ on a fixed beam: midspan deflection 0.118 L, membrane force 328 EI/L²
  // (33 Euler loads of the pinned span). One quartic without refinement: end moment +29 %,
  // membrane force +1.5 % of 32 quartics'; 16 and 32 quartics differ by 0.06 % and 0.02 %.
  // From one quartic with the key the member splits (the halves carrying their stretch of
  // the load) and ends within 0.2 % and 0.1 % of the 32 quartics (measured: 0.015 %, 0.002 %).
  auto run = [](const std::string& name, int n, double total, const std::string& key) {
    const std::string out = output_path(name);
    const RunResult r = run_chord(
        "run '" + write_file(name + ".yaml", fixed_beam_under_uniform_load(n, total, key)) +
        "' --out '" + out + "' --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return out;
  };
  const auto fine = read_history(run("geo_udl_fine", 32, 400.0, ""));
  const std::string adaptive = run("geo_udl_adaptive", 1, 400.0, ", geometric_refinement: true");
  const auto h = read_history(adaptive);
  EXPECT_EQ(summary_field(adaptive, "status"), "completed");
  EXPECT_GT(std::stoi(summary_field(adaptive, "subdivisions")), 0);
  const double F = fine.at("reaction.node1.ux").back(), M = fine.at("reaction.node1.rz").back();
  EXPECT_NEAR(h.at("reaction.node1.ux").back(), F, 0.001 * std::abs(F));
  EXPECT_NEAR(h.at("reaction.node1.rz").back(), M, 0.002 * std::abs(M));
  // In the formulation's range (load 0.05: deflection 1.3e-4 L) the loaded quartic is the
  // exact solution (the uniform load's deflection is the quartic) and never splits.
  const std::string small = run("geo_udl_small", 1, 0.05, ", geometric_refinement: true");
  EXPECT_EQ(summary_field(small, "subdivisions"), "0");
}

TEST(GeometricRefinement, BadValuesAndThreeDimensionsAreInputErrors) {
  const std::string text = R"(dimension: 2
materials:
  steel: {type: elastic, E: 720, nu: 0.3}
sections:
  bar: {type: rectangular, material: steel, width: 3, depth: 2}
nodes:
  1: [0, 0]
  2: [0, 120]
elements:
  - {id: 1, type: quartic, section: bar, nodes: [1, 2], geometric_refinement: VALUE}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 2, dof: ux, force: 1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
)";
  auto run_with = [&](const std::string& value, const std::string& name) {
    std::string t = text;
    t.replace(t.find("VALUE"), 5, value);
    return run_chord("run '" + write_file(name + ".yaml", t) + "' --out '" + output_path(name) +
                     "' --quiet");
  };
  const RunResult bad_key = run_with("{tolerance: 0.01, minimum: 3}", "geo_bad_key");
  EXPECT_EQ(bad_key.exit_code, 2) << bad_key.output;
  EXPECT_NE(bad_key.output.find("unknown key 'minimum'"), std::string::npos) << bad_key.output;
  const RunResult negative = run_with("{tolerance: -1}", "geo_negative");
  EXPECT_EQ(negative.exit_code, 2) << negative.output;
  EXPECT_NE(negative.output.find("tolerance must be a number > 0"), std::string::npos)
      << negative.output;
  // 3D: the hinge element takes it too (it refines while elastic, as the 3D quartic).
  std::string space = text;
  space.replace(space.find("dimension: 2"), 12, "dimension: 3");
  space.replace(space.find("[0, 0]"), 6, "[0, 0, 0]");
  space.replace(space.find("[0, 120]"), 8, "[0, 120, 0]");
  space.replace(space.find("VALUE"), 5, "{tolerance: 0}");
  space.replace(space.find("type: quartic,"), 14, "type: quartic_hinge, yield_stress: 1.0e9,");
  const RunResult three = run_chord("run '" + write_file("geo_3d.yaml", space) + "' --out '" +
                                    output_path("geo_3d") + "' --quiet");
  EXPECT_EQ(three.exit_code, 2) << three.output;
  EXPECT_NE(three.output.find("tolerance must be a number > 0"), std::string::npos) << three.output;
  // The limit-load goal: an unknown goal, and the goal in 3D (2D only: quartic, quartic_hinge,
  // quartic_spread).
  const RunResult goal = run_with("{goal: buckling}", "geo_bad_goal");
  EXPECT_EQ(goal.exit_code, 2) << goal.output;
  EXPECT_NE(goal.output.find("unknown goal 'buckling'"), std::string::npos) << goal.output;
  for (const std::string type : {"quartic,", "quartic_hinge, yield_stress: 1.0e9,"}) {
    std::string space_goal = text;
    space_goal.replace(space_goal.find("dimension: 2"), 12, "dimension: 3");
    space_goal.replace(space_goal.find("[0, 0]"), 6, "[0, 0, 0]");
    space_goal.replace(space_goal.find("[0, 120]"), 8, "[0, 120, 0]");
    space_goal.replace(space_goal.find("VALUE"), 5, "{goal: limit_load}");
    space_goal.replace(space_goal.find("type: quartic,"), 14, "type: " + type);
    const RunResult goal3 = run_chord("run '" + write_file("geo_goal_3d.yaml", space_goal) +
                                      "' --out '" + output_path("geo_goal_3d") + "' --quiet");
    EXPECT_EQ(goal3.exit_code, 2) << type << goal3.output;
    EXPECT_NE(goal3.output.find("goal: limit_load is 2D only"), std::string::npos)
        << type << goal3.output;
  }
}

TEST(GeometricRefinement, LeesFrameWithTheLimitLoadGoalEndsWithFewerElementsThanTheUniformMesh) {
  // Issue 24's acceptance: from one quartic per straight segment, the limit load within
  // 0.1 % of 1.8557 (8 and 16 elements per segment: 1.85566), the path through the snap-back
  // to the same stop as configs/lee_frame_5.yaml, and fewer elements at the end than the 6 of
  // the uniform mesh that reaches 0.1 % (2 per segment, +0.016 %). Measured: the column splits
  // at load factor 0.8, the long beam at 1.1 (limit-load shares 0.0022, 0.0021 > 0.002), the
  // 24 segment never (share <= 0.0003): 5 elements, limit 1.85705 (+0.073 %).
  const std::string out = run_config("configs/geometric/lee_frame_goal.yaml", "geo_lee_goal");
  const auto h = read_history(out);
  EXPECT_NEAR(limit_load(h), 1.8557, 0.001 * 1.8557);
  EXPECT_EQ(summary_field(out, "status"), "completed");
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"elements\": {\"quartic\": 5}"), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"subdivisions_by_reason\": {\"geometric\": 2}"), std::string::npos);
  const std::string log = read_text(out + "/progress.log");
  EXPECT_EQ(log.find("subdivision of element 2 (quartic)"), std::string::npos) << log;
  EXPECT_NE(log.find("limit-load share"), std::string::npos);
  // The same stop as the 5-element mesh run from the start: the load factor leaves [-2, 2]
  // after the snap-back (its lowest load -0.964, as lee_frame_5's), at the same deflection.
  const std::string five = run_config("configs/lee_frame_5.yaml", "geo_lee_goal_5");
  const auto h5 = read_history(five);
  EXPECT_GT(h.at("load_factor").back(), 2.0);
  EXPECT_NEAR(*std::min_element(h.at("load_factor").begin(), h.at("load_factor").end()),
              *std::min_element(h5.at("load_factor").begin(), h5.at("load_factor").end()), 1e-3);
  EXPECT_NEAR(h.at("node3.uy").back(), h5.at("node3.uy").back(), 0.01 * 120.0);
  EXPECT_NEAR(h.at("node3.ux").back(), h5.at("node3.ux").back(), 0.01 * 120.0);
  // quartic_hinge and quartic_spread elements that never yield refine the same way.
  expect_hinge_and_spread_refine_as_the_quartic("configs/geometric/lee_frame_goal.yaml",
                                                "geo_lee_goal_", "2");
}

TEST(GeometricRefinement, TheLimitLoadGoalOnTheElasticaAndTheArch) {
  // Without a limit point (the elastica under load control) the share weighs the load
  // carried at the current deflection along the softest mode: it refines to the elastica
  // within the 0.5 % acceptance (measured: 3 elements, -0.05 %, -0.05 %). The arch: its limit
  // within 0.5 % of Marguerre's 159.6 N (measured: 4 elements, 159.69 N).
  auto with_goal = [&](const std::string& config, const std::string& name) {
    std::string text = read_text(source_path(config));
    for (std::size_t at; (at = text.find("geometric_refinement: true")) != std::string::npos;)
      text.replace(at, 26, "geometric_refinement: {goal: limit_load}");
    const std::string run = output_path(name);
    const RunResult r =
        run_chord("run '" + write_file(name + ".yaml", text) + "' --out '" + run + "' --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return run;
  };
  const auto e = read_history(with_goal("configs/geometric/elastica_adaptive.yaml", "geo_el_goal"));
  EXPECT_NEAR(e.at("load_factor").back(), 10.0, 1e-12);
  EXPECT_NEAR(e.at("node2.ux").back(), -0.55500, 0.005 * 0.55500);
  EXPECT_NEAR(e.at("node2.uy").back(), -0.81061, 0.005 * 0.81061);
  const auto a = read_history(with_goal("configs/geometric/arch_adaptive.yaml", "geo_arch_goal"));
  EXPECT_NEAR(100.0 * limit_load(a), 159.6, 0.005 * 159.6);
}

}  // namespace
