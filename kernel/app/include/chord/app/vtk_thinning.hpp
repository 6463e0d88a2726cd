#pragma once
/// \file vtk_thinning.hpp
/// Which committed steps go to the ParaView series (issue 23). Creating a file costs about
/// 15–40 µs of CPU on a small machine whatever its size, and drawing a state (deflected
/// shapes, every element's report) more than a step of a small model: a series of every
/// step can cost more than the analysis, and on runs of 10–20 ms (most of them start-up)
/// 50 files are already a fifth of it (measured: tools/bench/output_overhead.py). By
/// default it is thinned:
///
/// - a run of known length (every phase or stage gives its steps): by the run's progress,
///   the planned steps done (a static run's pseudo-time; a time history's time over its
///   stages' steps): the step that completes every n-th planned step, n ≥ kMinVtkSpacing
///   chosen so that about kMaxVtkStates files are written — the sub-steps of a step reduction are
///   not counted, so a reduced run writes the states of the planned one; only history.csv's rows
///   (multiples of `every`);
/// - a run of unknown length (a phase ending on a stop condition): every 2nd step (a
///   multiple of `every`) for the first kStatesPerSpacing states, then every 4th, 8th...,
///   the spacing doubling after each kStatesPerSpacing states: the series grows with the
///   logarithm of the run's length (about 20 files for 100 steps, 30 for 600, 50 for
///   10⁴) and the decision needs no knowledge of the end;
/// - either way, also the steps where something happened (HistoryRow::notable: an element
///   event such as a plastic hinge, a subdivision), the steps after which a static run's load
///   factor turns (limit points, load reversals), and the last committed step of every phase
///   or stage (so the end of the run).
///
/// `output.vtk_every: N` writes exactly every N-th step instead (1: every step).

#include <vector>

namespace chord {

/// Known length: about this many states.
inline constexpr long kMaxVtkStates = 20;
/// The closest spacing of a thinned series, in steps: every 2nd step at most (history.csv
/// and the plots have every step; `vtk_every: 1` writes them all).
inline constexpr long kMinVtkSpacing = 2;
/// Unknown length: states written at each spacing before it doubles (about 20 states for
/// 100 steps, 35 for 600: about as many as a run of known length over the usual lengths).
inline constexpr long kStatesPerSpacing = 6;

/// A time-history stage as planned: from `start` to `end` in `steps` steps.
struct PlannedStage {
  double start = 0.0, end = 0.0;
  long steps = 1;
};

class VtkThinning {
 public:
  /// `vtk_every`: exactly every `stride`-th step (and the initial state), nothing else.
  static VtkThinning exactly_every(long stride);
  /// The default: `every` = history.csv's; `planned` = the run's steps (0: unknown);
  /// `load_turns`: keep the steps where the load factor turns (static runs); `stages`: a
  /// time history's (empty: a static run, whose pseudo-time counts the planned steps).
  static VtkThinning thinned(long every, long planned, bool load_turns,
                             std::vector<PlannedStage> stages = {});

  /// Whether `step`, at `time` (history.csv's), is due by its spacing (step 0, the initial
  /// state, always is). A function of the step and time alone: a resumed run continues the
  /// same series.
  bool due(long step, double time) const;
  /// due(), unless the last state written (`last_step` at `last_time`, e.g. an element
  /// event's) is less than a spacing before: that state took this one's place, and the
  /// series keeps its spacing (thinned series only).
  bool due_after(long step, double time, long last_step, double last_time) const;
  /// Whether notable steps, load factor turns and segment ends are kept beside due ones.
  bool keeps_notable() const { return thinned_; }
  bool load_turns() const { return load_turns_; }
  /// The planned steps done at `time` (known length).
  double progress(double time) const;

 private:
  /// The spacing at `step` (unknown length: doubled as the run goes).
  long spacing(long step) const;

  long stride_ = 1;  ///< the fixed spacing, the first of the doubling ones, or in planned steps
  long every_ = 1;   ///< history.csv's rows
  /// The default thinning: notable steps kept; by progress when the length is known, else
  /// the spacing doubles after first_level_end_.
  bool thinned_ = false;
  bool by_progress_ = false;
  long first_level_end_ = 0;
  bool load_turns_ = false;
  std::vector<PlannedStage> stages_;
};

}  // namespace chord
