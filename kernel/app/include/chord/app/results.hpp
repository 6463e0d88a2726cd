#pragma once
/// \file results.hpp
/// Result files (config-format.md): history.csv, summary.json and progress.log, written
/// as the run goes and flushed after every converged step, so a crash loses nothing that
/// was already computed. Only committed (equilibrium) states are written. ParaView files
/// (vtk_output.hpp) follow the same rule.

#include <chord/app/output_file.hpp>
#include <chord/app/progress.hpp>
#include <chord/app/vtk_output.hpp>
#include <chord/app/vtk_thinning.hpp>
#include <chord/core/run_record.hpp>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace chord {

/// Where the result files stood at a checkpoint: a resumed run cuts them back to it.
struct ResultsCheckpoint {
  std::uint64_t history_bytes = 0;
  std::uint64_t progress_bytes = 0;
  std::string vtk_collection;  ///< steps.pvd's text (empty: no ParaView file yet)
  int vtk_files = 0;
  double wall_seconds = 0.0;  ///< of the run so far, resumed parts included
  /// What the series' thinning remembers (so that a resumed run writes the same states): the
  /// last state written, and the load factor turn detector's last row and increments.
  long vtk_last_step = -1;
  double vtk_last_time = 0.0;
  bool seen_load_factor = false;
  double seen_load_factor_value = 0.0, last_increment = 0.0, largest_increment = 0.0;

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.history_bytes, self.progress_bytes, self.vtk_collection, self.vtk_files,
       self.wall_seconds, self.vtk_last_step, self.vtk_last_time, self.seen_load_factor,
       self.seen_load_factor_value, self.last_increment, self.largest_increment);
  }
};

class ResultsWriter {
 public:
  /// Creates the folder and opens the files; throws OutputFolderError when it cannot. Every
  /// later write is checked: a failure throws OutputError naming the file and the reason.
  ResultsWriter(std::filesystem::path directory, const std::vector<std::string>& track_names,
                bool quiet);
  /// Reopen the folder of a run resumed from a checkpoint: history.csv and progress.log are
  /// cut back to where they stood and appended from there; enable_vtk() continues steps.pvd.
  ResultsWriter(std::filesystem::path directory, bool quiet, const ResultsCheckpoint& at);
  const std::filesystem::path& directory() const { return directory_; }
  /// Whether this continues a run from a checkpoint.
  bool resumed() const { return resumed_.has_value(); }
  /// Wall-clock seconds of the whole run: since this writer was made, plus those of the run
  /// before its checkpoint when resumed.
  double wall_seconds() const;
  /// Where the files stand now (all flushed).
  ResultsCheckpoint checkpoint();

  void write_step(const HistoryRow& row);

  /// ParaView output (steps.pvd and vtk/step_NNNNNN.vtu in the results folder) of the
  /// initial state (step 0) and the steps `thinning` keeps; `segments` per deflected element.
  void enable_vtk(const VtkThinning& thinning, int segments);
  bool vtk_enabled() const { return vtk_ != nullptr; }
  int vtk_segments() const { return vtk_segments_; }
  /// The committed state of `row`'s step to the ParaView files, when due. The .pvd time
  /// value is the time (static analysis: the pseudo-time, which grows monotonically where
  /// the load factor turns back at limit points); the load factor, time and step are
  /// each file's field data.
  void write_state(const HistoryRow& row, const Model& model, const DrawnState& state);
  /// A phase or stage ended in `state` (its last committed one, the last write_state's
  /// step): written when the thinning keeps segment ends and that step is not yet written.
  void end_segment(const Model& model, const DrawnState& state);
  /// The progress display on the terminal (progress.hpp): a bar when stdout is a terminal,
  /// plain lines otherwise, nothing when quiet.
  void show_progress(const ProgressState& state) { display_.update(state); }
  void finish_progress(bool completed) { display_.finish(completed); }

  /// One line in progress.log (and on the terminal unless quiet).
  void log(const std::string& line);
  /// A line for progress.log only.
  void log_file_only(const std::string& line);
  /// (Re)write summary.json atomically.
  void write_summary(const RunSummary& summary);

 private:
  std::filesystem::path directory_;
  OutputFile history_;
  std::string history_line_;  ///< the history.csv line being written (kept between steps)
  OutputFile progress_;
  bool quiet_;
  ProgressDisplay display_;
  /// The last step given to write_state: what end_segment writes.
  struct SeenStep {
    long step = -1;
    int phase = 0;
    double time = 0.0;
    double load_factor = 0.0;
    bool has_load_factor = false;
  };
  bool load_factor_turned(const HistoryRow& row);
  void write_vtk(const SeenStep& step, const Model& model, const DrawnState& state);

  std::unique_ptr<VtkSeries> vtk_;
  VtkThinning vtk_thinning_ = VtkThinning::exactly_every(1);
  SeenStep last_seen_;
  long last_written_ = -1;
  double last_written_time_ = 0.0;
  double last_increment_ = 0.0;     ///< the last load factor increment with a direction
  double largest_increment_ = 0.0;  ///< |Δλ| at most so far (what "no change" is against)
  int vtk_segments_ = 8;
  std::optional<ResultsCheckpoint> resumed_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// JSON string escaping.
std::string json_escape(const std::string& s);

}  // namespace chord
