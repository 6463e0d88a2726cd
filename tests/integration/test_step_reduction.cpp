// Step reduction (thesis 7.3.1.2), end to end: a failed step is re-applied as n_R sub-steps,
// down to three levels; after n_R good sub-steps the solution returns to the level above. Read
// back from history.csv (level, time and load factor of every converged step) and progress.log.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "run_chord.hpp"

using namespace chord_test;

namespace {

/// The levels of the converged steps in progress.log, and the level each reduction announced.
struct LogLevels {
  std::vector<int> converged;   // "step N  phase P  level L ..." lines, in order
  std::vector<int> reduced_to;  // "step reduced to level L"
  std::vector<int>
      next_after_reduction;  // level of the first converged step after each run of reductions
  int terminated = 0;        // "step terminated at level L" lines
};

LogLevels parse_log(const std::string& text) {
  LogLevels out;
  std::istringstream in(text);
  std::string line;
  int pending = -1;  // last announced level not yet followed by a converged step
  while (std::getline(in, line)) {
    int level = 0;
    if (line.rfind("step ", 0) == 0) {
      const auto at = line.find("level ");
      if (at == std::string::npos) continue;
      level = std::stoi(line.substr(at + 6));
      out.converged.push_back(level);
      if (pending >= 0) out.next_after_reduction.push_back(pending == level ? 1 : 0);
      pending = -1;
    } else if (line.find("step reduced to level ") != std::string::npos) {
      level = std::stoi(line.substr(line.find("level ") + 6));
      out.reduced_to.push_back(level);
      pending = level;
    } else if (line.find("step terminated at level ") != std::string::npos) {
      ++out.terminated;
    }
  }
  return out;
}

}  // namespace

