// 3D verification cases (issue 4 acceptance), run end to end through `chord run`: the 45 degree
// bend (thesis 2.4.3, fig. 2.19), a cantilever in an inclined plane against the 2D model of that
// plane, rigid-body rotations of a whole model, the lateral-torsional buckling of a cantilever
// strip (thesis 2.4.4, fig. 2.18), a pin-jointed space truss through its snap-through and the
// elastic dome (thesis 7.6.5, Appendix B.6). References are published numbers or closed forms
// computed here, never chord's own output; tolerances are justified where they are asserted.

#include "run_chord.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

using namespace chord_test;

namespace {

using History = std::map<std::string, std::vector<double>>;

constexpr double pi = std::numbers::pi;

History run_file(const std::string& config, const std::string& name, int expected_exit = 0) {
  const std::string out = output_path(name);
  const RunResult r = run_chord("run '" + config + "' --out '" + out + "' --quiet");
  EXPECT_EQ(r.exit_code, expected_exit) << r.output;
  if (expected_exit == 0) {
    EXPECT_EQ(summary_field(out, "status"), "completed") << summary_field(out, "message");
  }
  return read_history(out);
}

History run_config(const std::string& config, const std::string& name, int expected_exit = 0) {
  return run_file(source_path(config), "verif3d_" + name, expected_exit);
}

/// Last row's translations of a node.
Eigen::Vector3d last_translation(const History& h, int node) {
  const std::string n = "node" + std::to_string(node) + ".";
  return {h.at(n + "ux").back(), h.at(n + "uy").back(), h.at(n + "uz").back()};
}

/// Replace every occurrence of `from` (which must occur) in `text`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto first = text.find(from);
  EXPECT_NE(first, std::string::npos) << "'" << from << "' not in the run file";
  for (auto at = first; at != std::string::npos; at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
  return text;
}

/// Shortest round-trip text of a double for generated run files.
std::string num(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

/// A measured number for RecordProperty.
std::string sci(double x) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.4g", x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream os;  // (not "[" + std::string: GCC 12 -Wrestrict false positive)
  os << "[" << num(v.x()) << ", " << num(v.y()) << ", " << num(v.z()) << "]";
  return os.str();
}

/// Curve names of the rigid-motion case: "n<node><dof>" and "r<dof>".
std::string curve_name(int node, const char* dof) {
  std::ostringstream os;
  if (node > 0)
    os << "n" << node << dof;
  else
    os << "r" << dof;
  return os.str();
}

// ---------------------------------------------------------------------------------------------
// 45 degree bend (thesis 2.4.3, fig. 2.19; Bathe and Bolourchi 1979)

const Eigen::Vector3d bend_reference(-23.5, -13.5, 53.4);  // issue 4: tip at P = 600 lb

/// A straight-element model of the bend: n elements between points of the arc, 15 increments,
/// with the given section line (the configs' square section by default).
std::string straight_bend(int n, const std::string& section) {
  std::ostringstream os;
  os << "title: 45 degree bend, " << n << " straight quartic elements\ndimension: 3\n"
     << "sections:\n  square: " << section << "\nnodes:\n";
  for (int k = 0; k <= n; ++k) {
    const double t = k * pi / 4 / n;
    os << "  " << k + 1 << ": " << vec({100 * std::sin(t), 100 * (1 - std::cos(t)), 0}) << "\n";
  }
  os << "elements:\n  - {type: quartic, section: square, connect: [";
  for (int k = 0; k < n; ++k) os << (k ? ", " : "") << "[" << k + 1 << ", " << k + 2 << "]";
  os << "]}\nrestraints:\n  - {node: 1, dofs: all}\nloads:\n  reference:\n    - {node: " << n + 1
     << ", dof: uz, force: 1.0}\nanalysis:\n  type: static\n  phases:\n"
     << "    - {control: load, increment: 40.0, steps: 15}\n"
     << "  solution: {iterations: 20, tolerance: 1.0e-8, reference: {force: 600.0, moment: "
        "6.0e4}}\n"
     << "output:\n  track:\n";
  for (const char* d : {"ux", "uy", "uz"})
    os << "    - {node: " << n + 1 << ", dof: " << d << "}\n";
  return os.str();
}

const std::string bend_section =
    "{type: elastic, E: 1.0e7, nu: 0.3, A: 1.0, Iy: 0.0833333333333333, Iz: 0.0833333333333333, "
    "J: 0.140842}";

TEST(Verification3d, Bend45TwoImperfectQuarticsWithinOneAndAHalfPercentOfTheReference) {
  const History h = run_config("configs/bend_45.yaml", "bend_45");
  ASSERT_EQ(h.at("load_factor").size(), 15u);
  EXPECT_DOUBLE_EQ(h.at("load_factor").back(), 600.0);
  const Eigen::Vector3d u = last_translation(h, 3);
  RecordProperty("tip_at_600", vec(u));
  // Issue 4 acceptance, 1.5 % taken on the tip displacement vector: |u - u_ref| <= 1.5 % |u_ref|
  // (measured 0.91 %: (-23.28, -13.99, 53.30)). Component by component ux and uz are within
  // 0.9 % and 0.2 %; uy is 3.6 % (0.49 in) off because the reference is the Bathe-Bolourchi /
  // Simo-Vu-Quoc answer for GJ = EI (see Bend45SimoVuQuocDataReproducesTheirTip), while the
  // thesis data have GJ = 0.65 EI (docs/space-frames.md).
  EXPECT_LE((u - bend_reference).norm(), 0.015 * bend_reference.norm()) << u.transpose();
  EXPECT_NEAR(u.x(), bend_reference.x(), 0.015 * std::abs(bend_reference.x()));
  EXPECT_NEAR(u.z(), bend_reference.z(), 0.015 * std::abs(bend_reference.z()));
  // The load is carried by the fixed end (the reaction is the tip load: equilibrium; 1e-6 lb is
  // the convergence tolerance 1e-8 x the 600 lb reference force, with margin).
  EXPECT_NEAR(h.at("reaction.node1.uz").back(), -600.0, 1e-6 * 600.0);
}

TEST(Verification3d, Bend45FiveIncrementsWithinOnePercentOfFifteen) {
  const History h15 = run_config("configs/bend_45.yaml", "bend_45_15");
  const History h5 = run_config("configs/bend_45_5_increments.yaml", "bend_45_5");
  ASSERT_EQ(h5.at("load_factor").size(), 5u);  // 5 increments, no step reduction
  EXPECT_DOUBLE_EQ(h5.at("load_factor").back(), 600.0);
  for (double level : h5.at("level")) EXPECT_EQ(level, 0.0);
  const Eigen::Vector3d u15 = last_translation(h15, 3), u5 = last_translation(h5, 3);
  // Issue 4 acceptance (thesis fig. 2.19.c: the incremental approach is almost insensitive to
  // the increment): each component within 1 % (measured: ux 0.02 %, uy 0.48 %, uz 0.03 %).
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(u5(i), u15(i), 0.01 * std::abs(u15(i))) << i;
  // The path as well: the 5 rows are at 120, 240, ... lb, rows 3, 6, ... of the 15-step run;
  // 1.5 % of the tip displacement vector (measured at most 0.34 %, at 120 lb).
  for (std::size_t k = 0; k < 5; ++k) {
    const std::size_t j = 3 * k + 2;
    const Eigen::Vector3d a(h5.at("node3.ux")[k], h5.at("node3.uy")[k], h5.at("node3.uz")[k]);
    const Eigen::Vector3d b(h15.at("node3.ux")[j], h15.at("node3.uy")[j], h15.at("node3.uz")[j]);
    EXPECT_LE((a - b).norm(), 0.015 * b.norm()) << "at " << h5.at("load_factor")[k] << " lb";
  }
}

TEST(Verification3d, Bend45EightStraightElementsAgree) {
  const History h8 = run_config("configs/bend_45_8_straight.yaml", "bend_45_8");
  const Eigen::Vector3d u8 = last_translation(h8, 9);
  const History h32 = run_file(write_file("verif3d_bend_32.yaml", straight_bend(32, bend_section)),
                               "verif3d_bend_32");
  const Eigen::Vector3d u32 = last_translation(h32, 33);
  // Against the converged answer of the same data (32 straight elements; 64 elements change it
  // by 0.01 %): faceting errors fall as 1/n^2, 0.5 % bounds the 8-element error (measured
  // 0.17 %: (-24.20, -13.97, 53.78) against (-24.27, -14.00, 53.84)).
  EXPECT_LE((u8 - u32).norm(), 0.005 * u32.norm()) << u8.transpose() << " / " << u32.transpose();
  // Against the reference: 2 % of |u_ref| (measured 1.54 %), i.e. the 8-element error
  // above plus the 1.5 % by which the converged answer for the thesis's GJ differs from the
  // GJ = EI reference.
  EXPECT_LE((u8 - bend_reference).norm(), 0.02 * bend_reference.norm()) << u8.transpose();
}

TEST(Verification3d, Bend45SimoVuQuocDataReproducesTheirTip) {
  // Simo and Vu-Quoc (1986), 8 straight elements, E = 1e7, G = E/2, J = 1/6 (GJ = EI): tip at
  // (47.23, 15.79, 53.37), i.e. displacements (-23.48, -13.50, 53.37). 8-element answers of
  // different large-rotation formulations spread by about 0.5 % (Bathe-Bolourchi: -23.5, -13.4,
  // 53.4), so 0.5 % of |u| (measured 0.2 %).
  const std::string section =
      "{type: elastic, E: 1.0e7, G: 5.0e6, A: 1.0, Iy: 0.0833333333333333, "
      "Iz: 0.0833333333333333, J: 0.1666666666666667}";
  const History h = run_file(write_file("verif3d_bend_simo.yaml", straight_bend(8, section)),
                             "verif3d_bend_simo");
  const Eigen::Vector3d u = last_translation(h, 9);
  const Eigen::Vector3d simo =
      Eigen::Vector3d(47.23, 15.79, 53.37) -
      Eigen::Vector3d(100 * std::sin(pi / 4), 100 * (1 - std::cos(pi / 4)), 0);
  EXPECT_LE((u - simo).norm(), 0.005 * simo.norm()) << u.transpose();
}

// ---------------------------------------------------------------------------------------------
// A cantilever in an inclined plane against the 2D model of that plane

struct PlaneCase {
  std::string type;
  std::string two_d, three_d;  // run files
  Eigen::Vector3d e1, e2, n;   // in-plane basis and normal
};

/// A 4-element cantilever in its plane (2D: along 30 degrees from x; one element imperfect for
/// the quartic), tip forces in the plane and a tip moment; the 3D file puts the 2D plane on
/// (e1, e2) through an offset origin, with each member's orientation n x chord, so local y and
/// the bending plane (E Iz) are those of 2D.
PlaneCase plane_case(const std::string& type) {
  PlaneCase c;
  c.type = type;
  c.e1 = Eigen::Vector3d(2, -1, 2) / 3.0;
  c.e2 = Eigen::Vector3d(1, 2, 0) / std::sqrt(5.0);
  c.n = c.e1.cross(c.e2);
  const Eigen::Vector3d origin(120, -45, 80);
  const double L = 1000, a = pi / 6;
  const Eigen::Vector2d dir(std::cos(a), std::sin(a));
  const bool imperfect = type == "quartic";
  const double P = 2500, H = 500, M = 1.0e5;  // transverse, axial (tension), moment per unit factor
  const Eigen::Vector2d force2 = P * Eigen::Vector2d(-dir.y(), dir.x()) + H * dir;
  std::ostringstream d2, d3;
  d2 << "title: plane cantilever 2D\ndimension: 2\nsections:\n"
     << "  s: {type: elastic, E: 200000, A: 600, I: 45000}\nnodes:\n";
  d3 << "title: plane cantilever 3D\ndimension: 3\nsections:\n"
     << "  s: {type: elastic, E: 200000, G: 80000, A: 600, Iz: 45000, Iy: 80000, J: 60000}\n"
     << "nodes:\n";
  for (int k = 0; k <= 4; ++k) {
    const Eigen::Vector2d x = (k * L / 4) * dir;
    d2 << "  " << k + 1 << ": [" << num(x.x()) << ", " << num(x.y()) << "]\n";
    d3 << "  " << k + 1 << ": " << vec(origin + x.x() * c.e1 + x.y() * c.e2) << "\n";
  }
  const Eigen::Vector3d chord = dir.x() * c.e1 + dir.y() * c.e2;
  const std::string orientation = vec(c.n.cross(chord));
  d2 << "elements:\n";
  d3 << "elements:\n";
  for (int k = 0; k < 4; ++k) {
    const bool imp = imperfect && k == 1;
    d2 << "  - {type: " << type << ", section: s, nodes: [" << k + 1 << ", " << k + 2 << "]"
       << (imp ? ", imperfection: [2.0, 3.0, 1.5]" : "") << "}\n";
    d3 << "  - {type: " << type << ", section: s, nodes: [" << k + 1 << ", " << k + 2
       << "], orientation: " << orientation << (imp ? ", imperfection: {y: [2.0, 3.0, 1.5]}" : "")
       << "}\n";
  }
  const Eigen::Vector3d force3 = force2.x() * c.e1 + force2.y() * c.e2, moment3 = M * c.n;
  d2 << "restraints:\n  - {node: 1, dofs: all}\nloads:\n  reference:\n"
     << "    - {node: 5, dof: ux, force: " << num(force2.x()) << "}\n"
     << "    - {node: 5, dof: uy, force: " << num(force2.y()) << "}\n"
     << "    - {node: 5, dof: rz, force: " << num(M) << "}\n";
  d3 << "restraints:\n  - {node: 1, dofs: all}\nloads:\n  reference:\n";
  const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int i = 0; i < 3; ++i)
    d3 << "    - {node: 5, dof: " << names[i] << ", force: " << num(force3(i)) << "}\n";
  for (int i = 0; i < 3; ++i)
    d3 << "    - {node: 5, dof: " << names[i + 3] << ", force: " << num(moment3(i)) << "}\n";
  // Tight convergence so that both runs stop at their (quadratically converged) solutions, far
  // closer than the 1e-8 asserted.
  const std::string analysis =
      "analysis:\n  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 12}\n"
      "  solution: {iterations: 20, tolerance: 1.0e-10, reference: {force: 2500.0, moment: "
      "2.5e6}}\n"
      "output:\n  track:\n";
  d2 << analysis;
  d3 << analysis;
  for (const char* dof : {"ux", "uy", "rz"}) d2 << "    - {node: 5, dof: " << dof << "}\n";
  for (const char* dof : {"ux", "uy", "rz"}) d2 << "    - {node: 3, dof: " << dof << "}\n";
  d2 << "    - {reaction: {node: 1, dof: rz}}\n";
  for (const char* dof : names) d3 << "    - {node: 5, dof: " << dof << "}\n";
  for (const char* dof : names) d3 << "    - {node: 3, dof: " << dof << "}\n";
  for (const char* dof : {"rx", "ry", "rz"})
    d3 << "    - {reaction: {node: 1, dof: " << dof << "}}\n";
  c.two_d = write_file("verif3d_plane_" + type + "_2d.yaml", d2.str());
  c.three_d = write_file("verif3d_plane_" + type + "_3d.yaml", d3.str());
  return c;
}

void expect_same_path(const std::string& type) {
  const PlaneCase c = plane_case(type);
  const History h2 = run_file(c.two_d, "verif3d_plane_" + type + "_2d");
  const History h3 = run_file(c.three_d, "verif3d_plane_" + type + "_3d");
  ASSERT_EQ(h2.at("load_factor").size(), 12u);
  ASSERT_EQ(h3.at("load_factor").size(), 12u);
  double worst = 0.0;
  for (std::size_t k = 0; k < 12; ++k) {
    for (int node : {5, 3}) {
      const std::string p = "node" + std::to_string(node) + ".";
      const Eigen::Vector3d u(h3.at(p + "ux")[k], h3.at(p + "uy")[k], h3.at(p + "uz")[k]);
      const Eigen::Vector3d r(h3.at(p + "rx")[k], h3.at(p + "ry")[k], h3.at(p + "rz")[k]);
      const Eigen::Vector2d u2(h2.at(p + "ux")[k], h2.at(p + "uy")[k]);
      const double rz2 = h2.at(p + "rz")[k];
      // Relative to the size of the 2D displacement (rotation) at that step.
      const double du = std::hypot(u.dot(c.e1) - u2.x(), u.dot(c.e2) - u2.y());
      worst = std::max(worst, du / u2.norm());
      EXPECT_LE(du, 1e-8 * u2.norm()) << type << " step " << k + 1 << " node " << node;
      EXPECT_LE(std::abs(u.dot(c.n)), 1e-8 * u2.norm()) << "out of plane, step " << k + 1;
      // Rotations about n only: the summed rotation vector is rz2 n.
      EXPECT_LE((r - rz2 * c.n).norm(), 1e-8 * std::abs(rz2)) << "rotation, step " << k + 1;
    }
    const Eigen::Vector3d m(h3.at("reaction.node1.rx")[k], h3.at("reaction.node1.ry")[k],
                            h3.at("reaction.node1.rz")[k]);
    const double m2 = h2.at("reaction.node1.rz")[k];
    EXPECT_LE((m - m2 * c.n).norm(), 1e-8 * std::abs(m2)) << "fixed-end moment, step " << k + 1;
  }
  ::testing::Test::RecordProperty("worst_relative_difference", sci(worst));
  // Large displacements: the tip turns by about 1 rad (57 degrees), so the comparison is not a
  // linear one.
  EXPECT_GT(std::abs(h2.at("node5.rz").back()), 0.9);
}

TEST(Verification3d, QuarticCantileverInAnInclinedPlaneFollowsThe2dPath) {
  // Issue 4 acceptance: the same path as the 2D model of the plane to 1e-8 relative.
  expect_same_path("quartic");
}

TEST(Verification3d, CubicElasticCantileverInAnInclinedPlaneFollowsThe2dPath) {
  expect_same_path("cubic_elastic");
}

// ---------------------------------------------------------------------------------------------
// Rigid-body rotations of a whole model

/// A tetrahedral space frame (quartic and cubic_elastic members, some imperfect, default and
/// given orientations) whose four nodes are all restrained and driven through a rigid motion:
/// rotations about x, y, a skew axis and z in 103 steps (3 of them 1 rad each), with a drift of
/// the translation. The prescribed rotational "displacements" are the sums of the step's
/// rotation vectors (what the kernel adds, eq. 7.24); the translations follow the product of
/// the step rotations. Returns the run file's text.
std::string rigid_motion_case() {
  using Eigen::Vector3d;
  const std::array<Vector3d, 4> X{Vector3d(0, 0, 0), Vector3d(3000, 0, 0), Vector3d(0, 2000, 0),
                                  Vector3d(0, 0, 2500)};
  struct Segment {
    Vector3d axis;
    double angle;
    int steps;
  };
  const Segment segments[] = {{Vector3d(1, 0, 0), pi / 2, 25},
                              {Vector3d(0, 1, 0), 2 * pi / 3, 25},
                              {Vector3d(1, 1, 1), pi, 30},
                              {Vector3d(1, -2, 0.5), 3.0, 3},
                              {Vector3d(0, 0, 1), -0.75 * pi, 20}};
  std::vector<Vector3d> sum{Vector3d::Zero()};  // prescribed rotations at step ends
  for (const Segment& s : segments)
    for (int k = 0; k < s.steps; ++k)
      sum.push_back(sum.back() + s.axis.normalized() * (s.angle / s.steps));
  const std::size_t steps = sum.size() - 1;
  // Translations from the rotations the kernel will apply: the differences of the prescribed
  // values (so the motion is rigid to round-off), composed as R_k = R(omega_k) R_(k-1).
  const Vector3d centre(500, 700, 300), drift(3.0, -2.0, 1.5);
  std::vector<Eigen::Matrix3d> R{Eigen::Matrix3d::Identity()};
  for (std::size_t k = 1; k <= steps; ++k) {
    const Vector3d w = sum[k] - sum[k - 1];
    R.push_back(Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * R.back());
  }
  std::ostringstream os;
  os << "title: rigid motion of a space frame\ndimension: 3\nsections:\n"
     << "  s: {type: elastic, E: 200000, G: 80000, A: 1.0e4, Iz: 1.0e7, Iy: 8.0e6, J: 1.5e7}\n"
     << "nodes:\n";
  for (int i = 0; i < 4; ++i)
    os << "  " << i + 1 << ": " << vec(X[static_cast<std::size_t>(i)]) << "\n";
  os << "elements:\n"
     << "  - {type: quartic, section: s, nodes: [1, 2], imperfection: {y: [20, 30, 20], z: [-10, "
        "0, 10]}}\n"
     << "  - {type: quartic, section: s, nodes: [2, 3]}\n"
     << "  - {type: cubic_elastic, section: s, nodes: [3, 1]}\n"
     << "  - {type: quartic, section: s, nodes: [1, 4], orientation: [1, 1, 0]}\n"
     << "  - {type: cubic_elastic, section: s, nodes: [2, 4], orient_node: 3}\n"
     << "  - {type: quartic, section: s, nodes: [3, 4], imperfection: {z: [10, 15, 10]}}\n"
     << "restraints:\n  - {nodes: [1, 2, 3, 4], dofs: all}\nloads:\n  varying:\n";
  const char* names[6] = {"ux", "uy", "uz", "rx", "ry", "rz"};
  for (int i = 1; i <= 4; ++i)
    for (int d = 0; d < 6; ++d)
      os << "    - {node: " << i << ", dof: " << names[d]
         << ", displacement: 1.0, curve: " << curve_name(d < 3 ? i : 0, names[d]) << "}\n";
  os << "analysis:\n  type: time_history\n  curves:\n";
  auto curve = [&](const std::string& name, auto value) {
    os << "    " << name << ": {points: [";
    for (std::size_t k = 0; k <= steps; ++k)
      os << (k ? ", " : "") << "[" << k << ", " << num(value(k)) << "]";
    os << "]}\n";
  };
  for (int d = 0; d < 3; ++d)
    curve(curve_name(0, names[d + 3]), [&](std::size_t k) { return sum[k](d); });
  for (int i = 0; i < 4; ++i)
    for (int d = 0; d < 3; ++d)
      curve(curve_name(i + 1, names[d]), [&](std::size_t k) {
        const Vector3d& x = X[static_cast<std::size_t>(i)];
        return (R[k] * (x - centre) + centre + (static_cast<double>(k) / steps) * drift - x)(d);
      });
  os << "  stages:\n    - {end: " << steps << ", steps: " << steps << "}\noutput:\n  track:\n";
  for (int i = 1; i <= 4; ++i)
    for (const char* d : names) os << "    - {reaction: {node: " << i << ", dof: " << d << "}}\n";
  os << "    - {node: 4, dof: ux}\n    - {node: 4, dof: uy}\n    - {node: 4, dof: uz}\n";
  return os.str();
}

TEST(Verification3d, RigidBodyRotationsProduceNoStrain) {
  const History h =
      run_file(write_file("verif3d_rigid.yaml", rigid_motion_case()), "verif3d_rigid");
  ASSERT_EQ(h.at("time").size(), 103u);
  // Working load: a tenth of the Euler load of the longest member (L = 3905 mm, E Iy = 1.6e12):
  // P_w = 0.1 pi^2 E Iy / L^2 = 1.04e5 N, and P_w L for moments.
  const double L = std::sqrt(3000.0 * 3000.0 + 2500.0 * 2500.0);
  const double Pw = 0.1 * pi * pi * 200000.0 * 8.0e6 / (L * L);
  double worst_force = 0.0, worst_moment = 0.0;
  for (int i = 1; i <= 4; ++i)
    for (const char* d : {"ux", "uy", "uz", "rx", "ry", "rz"}) {
      const std::string column = "reaction.node" + std::to_string(i) + "." + d;
      double& worst = d[0] == 'r' ? worst_moment : worst_force;
      for (double r : h.at(column)) worst = std::max(worst, std::abs(r));
    }
  RecordProperty("worst_force_over_Pw", sci(worst_force / Pw));
  RecordProperty("worst_moment_over_PwL", sci(worst_moment / (Pw * L)));
  // Issue 4 acceptance: element forces (here all of them: every node is restrained, so the
  // reactions are the element end forces) below 1e-9 of a working load. Measured 1.3e-10 P_w
  // (forces: EA = 2e9 N times the round-off strain, ~5e-15, of positions summed over 103 steps)
  // and 3e-13 P_w L (moments).
  EXPECT_LE(worst_force, 1e-9 * Pw);
  EXPECT_LE(worst_moment, 1e-9 * Pw * L);
  // The motion was large: node 4 travelled metres, not millimetres.
  double travel = 0.0;
  for (std::size_t k = 0; k < h.at("time").size(); ++k)
    travel =
        std::max(travel, std::hypot(h.at("node4.ux")[k], h.at("node4.uy")[k], h.at("node4.uz")[k]));
  EXPECT_GT(travel, 2000.0);
}

// ---------------------------------------------------------------------------------------------
// Lateral-torsional buckling of a cantilever strip (thesis 2.4.4, fig. 2.18)

/// M/Mb at which the static time history met the first negative pivot (the run's last time).
double buckling_ratio(const std::string& config, const std::string& name) {
  const History h = run_config(config, name, 1);
  const std::string log = read_text(output_path("verif3d_" + name) + "/progress.log");
  EXPECT_NE(log.find("static limit point passed"), std::string::npos) << log;
  // The fundamental path is planar: the perfect strip has not moved sideways before it buckles.
  const std::string tip = h.count("node5.uy") ? "node5." : "node2.";
  for (std::size_t k = 0; k < h.at(tip + "uy").size(); ++k) {
    EXPECT_EQ(h.at(tip + "uy")[k], 0.0);
    EXPECT_EQ(h.at(tip + "rx")[k], 0.0);
  }
  return h.at("time").back();
}

TEST(Verification3d, CantileverStripBucklesLaterallyNearTheSemiTangentialMoment) {
  // Theory (Argyris et al 1978; docs/space-frames.md): Mb = (pi/L) sqrt(E Iy G J) for a
  // semi-tangential tip moment; the configs apply M = Mb t, so time = M/Mb. Check the config's
  // moment against the closed form of its data (L = 1, h = 0.05, t = 0.0025, E = 2.1e11,
  // G = E/2.6).
  const double E = 2.1e11, G = E / 2.6, b = 0.05, t = 0.0025;
  const double Mb = pi * std::sqrt(E * b * t * t * t / 12.0 * G * b * t * t * t / 3.0);
  char expected[40];
  std::snprintf(expected, sizeof expected, "force: %.7g", Mb);  // "force: 53.27473"
  for (const char* file :
       {"configs/cantilever_strip_ltb.yaml", "configs/cantilever_strip_ltb_1.yaml"})
    EXPECT_NE(read_text(source_path(file)).find(expected), std::string::npos)
        << file << ": the nominal moment is not Mb = " << num(Mb);
  const double four = buckling_ratio("configs/cantilever_strip_ltb.yaml", "strip_ltb_4");
  const double one = buckling_ratio("configs/cantilever_strip_ltb_1.yaml", "strip_ltb_1");
  RecordProperty("ratio_4_elements", sci(four));
  RecordProperty("ratio_1_element", sci(one));
  // 4 elements: near Mb (measured 1.026; the discretization error falls to 1.006 with 8 and
  // 1.000 with 32 elements). 5 % is the accuracy the thesis calls "a good prediction".
  EXPECT_NEAR(four, 1.0, 0.05);
  EXPECT_GT(four, 1.0 - 0.001);  // the chord model errs on the stiff side
  // 1 element is stiffer (thesis: flexure-torsion coupling neglected within the chord system):
  // measured 1.103, i.e. clearly (more than twice the 0.001 step) above the 4-element value.
  EXPECT_GT(one, four + 0.02);
}

// ---------------------------------------------------------------------------------------------
// Pin-jointed space truss through its snap-through (closed form)

TEST(Verification3d, SpaceTrussFollowsTheClosedFormThroughTheSnap) {
  const History h = run_config("configs/space_truss.yaml", "space_truss");
  const double a = 1000, rise = 200, EA = 200000.0 * 100.0, L0 = std::hypot(a, rise);
  auto load = [&](double w) {  // P(w) = 4 EA (L0 - L)(h - w)/(L0 L), downwards
    const double L = std::hypot(a, rise - w);
    return 4 * EA * (L0 - L) * (rise - w) / (L0 * L);
  };
  const double Lmax = std::cbrt(L0 * a * a);
  const double Pmax = load(rise - std::sqrt(Lmax * Lmax - a * a));  // 118420.7 N
  const auto& lf = h.at("load_factor");
  ASSERT_EQ(lf.size(), 40u);
  double worst = 0.0;
  for (std::size_t k = 0; k < lf.size(); ++k) {
    const double w = -h.at("node5.uz")[k];
    worst = std::max(worst, std::abs(1000.0 * lf[k] - load(w)) / Pmax);
    // 1e-5 Pmax: the springs of the pins slip by F/k < 1e-4 mm (a relative change of the
    // geometry of order 1e-6) and the force tolerance is 1e-6 x 1 kN; measured 1.5e-6.
    EXPECT_NEAR(1000.0 * lf[k], load(w), 1e-5 * Pmax) << "w = " << w;
    EXPECT_LT(std::abs(h.at("node5.ux")[k]), 1e-3);  // the symmetric path (mm)
  }
  RecordProperty("worst_relative_to_Pmax", sci(worst));
  // Through both limit points (+-Pmax near w = 85 and 315 mm) to the mirror image at w = 2h.
  EXPECT_GT(*std::max_element(lf.begin(), lf.end()) * 1000.0, 0.99 * Pmax);
  EXPECT_LT(*std::min_element(lf.begin(), lf.end()) * 1000.0, -0.99 * Pmax);
  EXPECT_NEAR(h.at("node5.uz").back(), -2 * rise, 1e-9);
  EXPECT_NEAR(lf.back(), 0.0, 1e-6);
}

// ---------------------------------------------------------------------------------------------
// Elastic dome (thesis 7.6.5, Appendix B.6, fig. 7.15.b)

TEST(Verification3d, DomeStaticResponse) {
  const std::string config = source_path("configs/dome_static.yaml");
  const History h = run_file(config, "verif3d_dome");
  const auto& lf = h.at("load_factor");
  ASSERT_EQ(lf.size(), 50u);
  EXPECT_NEAR(h.at("node13.uz").back(), -2.5, 1e-9);
  // Fig. 7.15.b cannot be read from the OCR beyond its axes (crown displacement 0 to 2.5 m,
  // load ticks to 0.8, presumably x 1e8 N): the crown load rises over the whole range, to a
  // flat stretch near 76 MN around 1.5 m (docs/space-frames.md), inside 0.6 to 1.0 x 1e8 N.
  for (std::size_t k = 1; k < lf.size(); ++k) EXPECT_GT(lf[k], lf[k - 1]) << "row " << k;
  EXPECT_GT(lf.back(), 60.0);
  EXPECT_LT(lf.back(), 100.0);
  // Symmetric (6-fold) response: ring nodes 7 and 10 move as mirror images (1e-9 m).
  for (std::size_t k = 0; k < lf.size(); ++k)
    EXPECT_NEAR(h.at("node7.ux")[k], -h.at("node10.ux")[k], 1e-9);

  // Independent check of the model at small load: the quartic dome's crown deflection under
  // 1 kN equals the linear frame's (elastic_beam, exact for nodal loads; the quartic's small-
  // displacement stiffness is the Euler-Bernoulli one). 1e-4: the nonlinearity at 1 kN is of
  // order P/P_limit ~ 1e-5.
  const std::string text = read_text(config);
  const std::string phase =
      "    - {control: displacement, node: 13, dof: uz, increment: -0.05, steps: 50}";
  const std::string small =
      replaced(text, phase, "    - {control: load, increment: 0.001, steps: 1}");
  const History q = run_file(write_file("verif3d_dome_small.yaml", small), "verif3d_dome_small");
  const History e = run_file(write_file("verif3d_dome_linear.yaml",
                                        replaced(small, "type: quartic", "type: elastic_beam")),
                             "verif3d_dome_linear");
  const double wq = q.at("node13.uz").back(), we = e.at("node13.uz").back();
  EXPECT_LT(we, 0.0);
  EXPECT_NEAR(wq, we, 1e-4 * std::abs(we));
}

// ---------------------------------------------------------------------------------------------
// 3D element input: the messages name what is missing

TEST(Verification3d, BeamElementInputErrorsNameWhatIsMissing) {
  const std::string head =
      "dimension: 3\nsections:\n  flat: {type: elastic, E: 1.0e7, A: 1.0, I: 0.1}\n"
      "  full: {type: elastic, E: 1.0e7, A: 1.0, I: 0.1, Iy: 0.1, J: 0.2}\n"
      "nodes:\n  1: [0, 0, 0]\n  2: [0, 0, 10]\nelements:\n";
  const struct {
    const char* element;
    const char* message;
  } cases[] = {
      {"{type: quartic, section: flat, nodes: [1, 2]}", "section 'flat' has no positive Iy"},
      {"{type: cubic_elastic, section: flat, nodes: [1, 2]}", "a 3D cubic_elastic element needs"},
      {"{type: quartic, section: full, nodes: [1, 2], imperfection: [1, 2, 1]}",
       "in 3D give {y: [..3..], z: [..3..]}"},
      {"{type: quartic, section: full, nodes: [1, 2], imperfection: {x: [1, 2, 3]}}",
       "unknown key 'x'"},
      {"{type: quartic, section: full, nodes: [1, 2], imperfection: {z: [1, 2]}}",
       "z: give 3 offsets"},
      {"{type: quartic, section: full, nodes: [1, 2], orientation: [0, 0, 3]}",
       "parallel to the element axis"},
      {"{type: cubic_elastic, section: full, nodes: [1, 2], orientation: [1, 0, 0], orient_node: "
       "1}",
       "give either orientation or orient_node"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const std::string file = write_file("verif3d_input_" + std::to_string(++k) + ".yaml",
                                        head + "  - " + c.element + "\n");
    const RunResult r = run_chord("check '" + file + "'");
    EXPECT_EQ(r.exit_code, 2) << c.element << "\n" << r.output;
    EXPECT_NE(r.output.find(c.message), std::string::npos) << c.element << "\n" << r.output;
  }
}

}  // namespace
