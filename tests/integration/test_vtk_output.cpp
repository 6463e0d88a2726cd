// ParaView output (steps.pvd, modes.pvd, vtk/*.vtu): well-formed VTK XML, read back by the
// strict XML reader and by VTK's own reader (Debian python3-vtk9), equal to history.csv,
// and elements drawn along their deflected shape.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <sstream>

#include "run_chord.hpp"
#include "vtk_files.hpp"

using namespace chord_test;

namespace {

std::string run_config(const std::string& config, const std::string& name,
                       const std::string& extra = "") {
  const std::string dir = output_path(name);
  std::filesystem::remove_all(dir);
  const RunResult r = run_chord("run '" + config + "' --out '" + dir + "' --quiet " + extra);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

bool have_python_vtk() {
  return std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' > /dev/null 2>&1") == 0;
}

}  // namespace

TEST(VtkOutput, LeeFrameFilesAreWellFormedAndEqualTheHistory) {
  const std::string dir = run_config(source_path("configs/lee_frame_5.yaml"), "vtk_lee");
  const auto history = read_history(dir);
  const auto entries = read_pvd(dir + "/steps.pvd");
  // The initial state and the thinned steps (vtk_thinning.hpp), in order of increasing
  // (pseudo-)time: phase 2 (automatic control to a stop condition) has no known length,
  // so every 2nd step to 10, every 4th to 32, every 8th to 80 (vtk_thinning.hpp) — less the
  // due steps within a spacing after an event's state; and the steps that must be there.
  ASSERT_LT(entries.size(), history.at("step").size() + 1);
  for (std::size_t i = 1; i < entries.size(); ++i)
    EXPECT_GT(entries[i].first, entries[i - 1].first);
  std::set<long> steps;
  for (const auto& entry : entries)
    steps.insert(static_cast<long>(read_vtu(entry.second).field_data.at("step").at(0)));
  const auto& phase = history.at("phase");
  const auto& lambda = history.at("load_factor");
  const auto& step = history.at("step");
  for (std::size_t r = 0; r < step.size(); ++r) {
    const long s = static_cast<long>(step[r]);
    const bool last = r + 1 == step.size();
    if (last || phase[r + 1] != phase[r]) {
      EXPECT_TRUE(steps.count(s)) << "phase end, step " << s;
    }
    if (!last && r > 0 && (lambda[r] - lambda[r - 1]) * (lambda[r + 1] - lambda[r]) < 0) {
      EXPECT_TRUE(steps.count(s + 1)) << "the step after the load factor turned at " << s;
    }
    if (s <= 10 && s % 2 == 0) {
      EXPECT_TRUE(steps.count(s)) << s;
    }
  }
  // 4 tracked columns, 3 of them nodal displacements, in each written step.
  EXPECT_EQ(compare_with_history(dir, 2), 3 * static_cast<long>(entries.size() - 1));

  const VtuFile last = read_vtu(entries.back().second);
  EXPECT_EQ(last.cells, 5);
  // 6 nodes + 5 elements × 7 interior points of the deflected shape (8 segments).
  EXPECT_EQ(last.points, 6 + 5 * 7);
  for (const std::string& t : last.element_types) EXPECT_EQ(t, "quartic");
  for (const char* name : {"element_id", "F", "M1", "M2", "t"})
    EXPECT_TRUE(last.cell_data.count(name)) << name;
  // Cell data are the elements' committed report: element 3's axial force at the last step.
  const std::vector<double> F = last.cell_data.at("F");
  EXPECT_TRUE(std::isfinite(F[2]));
  EXPECT_EQ(last.field_data.at("load_factor").at(0), history.at("load_factor").back());
}

TEST(VtkOutput, SpaceDomeFilesEqualTheHistoryWithOrientationNodes) {
  const std::string dir = run_config(source_path("configs/dome_static.yaml"), "vtk_dome");
  const auto history = read_history(dir);
  EXPECT_GT(compare_with_history(dir, 3), 0);
  const VtuFile last = read_vtu(read_pvd(dir + "/steps.pvd").back().second);
  EXPECT_EQ(last.cells, 18);
  for (const char* name : {"F", "M1y", "M1z", "M2y", "M2z", "T", "ty", "tz"})
    EXPECT_TRUE(last.cell_data.count(name)) << name;
}

TEST(VtkOutput, VtkReaderReadsTheFilesBackEqualToTheHistory) {
  if (!have_python_vtk())
    GTEST_SKIP() << "Debian python3-vtk9 is not installed (apt-get install python3-vtk9; "
                    "tools/setup installs it): VTK's own reader not tried";
  const std::string script = source_path("tests/integration/vtk_read_back.py");
  struct Case {
    const char* config;
    const char* name;
    int dimension;
  };
  // The dynamic run writes every 25th of its 1000 steps (the reader takes ~10 ms a file).
  const std::string dynamic = write_file(
      "vtk_py_dynamic.yaml",
      read_text(source_path("configs/dynamic/cantilever_tip_mass.yaml")) + "  vtk_every: 25\n");
  for (const Case c :
       {Case{"configs/lee_frame_5.yaml", "vtk_py_lee", 2},
        Case{"configs/dome_static.yaml", "vtk_py_dome", 3}, Case{nullptr, "vtk_py_dynamic", 2}}) {
    const std::string dir = run_config(c.config ? source_path(c.config) : dynamic, c.name);
    const std::string capture = dir + "/vtk_read_back.txt";
    const int status = std::system(("/usr/bin/python3 '" + script + "' '" + dir + "' " +
                                    std::to_string(c.dimension) + " > '" + capture + "' 2>&1")
                                       .c_str());
    const std::string out = read_text(capture);
    EXPECT_EQ(status, 0) << c.name << ": " << out;
    EXPECT_NE(out.find("checked"), std::string::npos) << out;
    EXPECT_EQ(out.find(" 0 values"), std::string::npos) << c.name << ": nothing compared";
  }
}

TEST(VtkOutput, DynamicFilesCarryVelocitiesAndAccelerations) {
  const std::string dir =
      run_config(source_path("configs/dynamic/cantilever_tip_mass.yaml"), "vtk_dynamic");
  // 1000 steps of known length: without vtk_every every 50th step is written (about 20
  // files), plus the initial state; the last step is one of them. node2.uy and
  // velocity.node2.uy are tracked: both compared in each written state.
  EXPECT_EQ(read_history(dir).at("step").size(), 1000u);
  EXPECT_EQ(read_pvd(dir + "/steps.pvd").size(), 21u);
  EXPECT_EQ(compare_with_history(dir, 2), 2 * 20);
  const VtuFile f = read_vtu(read_pvd(dir + "/steps.pvd").back().second);
  EXPECT_TRUE(f.point_data.count("velocity"));
  EXPECT_TRUE(f.point_data.count("acceleration"));
  EXPECT_FALSE(f.field_data.count("load_factor"));
}

TEST(VtkOutput, EigenModesAreASeriesWithTheirPeriods) {
  const std::string dir = run_config(source_path("configs/dynamic/dome_eigen.yaml"), "vtk_modes");
  EXPECT_FALSE(std::filesystem::exists(dir + "/steps.pvd"));  // no steps in an eigen run
  const auto entries = read_pvd(dir + "/modes.pvd");
  const auto modes = read_csv_columns(dir + "/modes.csv");
  ASSERT_EQ(entries.size(), modes.at("mode").size());
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const VtuFile f = read_vtu(entries[k].second);
    EXPECT_EQ(f.field_data.at("mode").at(0), static_cast<double>(k + 1));
    EXPECT_NEAR(f.field_data.at("period").at(0), modes.at("period")[k],
                1e-10 * modes.at("period")[k]);  // 12 digits in both files
    // Normalised mode shape (modes.csv convention): the largest modal displacement
    // component or rotation is 1 in magnitude.
    double largest = 0.0;
    for (const char* a : {"displacement", "rotation"})
      for (double x : f.point_data.at(a)) largest = std::max(largest, std::abs(x));
    EXPECT_NEAR(largest, 1.0, 1e-9);
  }
}

