#pragma once
/// \file vtk_thinning.hpp
/// Which committed steps go to the ParaView series (issue 23). Creating a file costs about
/// 15–40 µs of CPU on a small machine whatever its size, and drawing a state (deflected
/// shapes, every element's report) more than a step of a small model: a series of every
/// step can cost more than the analysis, and on runs of 10–20 ms (most of them start-up)
/// 50 files are already a fifth of it (measured: tools/bench/output_overhead.py). By
/// default it is thinned:
///
/// - a run of known length (every phase or stage gives its steps): every `every`-th step
///   (history.csv's), by a multiple of it so that about kMaxVtkStates files are written
///   (past the planned steps — step reductions add steps — the spacing doubles as below);
/// - a run of unknown length (a phase ending on a stop condition): every `every`-th step
///   for the first kStatesPerSpacing states, then every 2nd, 4th, 8th... of them, the
///   spacing doubling after each kStatesPerSpacing states: the series grows with the
///   logarithm of the run's length (about 35 files for 100 steps, 60 for 600, 100 for
///   10⁴) and the decision needs no knowledge of the end;
/// - either way, also the steps where something happened (HistoryRow::notable: an element
///   event such as a plastic hinge, a subdivision), the steps after which a static run's load
///   factor turns (limit points, load reversals), and the last committed step of every phase
///   or stage (so the end of the run).
///
/// `output.vtk_every: N` writes exactly every N-th step instead (1: every step).

namespace chord {

/// Known length: about this many states.
inline constexpr long kMaxVtkStates = 30;
/// Unknown length: states written at each spacing before it doubles.
inline constexpr long kStatesPerSpacing = 10;

class VtkThinning {
 public:
  /// `vtk_every`: exactly every `stride`-th step (and the initial state), nothing else.
  static VtkThinning exactly_every(long stride);
  /// The default: `every` = history.csv's; `planned` = the run's steps (0: unknown);
  /// `load_turns`: keep the steps where the load factor turns (static runs).
  static VtkThinning thinned(long every, long planned, bool load_turns);

  /// Whether `step` is due by its spacing (step 0, the initial state, always is).
  bool due(long step) const;
  /// Whether notable steps, load factor turns and segment ends are kept beside due ones.
  bool keeps_notable() const { return thinned_; }
  bool load_turns() const { return load_turns_; }

 private:
  long stride_ = 1;  ///< the fixed spacing, or the first of the doubling ones
  /// The default thinning: the spacing doubles after first_level_end_, notable steps kept.
  bool thinned_ = false;
  long first_level_end_ = 0;
  bool load_turns_ = false;
};

}  // namespace chord
