#pragma once
/// \file progress.hpp
/// The progress of a run on the terminal: a bar updated in place (carriage return) when
/// the output is a terminal, plain one-line updates every few seconds when it is not (a
/// pipe or a file: no control characters), nothing with --quiet.

#include <chord/core/run_record.hpp>
#include <chrono>
#include <cstddef>
#include <ostream>
#include <string>

namespace chord {

/// Where a run is, as the drivers report it after each converged step.
class ProgressDisplay {
 public:
  enum class Mode { bar, lines, off };
  /// `out` the stream, `mode` bar (a terminal), lines (not a terminal) or off (quiet).
  ProgressDisplay(std::ostream& out, Mode mode);
  /// Bar when `out` is stdout and stdout is a terminal, else lines; off when quiet.
  static Mode mode_for_stdout(bool quiet);

  /// A new state: drawn at once the first time, then at most every 0.1 s (bar) or 5 s
  /// (lines).
  void update(const ProgressState& state);
  /// Before another line goes to the same stream: clear the bar (it is redrawn by the
  /// next update, or by resume()).
  void interrupt();
  /// Redraw the bar after interrupt() and the line that was printed.
  void resume();
  /// Draw the last state (at 100 % when the run `completed`) and end the bar's line.
  void finish(bool completed);

  /// The text of one update (no control characters), e.g. for tests.
  std::string describe(const ProgressState& state, double elapsed_seconds, bool with_bar) const;

 private:
  void draw();

  std::ostream& out_;
  Mode mode_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
  ProgressState state_;
  bool any_ = false;         ///< an update arrived
  bool visible_ = false;     ///< the bar is on the current line
  bool pending_ = false;     ///< an update not drawn yet
  std::size_t columns_ = 0;  ///< terminal width (bar mode; 0: unknown, no truncation)
};

}  // namespace chord
