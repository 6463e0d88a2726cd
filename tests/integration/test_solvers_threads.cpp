// Issue 12: the linear solver chosen by name (`solver: {type: ...}`, `--solver`) and threads
// for element state determination (`solution.threads`, `--threads`). With refined solves
// (`refine_solves: true`, solution_refinement.hpp) threads must not change a single bit of the
// results, nor must the solver.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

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

/// A copy of the run file with `solution: {refine_solves: true}` (the bit-for-bit claims hold
/// for refined solves; the default is unrefined), its `file:` paths made absolute.
std::string refined(const std::string& config) {
  const std::filesystem::path path = config.front() == '/' ? config : source_path(config);
  std::string text = read_text(path.string());
  const std::string block = "\n  solution:\n";
  const std::size_t at = text.find(block);
  EXPECT_NE(at, std::string::npos) << config;
  if (at == std::string::npos) return config;
  text.insert(at + block.size(), "    refine_solves: true\n");
  const std::string folder = path.parent_path().string() + "/";
  for (std::size_t f = text.find("{file: "); f != std::string::npos;
       f = text.find("{file: ", f + 1))
    if (text[f + 7] != '/') text.insert(f + 7, folder);
  return write_file("refined_" + path.stem().string() + ".yaml", text);
}

void expect_same_bytes(const std::string& original) {
  {
    SCOPED_TRACE(original);
    const std::string config = refined(original);
    const std::string stem = std::filesystem::path(original).stem().string();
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

// The executable opens libgomp only when a run asks for threads (openmp_on_demand.cpp): a
// serial run does not map it, a threaded one does and shares its elements among the threads
// (the dynamic loader's own account, LD_DEBUG=libs, names each library it initializes).
TEST(Threads, TheThreadLibraryIsLoadedOnlyForThreads) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "sanitizer builds link libgomp (kernel/CMakeLists.txt)";
#endif
  const std::string portal = source_path("configs/linear/portal_2d.yaml");
  RunResult r = run_chord("run '" + portal + "' --quiet --out '" +
                              output_path("solvers_threads/portal_libs") + "'",
                          "LD_DEBUG=libs");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("calling init:"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("libgomp"), std::string::npos) << r.output;
  const std::string frame = generated("threads_libs.yaml",
                                      "--dim 2 --storeys 10 --bays 26 --elements quartic_hinge "
                                      "--analysis pushover --drift 0.005 --steps 1");
  r = run_chord("run '" + frame + "' --quiet --threads 2 --out '" +
                    output_path("solvers_threads/threads_libs") + "'",
                "LD_DEBUG=libs");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("calling init: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("libgomp.so"), std::string::npos) << r.output;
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

/// The sparse solvers of this build: `sparse`, and `cholmod` where CHOLMOD was found.
std::vector<std::string> sparse_solvers() {
  std::vector<std::string> names{"sparse"};
  if (run_chord("describe cholmod").exit_code == 0) names.push_back("cholmod");
  return names;
}

void expect_same_solver_bytes(const std::string& original, const std::string& options = "") {
  SCOPED_TRACE(original);
  const std::string config = refined(original);
  const std::string stem = std::filesystem::path(original).stem().string();
  run(config, stem + "_frontal", "--solver frontal " + options);
  const std::string frontal =
      read_text(output_path("solvers_threads/" + stem + "_frontal/history.csv"));
  EXPECT_FALSE(frontal.empty());
  for (const std::string& solver : sparse_solvers()) {
    SCOPED_TRACE(solver);
    run(config, stem + "_" + solver, "--solver " + solver + " " + options);
    EXPECT_EQ(frontal,
              read_text(output_path("solvers_threads/" + stem + "_" + solver + "/history.csv")));
  }
}

TEST(Solvers, SparseGivesTheFrontalResultsBitForBit) {
  // The sparse solvers (Eigen's LDLᵀ/LU; CHOLMOD's supernodal LLᵀ). Every solve is refined with
  // double-double residuals from the element matrices (solution_refinement.hpp), so the two
  // factorizations give the same bits and the same path: elastic static and dynamic runs (the arch;
  // the symmetric dome, whose antisymmetric freedoms are round-off; a 3-storey frame under 30 s of
  // El Centro), automatic displacement control through snap-back (Lee's frame), and path-dependent
  // plasticity with subdivision (plastic hinges with their unsymmetric tangent, hence LU;
  // distributed plasticity), whose paths part at the convergence tolerance's level on unrefined
  // solves.
  for (const std::string config :
       {"configs/arch_2.yaml", "configs/dome_static.yaml", "configs/lee_frame_5.yaml",
        "configs/dynamic/building_ground_motion.yaml",
        "configs/plastic_hinge/k_frame_subdivision.yaml", "configs/spread/k_frame.yaml"})
    expect_same_solver_bytes(config);
}

TEST(Solvers, UnrefinedSolvesAgreeToRoundOffOnElasticRuns) {
  // refine_solves: false (the refinement's time saved): an elastic run still agrees to the
  // solves' round-off; history.csv has 12 significant digits (a last-digit difference is up
  // to 1e-11 of the value).
  const std::string base = read_text(source_path("configs/arch_2.yaml"));
  std::string text = base;
  const std::size_t at = text.find("\n  solution:\n");
  ASSERT_NE(at, std::string::npos);
  text.insert(at + 12, "\n    refine_solves: false");
  const std::string file = write_file("arch_2_unrefined.yaml", text);
  const History frontal = run(file, "arch_unrefined_frontal", "--solver frontal");
  const History sparse = run(file, "arch_unrefined_sparse", "--solver sparse");
  ASSERT_EQ(frontal.at("step").size(), sparse.at("step").size());
  EXPECT_LE(worst_difference(frontal, sparse, frontal.at("step").size()), 1e-11);
  std::string bad = base;
  bad.insert(at + 12, "\n    refine_solves: sometimes");
  const RunResult r = run_chord("check '" + write_file("refine_bad.yaml", bad) + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("refine_solves"), std::string::npos) << r.output;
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
