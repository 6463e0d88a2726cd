// Checkpoints and restart (issue 11): `chord run --checkpoint-every N` killed with SIGKILL
// half-way, then `chord resume`, gives history.csv byte for byte equal to an uninterrupted
// run; bad checkpoints and changed run files are refused with exit 2.

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>
#include <utility>

#include "run_chord.hpp"

using namespace chord_test;
namespace fs = std::filesystem;

namespace {

long lines_in(const fs::path& file) {
  std::ifstream in(file);
  long n = 0;
  std::string line;
  while (std::getline(in, line)) ++n;
  return n;
}

/// Start `chord run FILE --out DIR --quiet --checkpoint-every EVERY` and kill it with SIGKILL
/// once history.csv has `rows` lines and a checkpoint exists. Returns false when the run
/// ended before it could be killed.
bool run_and_kill(const std::string& file, const std::string& out, int every, long rows) {
  fs::remove_all(out);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string every_text = std::to_string(every);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execl(CHORD_EXECUTABLE, CHORD_EXECUTABLE, "run", file.c_str(), "--out", out.c_str(),
            "--quiet", "--checkpoint-every", every_text.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  const fs::path history = fs::path(out) / "history.csv";
  const fs::path checkpoint = fs::path(out) / "checkpoint.bin";
  for (;;) {
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;  // finished first
    std::error_code ec;
    if (fs::exists(checkpoint, ec) && lines_in(history) >= rows) break;
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
}

/// The kill-and-resume check of one run file: reference run, killed run, resume, compare.
/// `shorter`: a stop condition replacing the run file's (to keep the sanitizer build's suite
/// short), as {text in the file, replacement}.
void expect_bit_identical_resume(const std::string& config, const std::string& name, int every,
                                 const std::pair<std::string, std::string>& shorter = {}) {
  std::string file = source_path(config);
  if (!shorter.first.empty()) {
    std::string text = read_text(file);
    const auto at = text.find(shorter.first);
    ASSERT_NE(at, std::string::npos) << config;
    text.replace(at, shorter.first.size(), shorter.second);
    file = write_file(name + ".yaml", text);
  }
  const std::string reference = output_path(name + "_reference");
  fs::remove_all(reference);
  const RunResult r = run_chord("run '" + file + "' --quiet --out '" + reference + "'");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const long total = lines_in(fs::path(reference) / "history.csv");
  ASSERT_GT(total, 4 * every);

  const std::string killed = output_path(name + "_killed");
  bool was_killed = false;
  // Half-way; should the machine be so fast that the run ends first, try earlier.
  for (long rows : {total / 2, total / 4, 2L * every})
    if ((was_killed = run_and_kill(file, killed, every, rows))) break;
  ASSERT_TRUE(was_killed) << "the run always ended before it could be killed";
  const long left = lines_in(fs::path(killed) / "history.csv");
  EXPECT_LT(left, total) << "killed after the last step";
  ASSERT_TRUE(fs::exists(fs::path(killed) / "checkpoint.bin"));

  const RunResult resumed = run_chord("resume '" + killed + "' --quiet");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_EQ(read_text(killed + "/history.csv"), read_text(reference + "/history.csv"))
      << config << ": killed with " << left << " of " << total << " lines";
  if (fs::exists(fs::path(reference) / "steps.pvd")) {  // the ParaView series continues too
    EXPECT_EQ(read_text(killed + "/steps.pvd"), read_text(reference + "/steps.pvd")) << config;
  }
  EXPECT_EQ(summary_field(killed, "status"), "completed");
  // the phases cut short before the kill are in the checkpoint (format 5), so the message
  // says them as the uninterrupted run's does
  EXPECT_EQ(summary_field(killed, "message"), summary_field(reference, "message"));
  EXPECT_EQ(summary_field(killed, "steps"), summary_field(reference, "steps"));
  EXPECT_EQ(summary_field(killed, "iterations"), summary_field(reference, "iterations"));
  EXPECT_EQ(summary_field(killed, "subdivisions"), summary_field(reference, "subdivisions"));
  EXPECT_EQ(summary_field(killed, "nodes"), summary_field(reference, "nodes"));
  EXPECT_NE(read_text(killed + "/progress.log").find("resumed from the checkpoint of step"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(fs::path(killed) / "checkpoint.bin")) << "left after the run ended";
}

}  // namespace

// Static proportional loading, automatic displacement control, plastic hinges with automatic
// subdivision (both diagonals split: the journal replays them on resume).
TEST(Checkpoint, KilledStaticAutomaticRunWithSubdivisionResumesBitIdentical) {
  // Stopped at -120 mm instead of -300 mm: past the peak, both splits and the post-buckling
  // hinge sequence, at a quarter of the run time.
  expect_bit_identical_resume("configs/plastic_hinge/k_frame_subdivision.yaml", "ckp_k_hinge", 7,
                              {"between: [-300, 0]", "between: [-120, 0]"});
}

// The same frame in 3D: end vectors of the incremental chord system (eq. 2.12) and the 3D
// hinge split replayed.
// Geometric refinement (docs/geometric-refinement.md): 9 splits decided from the saved trial
// states' indicators, replayed from the journal on resume.
TEST(Checkpoint, KilledRunWithGeometricRefinementResumesBitIdentical) {
  expect_bit_identical_resume("configs/geometric/lee_frame_adaptive.yaml", "checkpoint_geometric",
                              5);
}

// The limit-load goal: the replayed splits read the critical mode they recorded, and the
// resumed run knows whether the limit was passed.
TEST(Checkpoint, KilledRunWithTheLimitLoadGoalResumesBitIdentical) {
  expect_bit_identical_resume("configs/geometric/lee_frame_goal.yaml", "checkpoint_goal", 5);
}

TEST(Checkpoint, KilledSpaceFrameRunWithSubdivisionResumesBitIdentical) {
  expect_bit_identical_resume("configs/plastic_hinge/k_frame_3d_subdivision.yaml", "ckp_k_3d", 7,
                              {"between: [-300, 0]", "between: [-120, 0]"});
}

// Distributed plasticity: quartic_spread elements refined into cubic elements whose
// monitoring points carry bilinear-steel states (25 subdivisions).
TEST(Checkpoint, KilledSpreadRunResumesBitIdentical) {
  expect_bit_identical_resume("configs/spread/k_frame.yaml", "ckp_k_spread", 11);
}

// Dynamic (Newmark, El Centro) with joints and quartic_spread subdivision (Appendix B.7).
TEST(Checkpoint, KilledDynamicRunWithSubdivisionResumesBitIdentical) {
  expect_bit_identical_resume("configs/dynamic/joint_frame_spread.yaml", "ckp_dyn_spread", 9);
}

// Static time history, cubic elements with the multisurface steel under cyclic loading
// (path-dependent material memory).
TEST(Checkpoint, KilledTimeHistoryRunResumesBitIdentical) {
  expect_bit_identical_resume("configs/sway_frame_cyclic_multisurface.yaml", "ckp_th_multi", 13);
}

// Dynamic ground-motion run of a building (3000 steps, Rayleigh damping elements).
TEST(Checkpoint, KilledGroundMotionRunResumesBitIdentical) {
  expect_bit_identical_resume("configs/dynamic/building_ground_motion.yaml", "ckp_building", 100);
}

TEST(Checkpoint, ResumeWithoutCheckpointIsBadInput) {
  const std::string out = output_path("ckp_none");
  fs::remove_all(out);
  const RunResult r = run_chord("run '" + source_path("configs/linear/portal_2d.yaml") +
                                "' --quiet --out '" + out + "' --checkpoint-every 1");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // A finished run leaves no checkpoint: nothing to resume.
  const RunResult again = run_chord("resume '" + out + "'");
  EXPECT_EQ(again.exit_code, 2) << again.output;
  EXPECT_NE(again.output.find("no checkpoint in"), std::string::npos) << again.output;
}

TEST(Checkpoint, DamagedCheckpointAndChangedRunFileAreRefused) {
  const std::string source = read_text(source_path("configs/spread/k_frame.yaml"));
  const std::string file = write_file("ckp_changed.yaml", source);
  const std::string out = output_path("ckp_changed");
  ASSERT_TRUE(run_and_kill(file, out, 5, 40));
  const fs::path checkpoint = fs::path(out) / "checkpoint.bin";
  const std::string good = read_text(checkpoint.string());

  {  // one byte changed in the middle
    std::string bad = good;
    bad[bad.size() / 2] = static_cast<char>(bad[bad.size() / 2] ^ 0x5a);
    std::ofstream(checkpoint, std::ios::binary) << bad;
    const RunResult r = run_chord("resume '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("damaged"), std::string::npos) << r.output;
  }
  {  // cut short
    std::ofstream(checkpoint, std::ios::binary) << good.substr(0, good.size() / 3);
    const RunResult r = run_chord("resume '" + out + "'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
  }
  std::ofstream(checkpoint, std::ios::binary) << good;
  write_file("ckp_changed.yaml", source + "\n# edited\n");
  const RunResult r = run_chord("resume '" + out + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("changed since the run started"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("ckp_changed.yaml"), std::string::npos) << r.output;
}

TEST(Checkpoint, ElementWithoutSavedStateIsRefusedBeforeTheRun) {
  // The test plugin's faulty_spring keeps no checkpoint state.
  const std::string plugin = std::string(CHORD_BAD_PLUGIN_DIR) + "/libchord_bad_plugin_3.so";
  const std::string text =
      "dimension: 2\n"
      "sections:\n  bar: {type: elastic, E: 200000.0, A: 100.0, I: 1000.0}\n"
      "nodes:\n  1: [0, 0]\n  2: [100, 0]\n  3: [100, 50]\n"
      "elements:\n"
      "  - {id: 1, type: elastic_beam, section: bar, nodes: [1, 2]}\n"
      "  - {id: 2, type: faulty_spring, nodes: [2, 3], stiffness: 1.0, fault: nan, at_step: 100}\n"
      "restraints:\n  - {nodes: [1, 3], dofs: all}\n"
      "loads:\n  reference:\n    - {node: 2, dof: uy, force: -1.0}\n"
      "analysis:\n  type: static\n  phases:\n    - {control: load, increment: 1.0, steps: 2}\n"
      "plugins: ['" +
      plugin + "']\n";
  const std::string out = output_path("ckp_unsupported");
  const RunResult r = run_chord("run '" + write_file("ckp_unsupported.yaml", text) +
                                "' --quiet --out '" + out + "' --checkpoint-every 1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("ckp_unsupported.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("element 2"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("cannot be checkpointed"), std::string::npos) << r.output;
}
