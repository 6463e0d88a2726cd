// Linear elastic frames against hand results (issue 2 acceptance): cantilever PL³/3EI,
// portal frame sway, a 3D frame under torsion. The elastic_beam element is exact at the
// nodes for nodal loads, so the only error is round-off: asserted to 1e-9 relative.

#include "run_chord.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace chord_test;

namespace {

std::map<std::string, std::vector<double>> run_case(const std::string& config, const std::string& name) {
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + source_path(config) + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed");
  return read_history(out);
}

void expect_exact(double value, double expected, const char* what) {
  EXPECT_NEAR(value, expected, 1e-9 * std::abs(expected)) << what;
}

}  // namespace

TEST(LinearFrames, CantileverTipDeflectionIsPL3Over3EI) {
  const auto h = run_case("configs/linear/cantilever_2d.yaml", "linear_cantilever");
  ASSERT_FALSE(h.at("node5.uy").empty());
  const double EI = 200000.0 * 10.0 * 20.0 * 20.0 * 20.0 / 12.0, L = 1000.0, P = -100.0;
  expect_exact(h.at("node5.uy").back(), P * L * L * L / (3 * EI), "P L^3 / 3EI");
  expect_exact(h.at("node5.rz").back(), P * L * L / (2 * EI), "P L^2 / 2EI");
  expect_exact(h.at("node5.ux").back(), 1000.0 * L / (200000.0 * 200.0), "H L / EA");
  expect_exact(h.at("node3.uy").back(), 5 * P * L * L * L / (48 * EI), "midspan");
  expect_exact(h.at("reaction.node1.uy").back(), 100.0, "reaction");
  expect_exact(h.at("reaction.node1.rz").back(), 100000.0, "reaction moment");
  // Linear: each of the 4 load steps gives λ times the final value.
  for (std::size_t i = 0; i < h.at("node5.uy").size(); ++i)
    expect_exact(h.at("node5.uy")[i], h.at("load_factor")[i] * -25.0, "proportional");
}

TEST(LinearFrames, PortalFrameSway) {
  const auto h = run_case("configs/linear/portal_2d.yaml", "linear_portal");
  expect_exact(h.at("node2.ux").back(), 12038.0 / 225.0, "sway by virtual work");
  expect_exact(h.at("node3.ux").back(), 12038.0 / 225.0, "beam carries no axial force");
  expect_exact(h.at("node2.uy").back(), 2.0 / 75.0, "left column stretch");
  expect_exact(h.at("node3.uy").back(), -17.0 / 75.0, "right column shortening");
  expect_exact(h.at("reaction.node1.ux").back(), -10000.0, "horizontal reaction");
  expect_exact(h.at("reaction.node4.uy").back(), 20000.0 / 3.0 + 50000.0, "roller reaction");
}

TEST(LinearFrames, SpaceFrameUnderTorsion) {
  const auto h = run_case("configs/linear/space_frame_torsion_3d.yaml", "linear_space_torsion");
  expect_exact(h.at("node3.uz").back(), -215.0 / 12.0, "bending + torsion tip deflection");
  expect_exact(h.at("node3.ux").back(), 4.0 / 15.0 + 1.2 + 0.0015, "horizontal, Iy");
  expect_exact(h.at("node3.uy").back(), -0.9, "horizontal bending of member 1");
  expect_exact(h.at("node2.uz").back(), -2.25, "P a^3 / 3EIz");
  expect_exact(h.at("node2.rx").back(), -0.0075, "twist P b a / GJ");
  expect_exact(h.at("node3.rx").back(), -0.008, "twist + bending rotation");
  expect_exact(h.at("reaction.node1.uz").back(), 10000.0, "vertical reaction");
  expect_exact(h.at("reaction.node1.rx").back(), 2.0e7, "torque reaction P b");
  expect_exact(h.at("reaction.node1.ry").back(), -3.0e7, "moment reaction -P a");
  expect_exact(h.at("reaction.node1.rz").back(), 2.0e6, "moment reaction Q b");
}

TEST(LinearFrames, ElementQuantitiesAreTracked) {
  // {element: id, quantity: name} columns: the fixed-end moment of the cantilever's first
  // element equals the support's reaction moment (statics, exact to round-off).
  std::string text = read_text(source_path("configs/linear/cantilever_2d.yaml"));
  const std::string anchor = "    - {reaction: {node: 1, dof: rz}}";
  text.replace(text.find(anchor), anchor.size(), anchor + "\n    - {element: 1, quantity: M1}");
  const std::string path = write_file("cantilever_element_track.yaml", text);
  const std::string out = output_path("cantilever_element_track");
  const RunResult r = run_chord("run '" + path + "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = read_history(out);
  ASSERT_TRUE(h.count("element1.M1"));
  EXPECT_NEAR(std::abs(h.at("element1.M1").back()), std::abs(h.at("reaction.node1.rz").back()),
              1e-9 * 100000.0);
}

TEST(LinearFrames, UnknownElementQuantityIsBadInput) {
  std::string text = read_text(source_path("configs/linear/cantilever_2d.yaml"));
  const std::string anchor = "    - {reaction: {node: 1, dof: rz}}";
  text.replace(text.find(anchor), anchor.size(), anchor + "\n    - {element: 1, quantity: M9}");
  const RunResult r = run_chord("check '" + write_file("bad_quantity.yaml", text) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("does not report 'M9'"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bad_quantity.yaml:"), std::string::npos) << r.output;
}
