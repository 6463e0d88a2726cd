// Issue 12: the linear solver chosen by name (`solver: {type: ...}`, `--solver`) and threads
// for element state determination (`solution.threads`, `--threads`). Threads must not change
// a single bit of the results; the sparse solver must give the frontal solver's results.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "run_chord.hpp"

namespace {

using namespace chord_test;

using History = std::map<std::string, std::vector<double>>;

History run(const std::string& config, const std::string& name, const std::string& options) {
  const std::string out = output_path("solvers_threads/" + name);
  const std::string file = config.front() == '/' ? config : source_path(config);
  const RunResult r = run_chord("run '" + file + "' --out '" + out + "' --quiet " + options);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(summary_field(out, "status"), "completed");
  return read_history(out);
}

/// Largest difference between two histories, each column's relative to its largest
/// magnitude, over the first `rows` rows; `norm` (the residual at convergence: each
/// solver's own round-off) is left out.
double worst_difference(const History& a, const History& b, std::size_t rows) {
  double worst = 0.0;
  for (const auto& [name, x] : a) {
    if (name == "norm") continue;
    const std::vector<double>& y = b.at(name);
    double scale = 1e-300;
    for (const double v : x) scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < std::min({rows, x.size(), y.size()}); ++i)
      worst = std::max(worst, std::abs(x[i] - y[i]) / scale);
  }
  return worst;
}

void expect_same_bytes(const std::string& config) {
  {
    SCOPED_TRACE(config);
    const std::string stem = std::filesystem::path(config).stem().string();
    run(config, stem + "_t1", "--threads 1");
    run(config, stem + "_t2", "--threads 2");
    const std::string one = read_text(output_path("solvers_threads/" + stem + "_t1/history.csv"));
    const std::string two = read_text(output_path("solvers_threads/" + stem + "_t2/history.csv"));
    EXPECT_FALSE(one.empty());
    EXPECT_EQ(one, two);
  }
}

std::string generated(const std::string& name, const std::string& arguments) {
  const std::string path = output_path(name);
  std::filesystem::create_directories(CHORD_TEST_OUTPUT);
  const std::string command = "python3 '" + source_path("tools/genframe") + "' " + arguments +
                              " --out '" + path + "' > /dev/null";
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return path;
}

// Threads share the elements of a model only from 256 elements a thread (assembler.cpp), so
// these frames are large enough for two threads to run; the catalogue runs (serial below
// that size, whatever `threads`) check that the key leaves small models as they are.
TEST(Threads, HingeFramePushoverIsBitwiseTheSame) {
  // 2D 10 storeys x 26 bays of quartic_hinge members (530 elements) pushed to 2 % drift in 3
  // steps: 286 plastic hinges form, with their unsymmetric consistent tangent.
  expect_same_bytes(generated("threads_hinge.yaml",
                              "--dim 2 --storeys 10 --bays 26 --elements quartic_hinge "
                              "--analysis pushover --drift 0.02 --steps 3"));
}

TEST(Threads, GroundMotionIsBitwiseTheSame) {
  // Dynamic: 2D 9 storeys x 30 bays of quartics and lumped masses (828 elements) under
  // El Centro.
  expect_same_bytes(generated("threads_dynamic.yaml",
                              "--dim 2 --storeys 9 --bays 30 --elements quartic "
                              "--analysis ground_motion --duration 0.2 --dt 0.01"));
}

TEST(Threads, CatalogueRunsAreBitwiseTheSame) {
  for (const std::string config :
       {"configs/lee_frame_5.yaml", "configs/plastic_hinge/k_frame_subdivision.yaml"})
    expect_same_bytes(config);
}

TEST(Threads, RunFileKeyIsReadAndChecked) {
  const std::string base = read_text(source_path("configs/linear/portal_2d.yaml"));
  ASSERT_NE(base.find("analysis:"), std::string::npos);
  std::string bad = base;
  bad.replace(bad.find("analysis:"), 9, "analysis:\n  solution: {threads: 0}\n");
  const RunResult r = run_chord("check '" + write_file("threads_zero.yaml", bad) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("threads"), std::string::npos) << r.output;
  EXPECT_EQ(run_chord("run x.yaml --threads 0").exit_code, 2);
}

TEST(Solvers, SparseGivesTheFrontalResults) {
  // Elastic static (the arch) and dynamic runs (the dome under its load, a 3-storey frame
  // under 30 s of El Centro): every history value within 1e-11 of its column's largest.
  // history.csv has 12 significant digits (a last-digit difference is up to 1e-11 of the
  // value); the solves themselves agree to 1e-12 (unit tests).
  for (const std::string config : {"configs/arch_2.yaml", "configs/dynamic/dome_dynamic.yaml",
                                   "configs/dynamic/building_ground_motion.yaml"}) {
    SCOPED_TRACE(config);
    const std::string stem = std::filesystem::path(config).stem().string();
    const History frontal = run(config, stem + "_frontal", "--solver frontal");
    const History sparse = run(config, stem + "_sparse", "--solver sparse");
    ASSERT_EQ(frontal.at("step").size(), sparse.at("step").size());
    EXPECT_LE(worst_difference(frontal, sparse, frontal.at("step").size()), 1e-11);
  }
}

TEST(Solvers, SparseThroughPlasticHingesAndSubdivision) {
  // The K-frame with plastic hinges and subdivision (unsymmetric tangents: LU). Path-
  // dependent plasticity amplifies round-off: a step converges (norm < 1e-6) at a state that
  // depends on the solver's rounding, so the two paths part at the tolerance's level, and
  // step counts differ after the limit point. What must agree: the same histories to the
  // convergence tolerance up to the limit, the same peak load factor (to 1e-10) and the same
  // elements subdivided.
  const std::string config = "configs/plastic_hinge/k_frame_subdivision.yaml";
  const History frontal = run(config, "k_frame_frontal", "");
  const History sparse = run(config, "k_frame_sparse", "--solver sparse");
  const auto& lf = frontal.at("load_factor");
  const auto& ls = sparse.at("load_factor");
  const auto peak = [](const std::vector<double>& v) {
    return *std::max_element(v.begin(), v.end());
  };
  EXPECT_NEAR(peak(ls), peak(lf), 1e-10 * peak(lf));
  const std::size_t to_peak =
      static_cast<std::size_t>(std::max_element(lf.begin(), lf.end()) - lf.begin()) + 1;
  EXPECT_LE(worst_difference(frontal, sparse, to_peak), 1e-6);
  const std::string log_f = read_text(output_path("solvers_threads/k_frame_frontal/progress.log"));
  const std::string log_s = read_text(output_path("solvers_threads/k_frame_sparse/progress.log"));
  for (const std::string element : {"subdivision of element 1 ", "subdivision of element 2 "}) {
    EXPECT_NE(log_f.find(element), std::string::npos);
    EXPECT_NE(log_s.find(element), std::string::npos);
  }
}

TEST(Solvers, UnknownSolverIsBadInputWithAHint) {
  const std::string base = read_text(source_path("configs/linear/portal_2d.yaml"));
  std::string text = base;
  text.replace(text.find("analysis:"), 9, "analysis:\n  solver: {type: sparce}\n");
  const RunResult r = run_chord("check '" + write_file("solver_typo.yaml", text) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("did you mean 'sparse'"), std::string::npos) << r.output;
  text = base;
  text.replace(text.find("analysis:"), 9, "analysis:\n  solver: {type: sparse, method: lu}\n");
  EXPECT_EQ(run_chord("check '" + write_file("solver_lu.yaml", text) + "'").exit_code, 0);
}

}  // namespace
