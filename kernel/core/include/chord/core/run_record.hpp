#pragma once
/// \file run_record.hpp
/// What an analysis reports as it goes, as plain data: the row of a converged step, the
/// run's counters, the progress numbers and the state to draw. The application writes them
/// (history.csv, summary.json, the progress display, ParaView files).

#include <chord/element.hpp>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace chord {

/// One converged step (a history.csv row without its tracked columns).
struct HistoryRow {
  long step = 0;
  int phase = 0;
  double time = 0.0;
  double load_factor = 0.0;
  bool has_load_factor = true;
  int level = 0;
  int iterations = 0;
  double norm = 0.0;
  std::vector<double> tracked;
  /// Something happened at this step: an element event at its commit (e.g. a plastic
  /// hinge formed) or an automatic subdivision. Not a history.csv column; the ParaView
  /// series keeps such steps when it thins (issue 23).
  bool notable = false;
};

/// The run's outcome and counters (summary.json).
struct RunSummary {
  std::string status = "failed";  ///< completed | stopped | failed
  std::string message;
  long steps = 0;
  double max_load_factor = 0.0;
  double min_load_factor = 0.0;
  std::map<std::string, int> elements;
  int max_front = 0;
  double wall_seconds = 0.0;
  long iterations = 0;
  long step_reductions = 0;
  long subdivisions = 0;  ///< elements replaced by automatic subdivision (thesis 3.4)
  /// Of those, the ones whose element gave a reason (Refinement::reason): (reason, count)
  /// in the order the reasons first occurred.
  std::vector<std::pair<std::string, long>> subdivisions_by_reason;
  void count_subdivision(const std::string& reason) {
    for (auto& [r, n] : subdivisions_by_reason)
      if (r == reason) {
        ++n;
        return;
      }
    subdivisions_by_reason.emplace_back(reason, 1);
  }
  /// Static phases that ended before their steps (terminated at the last reduction level)
  /// and handed over to the next phase (thesis 7.3.1.2): each one's message. A run whose
  /// last phase ran to its end is still "completed", but not "all phases completed".
  std::vector<std::string> phases_cut_short;
  int nodes = 0;  ///< nodes at the end (subdivision adds some)
  std::string title;

  /// Checkpoints: the counters a resumed run continues (not the element counts or the time).
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.status, self.message, self.steps, self.max_load_factor, self.min_load_factor,
       self.max_front, self.iterations, self.step_reductions, self.subdivisions,
       self.subdivisions_by_reason, self.phases_cut_short);
  }
};

/// Where a run stands, for a progress display.
struct ProgressState {
  long steps = 0;         ///< converged steps so far
  double fraction = 0.0;  ///< of the planned steps (static) or of the time span (0..1);
                          ///< negative: unknown (automatic control without 'steps')
  bool has_load_factor = true;
  double load_factor = 0.0;
  double time = 0.0;
  long iterations = 0;        ///< total
  long step_reductions = 0;   ///< total
  long elements_created = 0;  ///< by subdivision since the start
};

/// The committed state to draw: displacements (model freedoms) and, in dynamic analysis,
/// velocities and accelerations.
struct DrawnState {
  const Vector* displacements = nullptr;
  const Vector* velocities = nullptr;
  const Vector* accelerations = nullptr;
  bool deflected_shapes = true;  ///< false: straight lines (mode shapes)
};

/// A number as the progress log prints it: `precision` significant digits.
std::string log_number(double x, int precision = 6);

/// Append to a progress-log line `text`, or an integer, right-aligned in `width` characters
/// (as a stream writes it after `std::setw(width)`; 0: as it is), without a stream.
void append_field(std::string& line, std::string_view text, int width = 0);
void append_field(std::string& line, long value, int width = 0);

/// A step's progress-log line: "step", the step number in `step_width`, the segment
/// (`segment` "phase" or "stage" and its number), the reduction level, `quantity` with the
/// value's 8 digits in `value_width`, the iterations and the norm.
std::string progress_step_line(const HistoryRow& row, int step_width, std::string_view segment,
                               std::string_view quantity, double value, int value_width);

}  // namespace chord