TEST(VtkOutput, SwitchedOffWritesNoParaviewFiles) {
  const std::string run = write_file(
      "vtk_off.yaml", read_text(source_path("configs/lee_frame_5.yaml")) + "  vtk: false\n");
  const std::string dir = run_config(run, "vtk_off");
  EXPECT_FALSE(std::filesystem::exists(dir + "/steps.pvd"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/vtk"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/history.csv"));
}

TEST(VtkOutput, UnknownLengthSeriesKeepsSubdivisionsAndTheLastStep) {
  // Automatic control to a stop condition (no known length) with spread-plasticity
  // subdivisions along the way: the series is thinned as the run goes, but the step of
  // every subdivision (the first "step N" line after it in progress.log) is in it.
  const std::string dir = run_config(source_path("configs/spread/k_frame.yaml"), "vtk_unknown");
  const auto history = read_history(dir);
  std::set<long> steps;
  for (const auto& entry : read_pvd(dir + "/steps.pvd"))
    steps.insert(static_cast<long>(read_vtu(entry.second).field_data.at("step").at(0)));
  const std::size_t rows = history.at("step").size();
  EXPECT_LT(steps.size(), rows / 3);
  EXPECT_TRUE(steps.count(static_cast<long>(history.at("step").back())));
  std::istringstream log(read_text(dir + "/progress.log"));
  std::string line;
  bool subdivided = false;
  int subdivisions = 0;
  while (std::getline(log, line)) {
    if (line.rfind("  subdivision of element", 0) == 0) subdivided = true;
    if (subdivided && line.rfind("step ", 0) == 0) {
      const long s = std::stol(line.substr(5));
      EXPECT_TRUE(steps.count(s)) << "subdivided at step " << s;
      subdivided = false;
      ++subdivisions;
    }
  }
  EXPECT_GT(subdivisions, 5);
  EXPECT_GT(compare_with_history(dir, 2), 0);
}

