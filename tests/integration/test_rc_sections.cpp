// End-to-end runs of the fibre and reinforced-concrete sections (plugins/sections, issue 22)
// and of the steel box section: configs/rc/ and configs/steel/ (reference numbers in their
// header comments and docs/sections.md).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "run_chord.hpp"

using namespace chord_test;

namespace {

using History = std::map<std::string, std::vector<double>>;

std::string run_case(const std::string& config, const std::string& name) {
  const std::string out = output_path("rc_" + name);
  const RunResult r = run_chord("run '" + source_path(config) + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed") << summary_field(out, "message");
  return out;
}

double max_of(const std::vector<double>& v) { return *std::max_element(v.begin(), v.end()); }
double min_of(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }

}  // namespace

// The classic column test: constant axial load, cyclic drift to 3 %. Statics with P-delta
// at every step (base moment = H (L + v) + P u, the load staying vertical: 1e-6), the peak
// lateral loads of the run file's header (regression, 0.5 %), and the loops' degradation:
// back at zero drift after the last cycle the column carries less than half its peak.
TEST(RcSections, CantileverColumnCyclicHysteresis) {
  const History h = read_history(run_case("configs/rc/cantilever_column_cyclic.yaml", "column"));
  const auto& H = h.at("load_factor");  // kN
  const auto& u = h.at("node9.ux");
  const auto& v = h.at("node9.uy");
  const auto& M = h.at("reaction.node1.rz");
  for (std::size_t k = 0; k < H.size(); ++k) {
    const double statics = H[k] * 1000.0 * (1600.0 + v[k]) + 480000.0 * u[k];
    EXPECT_NEAR(M[k], statics, 1e-6 * std::abs(statics) + 1.0) << "step " << k + 1;
  }
  EXPECT_NEAR(max_of(H), 162.33, 0.005 * 162.33);
  EXPECT_NEAR(min_of(H), -156.14, 0.005 * 156.14);
  EXPECT_NEAR(max_of(u), 48.0, 1e-9);
  EXPECT_NEAR(min_of(u), -48.0, 1e-9);
  EXPECT_LT(std::abs(H.back()), 0.5 * max_of(H));
  EXPECT_NEAR(u.back(), 0.0, 1e-9);
}

// The same run's drift follows its schedule at every written step: phase p (increment d_p,
// n_p steps) starts at time T_p = n_1 + ... + n_(p-1) and drift u_p = d_1 n_1 + ... and the
// tip is at u_p + d_p (t - T_p) for every row, sub-steps of a reduced step included (their
// time is fractional), and every phase ends at its full n_p. Tolerance 1e-9 mm: each step
// imposes U_f = U_f,committed + dU (eq. 7.4-7.5) to rounding (1e-16 of 48 mm), summed over
// 526 steps < 1e-11 mm, while the smallest sub-step is 0.8/64 = 0.0125 mm. Unrefined solves
// (refine_solves: false) fail it: the step from -20.8 mm of phase 6 converges at no reduction
// level (Newton cycles, docs/performance.md), phase 6 ends 14 steps short and phase 7 at 59.2.
TEST(RcSections, CantileverColumnCyclicDriftFollowsItsSchedule) {
  const std::vector<std::pair<double, int>> phases = {{0.8, 10},  {-0.8, 20},  {0.8, 30},
                                                      {-0.8, 40}, {0.8, 60},   {-0.8, 80},
                                                      {0.8, 100}, {-0.8, 120}, {0.8, 60}};
  const History h =
      read_history(run_case("configs/rc/cantilever_column_cyclic.yaml", "column_drift"));
  const auto& t = h.at("time");
  const auto& phase = h.at("phase");
  const auto& u = h.at("node9.ux");
  std::vector<double> start_time{0.0}, start_drift{0.0};
  for (const auto& [d, n] : phases) {
    start_time.push_back(start_time.back() + n);
    start_drift.push_back(start_drift.back() + d * n);
  }
  // Every phase ran its full n_p steps (a phase terminated at reduction level 3 hands over
  // to the next one early, 7.3.1.2, and the drifts after it are then off by what it missed).
  std::vector<double> end_time(phases.size(), -1.0);
  for (std::size_t k = 0; k < u.size(); ++k) {
    const auto p = static_cast<std::size_t>(phase[k]) - 1;
    ASSERT_LT(p, phases.size()) << "step " << k + 1;
    end_time[p] = t[k];
  }
  for (std::size_t p = 0; p < phases.size(); ++p)
    EXPECT_NEAR(end_time[p] - (p > 0 ? end_time[p - 1] : 0.0), phases[p].second, 1e-9)
        << "phase " << p + 1 << " cut short";
  for (std::size_t k = 0; k < u.size(); ++k) {
    const auto p = static_cast<std::size_t>(phase[k]) - 1;
    const double target = start_drift[p] + phases[p].first * (t[k] - start_time[p]);
    ASSERT_NEAR(u[k], target, 1e-9)
        << "step " << k + 1 << " (phase " << p + 1 << ", time " << t[k] << ")";
  }
}

// Pushover with P-delta: one quartic_spread element against a 20-element cubic mesh, the
// peak lateral load within 2 % (the acceptance; measured 0.13 %).
TEST(RcSections, PushoverOneSpreadElementMatchesAFineCubicMesh) {
  const std::string spread = run_case("configs/rc/cantilever_pushover_spread.yaml", "spread");
  const std::string cubic = run_case("configs/rc/cantilever_pushover_cubic.yaml", "cubic");
  const double ps = max_of(read_history(spread).at("load_factor"));
  const double pc = max_of(read_history(cubic).at("load_factor"));
  std::printf(
      "RC column pushover: peak %.3f kN (quartic_spread) vs %.3f kN (20 cubic); "
      "wall time %s s vs %s s\n",
      ps, pc, summary_field(spread, "wall_seconds").c_str(),
      summary_field(cubic, "wall_seconds").c_str());
  EXPECT_NEAR(ps, pc, 0.02 * pc);
  EXPECT_GT(pc, 150.0);  // the section's strength less P-delta, not an elastic column
  // The spread element refined itself where the fibres yielded.
  EXPECT_NE(summary_field(spread, "subdivisions"), "0");
}

// The 3-storey frame: base shear in equilibrium with the applied loads at every step
// (6 kN per unit load factor, 1e-6), the peak of the header (regression, 1 %), and the
// members refined into cubic elements.
TEST(RcSections, ThreeStoreyFramePushover) {
  const std::string out = run_case("configs/rc/frame_3storey_pushover.yaml", "frame_push");
  const History h = read_history(out);
  const auto& lf = h.at("load_factor");
  for (std::size_t k = 0; k < lf.size(); ++k) {
    const double V =
        h.at("reaction.node1.ux")[k] + h.at("reaction.node2.ux")[k] + h.at("reaction.node3.ux")[k];
    EXPECT_NEAR(V, -6000.0 * lf[k], 1e-6 * 6000.0 * std::abs(lf[k]) + 1e-3) << "step " << k + 1;
  }
  EXPECT_NEAR(max_of(lf), 57.58, 0.01 * 57.58);
  EXPECT_NE(summary_field(out, "subdivisions"), "0");
}

// The same frame under El Centro: completes the 10 s, the roof drift of the header
// (regression, 2 %), and a peak base shear of the order of the pushover's strength (between
// 0.8 and 1.2 times 345.5 kN: yielding limits it; damping and higher modes add to it).
TEST(RcSections, ThreeStoreyFrameGroundMotion) {
  const History h = read_history(run_case("configs/rc/frame_3storey_el_centro.yaml", "frame_gm"));
  double drift = 0, shear = 0;
  for (std::size_t k = 0; k < h.at("time").size(); ++k) {
    drift = std::max(drift, std::abs(h.at("node31.ux")[k] - h.at("node1.ux")[k]));
    shear = std::max(shear, std::abs(h.at("reaction.node1.ux")[k] + h.at("reaction.node2.ux")[k] +
                                     h.at("reaction.node3.ux")[k]));
  }
  EXPECT_NEAR(h.at("time").back(), 10.0, 1e-9);
  EXPECT_NEAR(drift, 71.03, 0.02 * 71.03);
  EXPECT_GT(shear, 0.8 * 345.5e3);
  EXPECT_LT(shear, 1.2 * 345.5e3);
}

// The box portal: the combined mechanism's rigid-plastic load factor is 1 (header); axial
// force and P-delta keep the peak below it, within 3 % (as the I-section portal frame).
TEST(SteelSections, BoxPortalFrameCollapse) {
  const History h = read_history(run_case("configs/steel/box_portal_frame.yaml", "box_portal"));
  const double top = max_of(h.at("load_factor"));
  EXPECT_LT(top, 1.0);
  EXPECT_GT(top, 0.97);
}

namespace {

/// The cantilever pushover of configs/rc/cantilever_pushover_spread.yaml as a 3D model: the
/// column along global y, local y along global x (orientation), pushed along x; the same
/// fibres in 3D (the core has one division across z, so the section is the 2D one spread
/// over z); the out-of-plane freedoms are free, the model's symmetry keeps it in the x-y plane.
std::string three_d_column(const std::string& element) {
  std::string yaml = read_text(source_path("configs/rc/cantilever_pushover_spread.yaml"));
  yaml = yaml.substr(yaml.find("materials:"));
  const std::size_t a = yaml.find("nodes:"), b = yaml.find("restraints:");
  std::string mesh = "nodes:\n  1: [0, 0, 0]\n";
  const int n = element == "cubic" ? 20 : 1;
  for (int i = 1; i <= n; ++i)
    mesh += "  " + std::to_string(i + 1) + ": [0, " + std::to_string(1600.0 * i / n) + ", 0]\n";
  mesh += "elements:\n";
  for (int i = 1; i <= n; ++i)
    mesh += "  - {type: " + element + ", section: column, nodes: [" + std::to_string(i) + ", " +
            std::to_string(i + 1) + "], orientation: [1, 0, 0]}\n";
  yaml = "title: 3D RC cantilever\ndimension: 3\n" + yaml.substr(0, a) + mesh + yaml.substr(b);
  const std::string top = std::to_string(n + 1);
  std::string out;
  for (std::size_t p = 0; p < yaml.size(); ++p) {  // node 2 -> the top node
    if (yaml.compare(p, 8, "node: 2,") == 0) {
      out += "node: " + top + ",";
      p += 7;
    } else {
      out += yaml[p];
    }
  }
  return write_file("rc_column_3d_" + element + ".yaml", out);
}

}  // namespace

// Fibre sections in 3D: one quartic_spread element and 20 cubic elements in space give the
// planar pushover of the 2D run (peak within 0.5 % of the 2D quartic_spread's, and within
// 2 % of each other): the 3D fibres, their materials and the per-fibre yield check in space.
TEST(RcSections, ThreeDimensionalPushoverMatchesThePlanarOne) {
  const double planar =
      max_of(read_history(run_case("configs/rc/cantilever_pushover_spread.yaml", "spread_2d"))
                 .at("load_factor"));
  const auto run3d = [](const std::string& element) {
    const std::string out = output_path("rc_3d_" + element);
    const RunResult r =
        run_chord("run '" + three_d_column(element) + "' --out '" + out + "' --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return max_of(read_history(out).at("load_factor"));
  };
  const double spread = run3d("quartic_spread"), cubic = run3d("cubic");
  std::printf("3D RC column: peak %.3f kN (quartic_spread), %.3f kN (20 cubic); 2D %.3f kN\n",
              spread, cubic, planar);
  EXPECT_NEAR(spread, planar, 0.005 * planar);
  EXPECT_NEAR(spread, cubic, 0.02 * cubic);
}

// A steel fibre section in quartic_hinge: the box portal with its section written as four
// rectangle patches of the walls, whose outline is the box's four rectangles, so the run is
// the box section's: load factors equal to 1e-6 (measured 3e-9: the fibre section's
// centroid comes from sums, off by rounding, which the surface fit and the hinge's return
// to the surface, converged to 1e-7 of the norm, pass on).
TEST(SteelSections, FibreBoxInPlasticHingeEqualsTheBoxSection) {
  std::string yaml = read_text(source_path("configs/steel/box_portal_frame.yaml"));
  const std::size_t a = yaml.find("  rhs:"), b = yaml.find("nodes:");
  yaml = yaml.substr(0, a) +
         "  rhs: {type: fibre, patches: [\n"
         "    {type: rectangle, material: steel, y: [0.138, 0.15], z: [-0.1, 0.1], divisions: [2, "
         "10]},\n"
         "    {type: rectangle, material: steel, y: [-0.15, -0.138], z: [-0.1, 0.1], divisions: "
         "[2, 10]},\n"
         "    {type: rectangle, material: steel, y: [-0.138, 0.138], z: [-0.1, -0.09], divisions: "
         "[20, 1]},\n"
         "    {type: rectangle, material: steel, y: [-0.138, 0.138], z: [0.09, 0.1], divisions: "
         "[20, 1]}]}\n" +
         yaml.substr(b);
  const std::string fibre_out = output_path("rc_box_fibre");
  const RunResult r = run_chord("run '" + write_file("box_portal_fibre.yaml", yaml) + "' --out '" +
                                fibre_out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto fibre = read_history(fibre_out).at("load_factor");
  const auto box =
      read_history(run_case("configs/steel/box_portal_frame.yaml", "box_ref")).at("load_factor");
  ASSERT_EQ(fibre.size(), box.size());
  for (std::size_t k = 0; k < box.size(); ++k)
    EXPECT_NEAR(fibre[k], box[k], 1e-6 * std::abs(box[k]));
}

// Bad input inside a fibre section: exit code 2, the file, line and column of the item and
// the entity (section, layer) in the message.
TEST(RcSections, BadFibreInputNamesTheLayerAndItsPlace) {
  std::string yaml = read_text(source_path("configs/rc/cantilever_pushover_spread.yaml"));
  const std::size_t a = yaml.find("  column:"), b = yaml.find("nodes:");
  yaml = yaml.substr(0, a) +
         "  column:\n"
         "    type: fibre\n"
         "    patches:\n"
         "      - {type: rectangle, material: core, y: [-200, 200], z: [-200, 200], divisions: "
         "[20, 1]}\n"
         "    layers:\n"
         "      - {type: straight, material: rebars, start: [160, -160], end: [160, 160], bars: "
         "3, diameter: 20}\n" +
         yaml.substr(b);
  const RunResult r = run_chord("check '" + write_file("rc_bad_layer.yaml", yaml) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("rc_bad_layer.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("section 'column', layer 1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("no material 'rebars'"), std::string::npos) << r.output;
}
