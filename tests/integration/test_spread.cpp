// Automatic mesh refinement by the distributed-plasticity route (thesis 3.4.2, issue 8):
// quartic_spread elements that turn into cubic elements where yield appears. The K-frame of
// Appendix B.5.2 (thesis 7.6.4: experiment 0.523 MN, ADAPTIC +0.2 %, final mesh 6 quartic +
// 32 cubic), the same frame meshed finely with cubic elements from the start, the two-bay
// frame of 3.5.2 (7 quartic + 24 cubic at the end; plastic theory 1.000186), runs that stay
// elastic (2D and 3D), and the K-frame as a space frame (3D quartic_spread).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "run_chord.hpp"

namespace {

using namespace chord_test;
using History = std::map<std::string, std::vector<double>>;

std::string run_case(const std::string& config, const std::string& name) {
  const std::string out = output_path("spread_" + name);
  const RunResult r = run_chord("run '" + config + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed") << summary_field(out, "message");
  return out;
}

/// The ultimate capacity: the largest load factor before node 4 has moved 60 mm (the
/// diagonals' buckling limit point near −5 mm; beyond −150 mm the load rises again as the
/// beam and the straightened diagonals harden, as in fig. 7.14.b).
double kframe_peak(const History& h) {
  const auto& uy = h.at("node4.uy");
  double top = 0.0;
  for (std::size_t i = 0; i < uy.size() && uy[i] > -60.0; ++i)
    top = std::max(top, h.at("load_factor")[i]);
  return top;
}

int count(const std::string& out, const std::string& type) {
  const std::string n = summary_field(out, type);
  return n.empty() ? 0 : std::stoi(n);
}

TEST(SpreadPlasticity, KFrameRefinesIntoCubicsAndPeaksAtTheExperimentalLoad) {
  const std::string out = run_case(source_path("configs/spread/k_frame.yaml"), "k_frame");
  const History h = read_history(out);
  EXPECT_LT(h.at("node4.uy").back(), -300.0);  // the stop of K_DIS.DAT
  // Issue 8 acceptance: within 3 % of the experimental 0.523 MN (measured +0.3 %).
  EXPECT_NEAR(kframe_peak(h), 0.523, 0.03 * 0.523);
  // Final mesh (fig. 7.14.d: 6 quartic + 32 cubic; measured 6 + 29): most potential cubics
  // of the diagonals and the beam ends yield, the beams' middles stay elastic quartics.
  EXPECT_GE(count(out, "quartic_spread"), 4);
  EXPECT_LE(count(out, "quartic_spread"), 8);
  EXPECT_GE(count(out, "cubic"), 24);
  EXPECT_LE(count(out, "cubic"), 40);
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("subdivision of element 1 (quartic_spread)"), std::string::npos);
  EXPECT_NE(log.find("yield at the extreme fibres"), std::string::npos);
}

// Issue 8 acceptance: the adaptive mesh gives the peak of a fine mesh of cubic elements
// everywhere (the fully refined patterns from the start) within 1 % (measured 0.01 %).
TEST(SpreadPlasticity, KFrameAdaptivePeakMatchesTheFineCubicMesh) {
  const double adaptive = kframe_peak(
      read_history(run_case(source_path("configs/spread/k_frame.yaml"), "k_frame_adaptive")));
  const std::string fine_out = run_case(source_path("configs/spread/k_frame_fine.yaml"), "k_fine");
  EXPECT_EQ(count(fine_out, "cubic"), 40);
  EXPECT_EQ(summary_field(fine_out, "subdivisions"), "0");
  const double fine = kframe_peak(read_history(fine_out));
  EXPECT_NEAR(adaptive, fine, 0.01 * fine);
}

// And the peak of a uniform fine mesh (each member at its pattern's finest length, 96
// cubics, as one would mesh without knowing where the frame yields), within 1 % (measured
// 0.12 %).
TEST(SpreadPlasticity, KFrameAdaptivePeakMatchesAUniformFineMesh) {
  const double adaptive = kframe_peak(
      read_history(run_case(source_path("configs/spread/k_frame.yaml"), "k_frame_adaptive2")));
  const std::string out = run_case(source_path("configs/spread/k_frame_uniform.yaml"), "k_uniform");
  EXPECT_EQ(count(out, "cubic"), 96);
  EXPECT_NEAR(adaptive, kframe_peak(read_history(out)), 0.01 * adaptive);
}

TEST(SpreadPlasticity, TwoBayFrameCollapsesJustBelowPlasticTheory) {
  const std::string out = run_case(source_path("configs/spread/two_bay_frame.yaml"), "two_bay");
  // 7 elastic quartics at the start; all stay (each keeps an elastic middle), cubic elements
  // at the yielded ends: thesis 7 + 24 (fig. 3.17.e), measured 7 + 26.
  EXPECT_EQ(count(out, "quartic_spread"), 7);
  EXPECT_GE(count(out, "cubic"), 16);
  EXPECT_LE(count(out, "cubic"), 32);
  // Below the rigid-plastic 1.000186 (axial force on the plastic moment, spread of yield,
  // P-delta), within 6 % as the plastic-hinge route's test asks (measured 0.9748).
  double top = 0.0;
  const auto history = read_history(out);  // the range-for below would outlive a temporary
  for (double l : history.at("load_factor")) top = std::max(top, l);
  EXPECT_LT(top, 1.000186);
  EXPECT_GT(top, 0.94);
}

// The plastic-hinge route (3.4.1) on the same frame, its diagonals with `subdivide: true`
// (as K_PH.DAT): the refactor onto chord_beam's quartic2d_subdivision.hpp keeps it running to
// the −300 mm stop with one split per diagonal after the peak, and the peak within the
// issue's 12 % of the experiment (thesis: +9 %; measured 0.5708, +9.1 %).
TEST(SpreadPlasticity, KFramePlasticHingeRouteSplitsEachDiagonalOnce) {
  std::string yaml = read_text(source_path("configs/plastic_hinge/k_frame.yaml"));
  for (const char* member : {"nodes: [1, 4]", "nodes: [4, 2]"}) {
    const auto at = yaml.find(member);
    ASSERT_NE(at, std::string::npos);
    yaml.insert(at, "subdivide: true, ");
  }
  const std::string out = run_case(write_file("k_frame_subdivide.yaml", yaml), "k_hinge_subdivide");
  const History h = read_history(out);
  EXPECT_LT(h.at("node4.uy").back(), -300.0);
  EXPECT_EQ(count(out, "quartic_hinge"), 6);
  EXPECT_EQ(summary_field(out, "subdivisions"), "2");
  EXPECT_NEAR(kframe_peak(h), 0.523, 0.12 * 0.523);
}

// Issue 8 acceptance: no subdivision in a run that stays elastic. A fixed-ended beam loaded
// at mid-span to 80 % of first yield at its ends (PL/8 = 0.8 fy I/c, P = 0.8·8·fy·Z/L).
TEST(SpreadPlasticity, ElasticRunNeverSubdivides) {
  const std::string yaml = R"(dimension: 2
materials:
  steel: {type: bilinear, E: 2.1e11, fy: 2.5e8, hardening: 0.001}
sections:
  bar: {type: rectangular, material: steel, width: 0.1, depth: 0.2}
nodes: {1: [0, 0], 2: [2, 0], 3: [4, 0]}
elements:
  - {id: 1, type: quartic_spread, section: bar, nodes: [1, 2]}
  - {id: 2, type: quartic_spread, section: bar, nodes: [2, 3]}
restraints: [{node: 1, dofs: [ux, uy, rz]}, {node: 3, dofs: [ux, uy, rz]}]
loads: {reference: [{node: 2, dof: uy, force: -333333.33}]}
analysis: {type: static, phases: [{control: load, increment: 0.1, steps: 8}]}
)";
  const std::string file = write_file("spread_elastic.yaml", yaml);
  const std::string out = output_path("spread_elastic");
  const RunResult r = run_chord("run '" + file + "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "subdivisions"), "0");
  EXPECT_EQ(count(out, "quartic_spread"), 2);
  EXPECT_EQ(count(out, "cubic"), 0);
  // Beyond first yield (12 steps, to 1.2 times) the same beam does refine.
  const std::string more = write_file(
      "spread_yield.yaml", std::string(yaml).replace(yaml.find("steps: 8"), 8, "steps: 12"));
  const std::string out2 = output_path("spread_yield");
  ASSERT_EQ(run_chord("run '" + more + "' --out '" + out2 + "' --quiet").exit_code, 0);
  EXPECT_GT(count(out2, "cubic"), 0);
}

// quartic_spread needs a material with a yield stress (else it would never refine): an input
// error (exit code 2) naming the place. In 3D the element is accepted; a 2D imperfection list
// there is an input error.
TEST(SpreadPlasticity, ElasticMaterialOr2dImperfectionIn3dIsAnInputError) {
  const std::string yaml = R"(dimension: 2
materials:
  steel: {type: elastic, E: 2.1e11}
sections:
  bar: {type: rectangular, material: steel, width: 0.1, depth: 0.2}
nodes: {1: [0, 0], 2: [2, 0]}
elements:
  - {id: 1, type: quartic_spread, section: bar, nodes: [1, 2]}
restraints: [{node: 1, dofs: [ux, uy, rz]}]
loads: {reference: [{node: 2, dof: uy, force: -1.0}]}
analysis: {type: static, phases: [{control: load, increment: 0.1, steps: 1}]}
)";
  const std::string file = write_file("spread_elastic_material.yaml", yaml);
  RunResult r = run_chord("check '" + file + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("spread_elastic_material.yaml:8:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("has no yield stress"), std::string::npos) << r.output;

  std::string three = yaml;
  three.replace(three.find("dimension: 2"), 12, "dimension: 3");
  three.replace(three.find("type: elastic, E: 2.1e11"), 24,
                "type: bilinear, E: 2.1e11, fy: 2.5e8, hardening: 0.0, nu: 0.3");
  three.replace(three.find("[0, 0], 2: [2, 0]"), 17, "[0, 0, 0], 2: [2, 0, 0]");
  three.replace(three.find("dofs: [ux, uy, rz]"), 18, "dofs: [ux, uy, uz, rx, ry, rz]");
  r = run_chord("check '" + write_file("spread_3d.yaml", three) + "'");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  three.replace(three.find("nodes: [1, 2]}"), 14, "nodes: [1, 2], imperfection: [1, 2, 1]}");
  r = run_chord("check '" + write_file("spread_3d_imperfection.yaml", three) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("in 3D give {y:"), std::string::npos) << r.output;
}

// The K-frame as a space frame (configs/spread/k_frame_3d.yaml: 3D quartic_spread elements,
// biaxial yield check on the tube's outline, 3D cubics with ring monitoring points, the new
// nodes free out of plane) follows the 2D run: the same peak and the same final mesh. The
// mechanics are the same in-plane (same monitoring points on the ring, same patterns); what
// may differ is the automatic step sequence, so the peak is asked within 0.2 % (measured
// 3e-6 relative: 0.524619 against 0.524621) and the counts within the 2D test's ranges
// (measured 6 + 29 in 2D, 5 + 31 in 3D: after the peak the two step sequences part and
// yield is found in a neighbouring member first).
TEST(SpreadPlasticity, KFrameAsASpaceFrameGivesThe2dPeakAndMesh) {
  const std::string out2 = run_case(source_path("configs/spread/k_frame.yaml"), "k_frame_2d_ref");
  const std::string out3 = run_case(source_path("configs/spread/k_frame_3d.yaml"), "k_frame_3d");
  const History h3 = read_history(out3);
  EXPECT_LT(h3.at("node4.uy").back(), -300.0);
  const double peak2 = kframe_peak(read_history(out2));
  EXPECT_NEAR(kframe_peak(h3), peak2, 0.002 * peak2);
  EXPECT_GE(count(out3, "quartic_spread"), 4);
  EXPECT_LE(count(out3, "quartic_spread"), 8);
  EXPECT_GE(count(out3, "cubic"), 24);
  EXPECT_LE(count(out3, "cubic"), 40);
  EXPECT_NE(read_text(out3 + "/progress.log").find("eq. 3.49 biaxial"), std::string::npos);
}

// No subdivision in a 3D run that stays elastic: a fixed-ended beam loaded at mid-span in
// both local planes, each load giving half the yield stress at the ends' extreme fibres per
// unit load factor (PL/8 = 0.5·fy·Z per plane, Z = bd²/6 about z and db²/6 about y), run to
// 0.8: 80 % of first yield at the worst corner. Beyond first yield (to 1.2 times) it refines.
TEST(SpreadPlasticity, ElasticRunNeverSubdividesIn3d) {
  const std::string yaml = R"(dimension: 3
materials:
  steel: {type: bilinear, E: 2.1e11, fy: 2.5e8, hardening: 0.001, nu: 0.3}
sections:
  bar: {type: rectangular, material: steel, width: 0.1, depth: 0.2}
nodes: {1: [0, 0, 0], 2: [2, 0, 0], 3: [4, 0, 0]}
elements:
  - {id: 1, type: quartic_spread, section: bar, nodes: [1, 2], orientation: [0, 1, 0]}
  - {id: 2, type: quartic_spread, section: bar, nodes: [2, 3], orientation: [0, 1, 0]}
restraints: [{node: 1, dofs: [ux, uy, uz, rx, ry, rz]}, {node: 3, dofs: [ux, uy, uz, rx, ry, rz]}]
loads: {reference: [{node: 2, dof: uy, force: -166666.67}, {node: 2, dof: uz, force: -83333.33}]}
analysis: {type: static, phases: [{control: load, increment: 0.1, steps: 8}]}
)";
  const std::string out = run_case(write_file("spread_elastic_3d.yaml", yaml), "elastic_3d");
  EXPECT_EQ(summary_field(out, "subdivisions"), "0");
  EXPECT_EQ(count(out, "quartic_spread"), 2);
  EXPECT_EQ(count(out, "cubic"), 0);
  const std::string more = write_file(
      "spread_yield_3d.yaml", std::string(yaml).replace(yaml.find("steps: 8"), 8, "steps: 12"));
  const std::string out2 = run_case(more, "yield_3d");
  EXPECT_GT(count(out2, "cubic"), 0);
}

// The 3D tubular jacket of thesis 3.5.3 (fig. 3.18; representative geometry, see the config
// headers) by both routes. Distributed plasticity: 28 elastic quartics at the start, runs past
// the ultimate capacity to the 100 mm stop; cubic elements only in the yielded zones (at most
// 10 per member by the pattern; thesis 26 + 63, measured 27 + 40). Plastic hinges: the
// diagonals 18 and 21 split (thesis 28 → 32 quartics; measured 30), and the run follows the
// post-ultimate path to node 21 ux = 96 mm: at diagonal 21's buckling (load factor 1.667 at
// 57.1 mm) node 21 ux snaps back (measured to 55.66 mm, 1.45 mm back), so the config controls
// node 14 ux past it; the load then rises again to the ultimate 1.679 at 65.3 mm while the
// tension diagonals yield, and falls to 1.621 at 96.1 mm. The thesis finds the two routes
// agree up to the ultimate capacity: measured 1.657 (distributed) against 1.679 (hinges,
// +1.3 %), asked within 3 % (the hinge route ignores the spread of yield before full
// plasticity; the K-frame's hinge route is +9 % because its capacity is one brace's
// buckling, here the legs' frame action after the first brace buckles governs). The first
// limit point, brace 18's buckling, shows the hinge route's overestimate: 1.310 against 1.186
// (+10 %, as the K-frame's), asked between +3 % and +20 %.
TEST(SpreadPlasticity, JacketBothRoutesAgreeUpToTheUltimateCapacity) {
  const std::string spread = run_case(source_path("configs/spread/jacket_3d.yaml"), "jacket");
  const History hs = read_history(spread);
  EXPECT_GT(hs.at("node21.ux").back(), 100.0);
  const int cubics = count(spread, "cubic"), quartics = count(spread, "quartic_spread");
  EXPECT_GE(quartics, 24);
  EXPECT_GE(cubics, 20);
  EXPECT_LE(cubics, 80);
  const std::string hinge = output_path("spread_jacket_hinge");
  run_chord("run '" + source_path("configs/plastic_hinge/jacket_3d.yaml") + "' --out '" + hinge +
            "' --quiet");
  EXPECT_EQ(summary_field(hinge, "status"), "completed");
  const History hh = read_history(hinge);
  const std::vector<double>& ux = hh.at("node21.ux");
  const std::vector<double>& lf = hh.at("load_factor");
  EXPECT_GT(ux.back(), 96.0) << "to the config's stop, well past the ultimate";
  // Both buckled diagonals split, no more than the thesis's 4 splits.
  EXPECT_GE(count(hinge, "quartic_hinge"), 30);
  EXPECT_LE(count(hinge, "quartic_hinge"), 32);
  // The snap-back at diagonal 21's buckling: node 21 ux falls back after its first maximum
  // (measured 1.45 mm; asked > 0.5 mm, far above the convergence noise, ~1e-6 mm).
  std::size_t first_max = 0;
  while (first_max + 1 < ux.size() && ux[first_max + 1] >= ux[first_max]) ++first_max;
  const double back = ux[first_max] - *std::min_element(ux.begin() + first_max, ux.end());
  EXPECT_GT(ux[first_max], 55.0);
  EXPECT_LT(ux[first_max], 60.0);
  EXPECT_GT(back, 0.5);
  auto peak = [](const History& h, double up_to) {
    double top = 0.0;
    for (std::size_t i = 0; i < h.at("node21.ux").size() && h.at("node21.ux")[i] < up_to; ++i)
      top = std::max(top, h.at("load_factor")[i]);
    return top;
  };
  const double ultimate = peak(hs, 1e9), hinge_ultimate = peak(hh, 1e9);
  EXPECT_NEAR(hinge_ultimate, ultimate, 0.03 * ultimate);
  // Past the ultimate the load falls (measured to 1.621 at 96 mm, -3.4 %; the distributed
  // route falls to 1.358 at 102 mm): asked at least 1 % below the peak.
  EXPECT_LT(lf.back(), 0.99 * hinge_ultimate);
  const double first_spread = peak(hs, 25.0), first_hinge = peak(hh, 25.0);
  EXPECT_GT(first_hinge, 1.03 * first_spread);
  EXPECT_LT(first_hinge, 1.20 * first_spread);
}

// The frame with flexible joints of thesis 7.6.7.2 (Appendix B.7; El Centro at 50 % in place of
// the unpublished record) with distributed plasticity: three elastic quartics at the start,
// refined into cubics where and when yield appears. The joints, softening above 5e5 Nm (their
// trilinear curve), pass at most 0.52e6 Nm into the beam (measured), below its first-yield
// moment fy·Z = 3e8 × 3.076e-3 = 0.92e6 Nm, so only the column bases refine (measured: from
// t = 1.54 s, 6 cubic elements over the bottom tenth of each column, 4 subdivisions); the run
// completes to t = 5 s.
TEST(SpreadPlasticity, JointFrameUnderGroundMotionYieldsAtTheColumnBasesOnly) {
  const std::string out =
      run_case(source_path("configs/dynamic/joint_frame_spread.yaml"), "joint_frame_spread");
  EXPECT_GE(count(out, "cubic"), 2);
  EXPECT_LE(count(out, "cubic"), 10);
  EXPECT_EQ(count(out, "quartic_spread"), 3) << "each member keeps an elastic quartic";
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("subdivision of element 1 (quartic_spread)"), std::string::npos);
  EXPECT_NE(log.find("subdivision of element 3 (quartic_spread)"), std::string::npos);
  EXPECT_EQ(log.find("subdivision of element 2 (quartic_spread)"), std::string::npos)
      << "the beam, behind its joints, stays elastic";
  double top = 0.0;
  const History h = read_history(out);
  for (double f : h.at("element11.f_rz")) top = std::max(top, std::abs(f));
  EXPECT_LT(top, 0.92e6);
}

}  // namespace
