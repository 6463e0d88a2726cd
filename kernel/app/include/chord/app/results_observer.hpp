#pragma once
/// \file results_observer.hpp
/// The application's AnalysisObserver: what the analysis reports goes to the results folder
/// (progress.log, history.csv with the tracked quantities, the ParaView series), the
/// progress display, and the checkpoint file.

#include <chord/app/checkpoint.hpp>
#include <chord/app/results.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/core/analysis_observer.hpp>

namespace chord {

/// The committed value of a tracked quantity (a history.csv column).
double tracked_value(const Track& track, const Model& model, const StructureState& state);

class ResultsObserver final : public AnalysisObserver {
 public:
  ResultsObserver(ResultsWriter& results, const OutputSettings& output, Checkpoints& checkpoints)
      : results_(results), output_(output), checkpoints_(checkpoints) {}

  void log(const std::string& line) override { results_.log(line); }
  void note(const std::string& line) override { results_.log_file_only(line); }
  void initial_state(const HistoryRow& row, const Model& model, const StructureState& state,
                     bool dynamic) override;
  void converged_step(HistoryRow& row, const Model& model, const StructureState& state,
                      bool dynamic) override;
  void segment_ended(const Model& model, const StructureState& state, bool dynamic) override;
  void progress(const ProgressState& state) override { results_.show_progress(state); }
  bool checkpoint_due(long step) const override { return checkpoints_.due(step); }
  void write_checkpoint(long step, std::string body) override {
    checkpoints_.write(step, results_.checkpoint(), std::move(body));
  }
  const std::string* resume_body() const override {
    return checkpoints_.resume() ? &checkpoints_.resume()->body : nullptr;
  }
  bool checkpoints() const override { return checkpoints_.enabled() || checkpoints_.resume(); }

 private:
  ResultsWriter& results_;
  const OutputSettings& output_;
  Checkpoints& checkpoints_;
};

}  // namespace chord