TEST(StepReduction, FailedStepsDeepenToLevelThreeAndReturnToLevelZero) {
  // The square diamond frame (configs/diamond_frame.yaml) pulled apart under load control with
  // a large increment (p = 4 per step) and only 3 full-Newton iterations: the first steps, where
  // the frame is most nonlinear, fail down to level 3; as the members straighten the response
  // stiffens, the sub-steps converge and the levels climb back to 0.
  const std::string config =
      write_file("step_reduction_diamond.yaml", R"(title: diamond frame, forced step reduction
dimension: 2
sections:
  bar: {type: elastic, E: 2.1e11, A: 1.0e-3, I: 8.3333333333333e-8}
nodes:
  1: [0, 1.4142135623731]
  2: [1.4142135623731, 0]
  3: [0, -1.4142135623731]
  4: [-1.4142135623731, 0]
elements:
  - {type: quartic, section: bar, connect: [[1, 2], [2, 3], [3, 4], [4, 1]]}
restraints:
  - {node: 3, dofs: [ux, uy]}
  - {node: 1, dofs: [ux]}
loads:
  reference:
    - {node: 1, dof: uy, force: 8750.0}
analysis:
  type: static
  phases:
    - {control: load, increment: 4.0, steps: 20, sign: keep}
  solution: {iterations: 3, reformations: 3, step_reduction: 5, divergence_check_after: 3,
             tolerance: 1.0e-5, norm: force, reference: {force: 8750.0, moment: 17500.0},
             max_norm: 1000.0}
output:
  track:
    - {node: 1, dof: uy}
)");
  const std::string out = output_path("step_reduction_diamond");
  const RunResult r = run_chord("run '" + config + "' --out '" + out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_EQ(summary_field(out, "status"), "completed");
  const auto h = read_history(out);
  const auto& lf = h.at("load_factor");
  const auto& level = h.at("level");
  const auto& time = h.at("time");
  ASSERT_FALSE(lf.empty());
  const double increment = 4.0, nR = 5.0;

  // Every level 1, 2 and 3 is reached, never a fourth (thesis 7.3.1.2: three levels).
  std::set<int> levels;
  for (const double l : level) levels.insert(static_cast<int>(l));
  EXPECT_TRUE(levels.count(1) && levels.count(2) && levels.count(3))
      << "levels reached: " << levels.size();
  EXPECT_LE(*levels.rbegin(), 3);
  // ... and the solution comes back to level 0 after the deepest level.
  std::size_t last_level3 = 0;
  for (std::size_t i = 0; i < level.size(); ++i)
    if (level[i] == 3.0) last_level3 = i;
  bool back_to_zero = false;
  for (std::size_t i = last_level3; i < level.size(); ++i)
    back_to_zero = back_to_zero || level[i] == 0.0;
  EXPECT_TRUE(back_to_zero) << "no level-0 step after the last level-3 step";
  EXPECT_EQ(level.back(), 0.0);

  double lambda = 0.0, t = 0.0;
  for (std::size_t i = 0; i < lf.size(); ++i) {
    const double scale = std::pow(nR, -level[i]);
    // A level-k step applies 1/n_R^k of the original load increment (exact arithmetic on
    // powers of 5 up to round-off: 1e-9).
    EXPECT_NEAR(lf[i] - lambda, increment * scale, 1e-9) << "row " << i << " at level " << level[i];
    // A level-k step starts where a level-k step of the level above's subdivision starts:
    // the return to a level happens only after n_R good sub-steps completed its step.
    const double position = t / scale;
    EXPECT_NEAR(position, std::round(position), 1e-6)
        << "row " << i << " at level " << level[i] << " starts at " << t;
    EXPECT_NEAR(time[i] - t, scale, 1e-9);
    lambda = lf[i];
    t = time[i];
  }
  EXPECT_NEAR(lf.back(), 20 * increment, 1e-9);  // all 20 original steps completed

  // progress.log: each failure is logged, each reduction announces a level one deeper, and the
  // next converged step runs at the announced level.
  const LogLevels log = parse_log(read_text(out + "/progress.log"));
  EXPECT_EQ(log.converged.size(), lf.size());
  ASSERT_FALSE(log.reduced_to.empty());
  for (const int l : log.reduced_to) {
    EXPECT_GE(l, 1);
    EXPECT_LE(l, 3);
  }
  for (const int ok : log.next_after_reduction) EXPECT_EQ(ok, 1);
  EXPECT_EQ(std::to_string(log.terminated), summary_field(out, "step_reductions"));
  EXPECT_EQ(log.terminated, static_cast<int>(log.reduced_to.size()));  // no failure at level 3 here
}

TEST(StepReduction, LoadControlEndsAtTheLimitAfterLevelThreeFails) {
  // Lee's frame (configs/lee_frame_5.yaml): load control at 0.1 per step cannot pass the limit
  // point; the failing step is reduced to 0.02, 0.004, 0.0008 and, when level 3 fails too, the
  // phase terminates and automatic control takes over at level 0 (thesis B.3.2.2: load control
  // ends at level 3 at 1.8568).
  const std::string out = output_path("step_reduction_lee");
  const RunResult r = run_chord("run '" + source_path("configs/lee_frame_5.yaml") + "' --out '" +
                                out + "' --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto h = read_history(out);
  const auto& lf = h.at("load_factor");
  const auto& level = h.at("level");
  const auto& phase = h.at("phase");
  std::size_t last1 = 0;
  std::set<int> levels;
  double lambda = 0.0;
  for (std::size_t i = 0; i < lf.size() && phase[i] == 1.0; ++i) {
    levels.insert(static_cast<int>(level[i]));
    EXPECT_NEAR(lf[i] - lambda, 0.1 * std::pow(5.0, -level[i]), 1e-9) << "row " << i;
    lambda = lf[i];
    last1 = i;
  }
  EXPECT_EQ(levels, (std::set<int>{0, 1, 2, 3}));
  EXPECT_EQ(level[last1], 3.0);  // the phase ended on a level-3 sub-step
  ASSERT_LT(last1 + 1, lf.size());
  EXPECT_EQ(phase[last1 + 1], 2.0);
  EXPECT_EQ(level[last1 + 1], 0.0);  // the next phase starts afresh at level 0
  const std::string log = read_text(out + "/progress.log");
  EXPECT_NE(log.find("phase 1 (load control) terminated at reduction level 3"), std::string::npos)
      << log;
  EXPECT_NE(log.find("phase 1 (load control) ended early: the next phase starts"),
            std::string::npos)
      << log;
  // The run goes on and completes, but summary.json says a phase was cut short (not "all
  // phases completed") and which one, with its message.
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"completed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"message\": \"all phases run; 1 of 2 ended early and handed over to "
                         "the next (thesis 7.3.1.2), the first: phase 1 (load control) "
                         "terminated at reduction level 3"),
            std::string::npos)
      << summary;
  EXPECT_NE(summary.find("\"phases_cut_short\": [\"phase 1 (load control) terminated at "
                         "reduction level 3"),
            std::string::npos)
      << summary;
}
