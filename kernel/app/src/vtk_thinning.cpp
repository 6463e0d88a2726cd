/// \file vtk_thinning.cpp
#include <algorithm>
#include <chord/app/vtk_thinning.hpp>
#include <cmath>
#include <utility>

namespace chord {
namespace {

/// `steps` rounded up to a multiple of history.csv's `every`: the states are its rows.
long on_history_rows(long steps, long every) {
  return std::max(1L, (steps + every - 1) / every) * every;
}

}  // namespace

VtkThinning VtkThinning::exactly_every(long stride) {
  VtkThinning t;
  t.stride_ = std::max(1L, stride);
  return t;
}

VtkThinning VtkThinning::thinned(long every, long planned, bool load_turns,
                                 std::vector<PlannedStage> stages) {
  VtkThinning t;
  every = std::max(1L, every);
  t.every_ = every;
  t.thinned_ = true;
  t.load_turns_ = load_turns;
  if (planned > 0) {
    const long steps_per_state =
        std::max(kMinVtkSpacing, (planned + kMaxVtkStates - 1) / kMaxVtkStates);
    t.stride_ = on_history_rows(steps_per_state, every);
    t.by_progress_ = true;
    t.stages_ = std::move(stages);
  } else {
    t.stride_ = on_history_rows(kMinVtkSpacing, every);
    t.first_level_end_ = kStatesPerSpacing * t.stride_;
  }
  return t;
}

double VtkThinning::progress(double time) const {
  if (stages_.empty()) return time;  // a static run's pseudo-time: level-0 steps done
  double done = 0.0;
  for (const PlannedStage& s : stages_) {
    const double dt = (s.end - s.start) / static_cast<double>(std::max(1L, s.steps));
    if (time <= s.end || &s == &stages_.back())
      return done + (dt > 0.0 ? (time - s.start) / dt : 0.0);
    done += static_cast<double>(s.steps);
  }
  return done;
}

bool VtkThinning::due(long step, double time) const {
  if (step <= 0) return true;
  if (by_progress_) {
    if (step % every_ != 0) return false;
    // The step that completes a planned step lands on a whole number, within the round-off
    // of summing sub-steps or time steps (far below a sub-step, 1/n_R³ of a step).
    const double p = progress(time), whole = std::round(p);
    return whole >= 1.0 && std::abs(p - whole) <= 1e-6 && static_cast<long>(whole) % stride_ == 0;
  }
  return step % spacing(step) == 0;
}

long VtkThinning::spacing(long step) const {
  long spacing = stride_;
  if (thinned_ && !by_progress_) {
    // Unknown length: spacing 2^j·stride for steps in [(2^j − 1)·K·stride, (2^(j+1) − 1)·K·
    // stride), about K states each.
    long level_end = first_level_end_;
    while (step >= level_end && spacing < (1L << 40)) {
      spacing *= 2;
      level_end += kStatesPerSpacing * spacing;
    }
  }
  return spacing;
}

bool VtkThinning::due_after(long step, double time, long last_step, double last_time) const {
  if (!due(step, time)) return false;
  if (!thinned_ || last_step < 0 || step <= 0) return true;
  if (by_progress_)
    return progress(time) - progress(last_time) >= static_cast<double>(stride_) - 1e-6;
  return step - last_step >= spacing(last_step);
}

}  // namespace chord
