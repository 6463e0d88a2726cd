#pragma once
/// \file increment_loop.hpp
/// The one loop of every incremental analysis (thesis 7.3.1): try a step; when it fails,
/// reduce it (7.3.1.2) or let the strategy recover; when it converges, let the elements
/// subdivide (3.4) and re-apply the step on the new mesh, else commit, record and
/// checkpoint. What a step controls — a load increment, a displacement, an automatically
/// chosen freedom, a time step — is the strategy's (proportional_loading.hpp,
/// time_stepping.hpp).

#include <chord/core/analysis_observer.hpp>
#include <chord/core/analysis_settings.hpp>
#include <chord/core/mesh_refiner.hpp>
#include <chord/core/model.hpp>
#include <chord/core/newton_iteration.hpp>
#include <chord/core/run_record.hpp>
#include <chord/core/step_reduction.hpp>
#include <chord/core/structure_state.hpp>
#include <chord/state_archive.hpp>
#include <optional>
#include <string>

namespace chord {

/// What one step is, decided by the analysis.
class StepStrategy {
 public:
  virtual ~StepStrategy() = default;
  /// The control of the next attempt, at the reduction `levels` (scaled by them); may set up
  /// the load pattern (time histories).
  virtual StepControl attempt(const ReductionLevels& levels) = 0;
  /// After a failure at the last reduction level: true when the strategy tries another way
  /// (e.g. automatic control switches its freedom, 7.1.3), having reset `levels`.
  virtual bool recover(const StepResult& /*failed*/, ReductionLevels& /*levels*/) { return false; }
  /// Why the run cannot go on after an unrecoverable failure.
  virtual std::string failure(const StepResult& failed) const = 0;
  /// The attempt converged and was committed at `levels` (before their update): advance
  /// time or pseudo-time, fill the row's phase, time and load factor.
  virtual void committed(const ReductionLevels& levels, HistoryRow& row) = 0;
  /// The progress.log line of a committed step.
  virtual std::string step_line(const HistoryRow& row) const = 0;
  /// A reason to stop after this step (a stop condition, a static limit point).
  virtual std::optional<std::string> stop() const { return std::nullopt; }
  /// A level-0 step was completed (`level`: that of its last sub-step).
  virtual void level0_done(const StepResult& /*last*/, int /*level*/) {}
  /// Fraction of the run done (0..1); negative: unknown.
  virtual double fraction() const = 0;
  /// Checkpoints: the strategy's own counters (and its integrator's state).
  virtual void save_state(StateWriter& out) const = 0;
  virtual void load_state(StateReader& in) = 0;
};

/// Where a run of steps stands (checkpointed between steps).
struct LoopPosition {
  int segment = 0;     ///< phase or stage index
  int steps_done = 0;  ///< level-0 steps done in it
  ReductionLevels levels{1};
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.segment, self.steps_done, self.levels);
  }
};

class IncrementLoop {
 public:
  enum class End { steps_done, stopped, terminated };

  IncrementLoop(Model& model, const AnalysisSettings& settings, AnalysisObserver& observer,
                RunSummary& summary, std::vector<std::size_t> order, bool dynamic);

  /// Take steps until `steps` level-0 steps are done in `position`'s segment, a stop
  /// reason or an unrecoverable failure (summary.message says which); then tell the
  /// observer the segment ended (AnalysisObserver::segment_ended).
  End run(StepStrategy& strategy, int steps, LoopPosition& position);

  /// Checkpoints: the loop's counters, the strategy's, then the structure (mesh journal,
  /// state, elements).
  void write_checkpoint(const StepStrategy& strategy, const LoopPosition& position);
  /// Read what write_checkpoint wrote: the position first, then (by `resume_strategy`, once
  /// the driver knows the segment) the strategy, then the structure. Throws CheckpointError.
  template <class MakeStrategy>
  LoopPosition read_checkpoint(const std::string& body, const std::string& name,
                               MakeStrategy&& resume_strategy);

  NewtonIteration& newton() { return newton_; }
  StructureState& state() { return state_; }
  const StructureState& state() const { return state_; }
  /// Committed steps so far (a resumed run counts those before the checkpoint).
  long steps() const { return step_; }
  /// The mesh refiner keeps its journal (checkpoints are written or read).
  void keep_refinement_journal() { refiner_.keep_journal(); }

 private:
  End take_steps(StepStrategy& strategy, int steps, LoopPosition& position);
  /// `notable`: the step's commit gave element events, or the mesh was subdivided in it.
  void record(StepStrategy& strategy, const ReductionLevels& levels, const StepResult& step,
              bool notable);
  void read_structure(StateReader& in);
  void read_counters(StateReader& in, LoopPosition& position);

  Model& model_;
  const AnalysisSettings& settings_;
  AnalysisObserver& observer_;
  RunSummary& summary_;
  bool dynamic_;
  NewtonIteration newton_;
  MeshRefiner refiner_;
  StructureState state_;
  long step_ = 0;
  bool any_step_ = false;
  long initial_elements_;
};

template <class MakeStrategy>
LoopPosition IncrementLoop::read_checkpoint(const std::string& body, const std::string& name,
                                            MakeStrategy&& resume_strategy) {
  StateReader in(body, name);
  LoopPosition position;
  read_counters(in, position);
  StepStrategy& strategy = resume_strategy(position.segment);
  strategy.load_state(in);
  read_structure(in);
  in.expect_end();
  return position;
}

}  // namespace chord
