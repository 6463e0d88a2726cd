/// \file vtk_thinning.cpp
#include <algorithm>
#include <chord/app/vtk_thinning.hpp>

namespace chord {

VtkThinning VtkThinning::exactly_every(long stride) {
  VtkThinning t;
  t.stride_ = std::max(1L, stride);
  return t;
}

VtkThinning VtkThinning::thinned(long every, long planned, bool load_turns) {
  VtkThinning t;
  every = std::max(1L, every);
  t.thinned_ = true;
  t.load_turns_ = load_turns;
  if (planned > 0) {
    const long steps_per_state = (planned + kMaxVtkStates - 1) / kMaxVtkStates;
    t.stride_ = std::max(1L, (steps_per_state + every - 1) / every) * every;
    // Step reductions add steps (history rows) to the planned ones: past the planned length
    // the spacing doubles as for a run of unknown length.
    t.first_level_end_ = planned + 1;
  } else {
    t.stride_ = every;
    t.first_level_end_ = kStatesPerSpacing * every;
  }
  return t;
}

bool VtkThinning::due(long step) const {
  if (step <= 0) return true;
  long spacing = stride_;
  if (thinned_) {
    // Unknown length: spacing 2^j·stride for steps in [(2^j − 1)·K·stride, (2^(j+1) − 1)·K·
    // stride), about K states each (known length: the first level is the planned steps); a
    // function of the step alone (a resumed run continues the same series).
    long level_end = first_level_end_;
    while (step >= level_end && spacing < (1L << 40)) {
      spacing *= 2;
      level_end += kStatesPerSpacing * spacing;
    }
  }
  return step % spacing == 0;
}

}  // namespace chord
