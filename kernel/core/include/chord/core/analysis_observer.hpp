#pragma once
/// \file analysis_observer.hpp
/// What an analysis tells the world, and the one thing it asks of it (checkpoints). The core
/// writes no file: the application implements this interface with its result files, the
/// progress display and checkpoint files (chord/app/results_observer.hpp); a script or a
/// test may implement it otherwise.

#include <chord/core/model.hpp>
#include <chord/core/run_record.hpp>
#include <chord/core/structure_state.hpp>
#include <string>

namespace chord {

class AnalysisObserver {
 public:
  virtual ~AnalysisObserver() = default;

  /// A line for the run's log and the terminal.
  virtual void log(const std::string& line) = 0;
  /// A line for the run's log only (detail: iterations, events, step reductions).
  virtual void note(const std::string& line) = 0;
  /// The initial state (step 0) before the first step.
  virtual void initial_state(const HistoryRow& row, const Model& model, const StructureState& state,
                             bool dynamic) = 0;
  /// A converged, committed step.
  virtual void converged_step(HistoryRow& row, const Model& model, const StructureState& state,
                              bool dynamic) = 0;
  /// A phase (static) or stage (time history) ended — its steps done, a stop condition,
  /// or no convergence: `state` is its last committed state (after any subdivision since,
  /// on the new mesh). Called after the segment's last converged_step, if any.
  virtual void segment_ended(const Model& /*model*/, const StructureState& /*state*/,
                             bool /*dynamic*/) {}
  /// Where the run stands (at most once per converged step).
  virtual void progress(const ProgressState& state) = 0;

  /// Checkpoints: true when `step` (committed steps so far) should be checkpointed.
  virtual bool checkpoint_due(long /*step*/) const { return false; }
  /// Store the committed state of `step` (an opaque body the same driver reads back).
  virtual void write_checkpoint(long /*step*/, std::string /*body*/) {}
  /// Resuming: the body of the checkpoint to start from (nullptr: a fresh run).
  virtual const std::string* resume_body() const { return nullptr; }
  /// True when checkpoints are written or read (the mesh refiner then keeps its journal).
  virtual bool checkpoints() const { return false; }
};

}  // namespace chord
