#pragma once
/// \file step_reduction.hpp
/// Recovering from terminated steps (thesis 7.3.1.2).

#include <cmath>

namespace chord {

constexpr int max_reduction_level = 3;

/// Step reduction (7.3.1.2): a failed step is re-applied as n_R sub-steps, up to three
/// levels; after n_R good sub-steps the solution returns to the level above.
class ReductionLevels {
 public:
  explicit ReductionLevels(int sub_steps) : sub_steps_(sub_steps) {}
  int level() const { return level_; }
  double scale() const { return std::pow(static_cast<double>(sub_steps_), -level_); }
  /// After a failed step: false when already at the last level.
  bool reduce() {
    if (level_ == max_reduction_level) return false;
    done_[++level_] = 0;
    return true;
  }
  /// After a converged step: true when it completed a level-0 step.
  bool converged() {
    if (level_ == 0) return true;
    ++done_[level_];
    while (level_ > 0 && done_[level_] == sub_steps_) {
      done_[level_] = 0;
      if (--level_ == 0) return true;
      ++done_[level_];
    }
    return false;
  }
  void reset() {
    level_ = 0;
    done_[1] = done_[2] = done_[3] = 0;
  }
  /// True at the start of a fresh level-0 step.
  bool at_level0_start() const { return level_ == 0; }

  /// Checkpoints (state_archive.hpp).
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.sub_steps_, self.level_, self.done_[0], self.done_[1], self.done_[2], self.done_[3]);
  }

 private:
  int sub_steps_;
  int level_ = 0;
  int done_[max_reduction_level + 1] = {0, 0, 0, 0};
};

}  // namespace chord
