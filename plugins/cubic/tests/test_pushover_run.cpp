// End to end through `chord run`: the portal pushover of tools/bench/vs_opensees (genframe,
// 1 storey x 1 bay: beam 6 m, columns 3.5 m, I-sections, bilinear steel with 1 % hardening,
// one quartic_spread per member, pushed to 5 % drift in 50 displacement-controlled steps).
// Its beam-end plastic zones end inside the default pattern's second cell (0.67 m of the
// beam), which the thesis's subdivision (3.4.2) turns into one cubic over a mostly elastic
// stretch: the base shear comes out 0.2 % stiff. split_yield_front (spread_pattern.hpp)
// splits such cells toward the yield front.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "run_chord.hpp"

namespace {

using namespace chord_test;

/// The pushover with `keys` added to every quartic_spread element.
std::string pushover(const std::string& keys) {
  const std::string element = "type: quartic_spread, " + keys;
  return "dimension: 2\n"
         "materials:\n"
         "  steel: {type: bilinear, E: 2.1e+11, fy: 3.55e+08, hardening: 0.01}\n"
         "sections:\n"
         "  beam: {type: i_section, material: steel, flange_width: 0.18, flange_thickness: "
         "0.0135, web_depth: 0.373, web_thickness: 0.0086}\n"
         "  column: {type: i_section, material: steel, flange_width: 0.3, flange_thickness: "
         "0.019, web_depth: 0.262, web_thickness: 0.011}\n"
         "nodes:\n  1: [0, 0]\n  2: [6, 0]\n  11: [0, 3.5]\n  12: [6, 3.5]\n"
         "elements:\n"
         "  - {" +
         element +
         " section: beam, connect: [[11, 12]]}\n"
         "  - {" +
         element +
         " section: column, connect: [[1, 11], [2, 12]]}\n"
         "restraints:\n  - {nodes: [1, 2], dofs: all}\n"
         "loads:\n"
         "  initial:\n"
         "    - {node: 11, dof: uy, force: -196200}\n"
         "    - {node: 12, dof: uy, force: -196200}\n"
         "  reference:\n    - {node: 11, dof: ux, force: 100000}\n"
         "analysis:\n"
         "  type: static\n"
         "  phases:\n"
         "    - {control: displacement, node: 11, dof: ux, increment: 0.0035, steps: 50}\n"
         "  solution: {iterations: 20, tolerance: 1.0e-6, reference: {force: 392400, "
         "moment: 392400}}\n"
         "output:\n  vtk: false\n  plots: false\n  report: false\n"
         "  track:\n    - {reaction: {node: 1, dof: ux}}\n    - {reaction: {node: 2, dof: ux}}\n";
}

/// Base shear at 5 % drift (N), from the reactions of both column bases.
double base_shear(const std::string& name, const std::string& keys) {
  const std::string file = write_file(name + ".yaml", pushover(keys));
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + file + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  const auto h = read_history(out);
  return std::abs(h.at("reaction.node1.ux").back() + h.at("reaction.node2.ux").back());
}

std::string uniform_pattern(int cells) {
  std::string p = "subdivision_pattern: [1";
  for (int k = 1; k < cells; ++k) p += ", 1";
  return p + "],";
}

// The reference is chord's converged answer: potential cubics of L/54 everywhere (the uniform
// patterns of 27, 36 and 54 cells give 700.35, 700.37, 700.36 kN: within 0.004 %; OpenSees's
// force-based fibre elements converge to the same 700.36 at 128 per member, 700.43 at 32).
// Splitting toward the front down to half the default pattern's smallest cell (L/36) gives
// 700.29 kN, −0.009 %; the tolerance, 0.03 %, is the accuracy the issue asked of this case
// (OpenSees at 16 per member was +0.034 % from its then reference, 32 per member). The
// whole-cell conversion is +0.2 %: the splitting must also be the closer of the two.
TEST(SpreadPushover, SplittingTowardTheYieldFrontMatchesAFineUniformPattern) {
  const double fine = base_shear("pushover_uniform54", uniform_pattern(54));
  EXPECT_NEAR(fine, 700.36e3, 0.0001 * 700.36e3) << "chord's converged base shear";
  const double split =
      base_shear("pushover_front", "split_yield_front: true, yield_front_cell: 0.5,");
  EXPECT_NEAR(split, fine, 0.0003 * fine);
  const double thesis = base_shear("pushover_thesis", "");
  EXPECT_LT(std::abs(split - fine), std::abs(thesis - fine));
}

// Bad input (exit code 2, the key's file position): a smallest cell without the splitting,
// and a cell that is not > 0.
TEST(SpreadPushover, YieldFrontCellWithoutTheSplittingIsAnInputError) {
  const std::string lone =
      write_file("pushover_lone_cell.yaml", pushover("yield_front_cell: 0.5,"));
  RunResult r = run_chord("check '" + lone + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("pushover_lone_cell.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("give split_yield_front: true too"), std::string::npos) << r.output;
  const std::string negative = write_file(
      "pushover_negative_cell.yaml", pushover("split_yield_front: true, yield_front_cell: -1,"));
  r = run_chord("check '" + negative + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("'yield_front_cell' must be > 0"), std::string::npos) << r.output;
}

}  // namespace