TEST(VtkOutput, VtkEveryOneWritesEveryStep) {
  const std::string run = write_file(
      "vtk_every_1.yaml", read_text(source_path("configs/lee_frame_5.yaml")) + "  vtk_every: 1\n");
  const std::string dir = run_config(run, "vtk_every_1");
  const auto history = read_history(dir);
  ASSERT_EQ(read_pvd(dir + "/steps.pvd").size(), history.at("step").size() + 1);
  EXPECT_EQ(compare_with_history(dir, 2), 3 * static_cast<long>(history.at("step").size()));
}

TEST(VtkOutput, VtkEveryThinsTheSeries) {
  const std::string run = write_file(
      "vtk_every.yaml", read_text(source_path("configs/lee_frame_5.yaml")) + "  vtk_every: 10\n");
  const std::string dir = run_config(run, "vtk_every");
  const long steps = static_cast<long>(read_history(dir).at("step").size());
  EXPECT_EQ(static_cast<long>(read_pvd(dir + "/steps.pvd").size()), 1 + steps / 10);
  EXPECT_GT(compare_with_history(dir, 2), 0);
}

// Small-displacement check of the drawn shape: a cantilever of one quartic element under an
// end moment M bends into v(x) = M·x²/(2EI) (linear beam theory; the quartic holds a
// quadratic exactly). With EI = 1e4, L = 10, M = 1 the tip rotation is 1e-3, so the
// large-displacement terms change v by a relative O(θ²) = 1e-6: tolerance 1e-4.
TEST(VtkOutput, DeflectedShapeOfA2dCantileverIsTheBendingParabola) {
  const std::string run = write_file("vtk_shape2d.yaml", R"(dimension: 2
sections:
  s: {type: elastic, E: 1.0e4, A: 1.0, I: 1.0}
nodes: {1: [0, 0], 2: [10, 0]}
elements:
  - {id: 1, type: quartic, section: s, nodes: [1, 2]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 2, dof: rz, force: 1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
output:
  vtk_segments: 4
  track:
    - {node: 2, dof: uy}
)");
  const std::string dir = run_config(run, "vtk_shape2d");
  const VtuFile f = read_vtu(read_pvd(dir + "/steps.pvd").back().second);
  ASSERT_EQ(f.points, 2 + 3);
  const double EI = 1.0e4, M = 1.0;
  for (long p = 2; p < 5; ++p) {
    const double x = f.coordinates[static_cast<std::size_t>(3 * p)];
    EXPECT_NEAR(x, 2.5 * static_cast<double>(p - 1), 1e-12);  // stations at L/4, L/2, 3L/4
    const double v = M * x * x / (2.0 * EI);
    EXPECT_NEAR(f.value("displacement", p, 1), v, 1e-4 * v) << "x = " << x;
    EXPECT_NEAR(f.value("displacement", p, 0), 0.0, 1e-3 * v);  // shortening is O(θ²)
  }
}

// The 3D shape follows both bending planes with their own rigidities: cantilever along X
// with local y = global Y (orientation [0, 1, 0]), end moments Mz = 1 (about global Z:
// bends towards +Y, rigidity E·Iz = 2e4) and My = 1 (about global Y: bends towards −Z,
// rigidity E·Iy = 1e4). Linear theory: uy = Mz·x²/(2EIz), uz = −My·x²/(2EIy); tolerance as
// in 2D (rotations ≤ 1e-3).
TEST(VtkOutput, DeflectedShapeOfA3dCantileverFollowsBothPlanes) {
  const std::string run = write_file("vtk_shape3d.yaml", R"(dimension: 3
sections:
  s: {type: elastic, E: 1.0e4, A: 1.0, Iy: 1.0, Iz: 2.0, J: 1.0}
nodes: {1: [0, 0, 0], 2: [10, 0, 0]}
elements:
  - {id: 1, type: quartic, section: s, nodes: [1, 2], orientation: [0, 1, 0]}
restraints:
  - {node: 1, dofs: all}
loads:
  reference:
    - {node: 2, dof: rz, force: 1.0}
    - {node: 2, dof: ry, force: 1.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 1.0, steps: 1}
output:
  vtk_segments: 4
  track:
    - {node: 2, dof: uy}
    - {node: 2, dof: uz}
)");
  const std::string dir = run_config(run, "vtk_shape3d");
  EXPECT_EQ(compare_with_history(dir, 3), 2);
  const VtuFile f = read_vtu(read_pvd(dir + "/steps.pvd").back().second);
  ASSERT_EQ(f.points, 2 + 3);
  for (long p = 2; p < 5; ++p) {
    const double x = f.coordinates[static_cast<std::size_t>(3 * p)];
    const double uy = x * x / (2.0 * 2.0e4), uz = -x * x / (2.0 * 1.0e4);
    EXPECT_NEAR(f.value("displacement", p, 1), uy, 1e-4 * std::abs(uy)) << "x = " << x;
    EXPECT_NEAR(f.value("displacement", p, 2), uz, 1e-4 * std::abs(uz)) << "x = " << x;
  }
}
