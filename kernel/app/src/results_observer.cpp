/// \file results_observer.cpp
#include <chord/app/results_observer.hpp>
#include <limits>

namespace chord {
namespace {

DrawnState drawn(const StructureState& state, bool dynamic) {
  DrawnState d{&state.Uc};
  if (dynamic) {
    d.velocities = &state.Vc;
    d.accelerations = &state.Ac;
  }
  return d;
}

}  // namespace

double tracked_value(const Track& track, const Model& model, const StructureState& state) {
  switch (track.kind) {
    case Track::Kind::displacement:
      return state.Uc[track.freedom];
    case Track::Kind::reaction:
      return state.Fc[track.freedom];
    case Track::Kind::velocity:
      return state.Vc[track.freedom];
    case Track::Kind::acceleration:
      return state.Ac[track.freedom];
    case Track::Kind::element:
      for (const auto& [name, value] :
           model.elements()[static_cast<std::size_t>(track.element)].element->report())
        if (name == track.quantity) return value;
      return std::numeric_limits<double>::quiet_NaN();
  }
  return 0.0;
}

void ResultsObserver::initial_state(const HistoryRow& row, const Model& model,
                                    const StructureState& state, bool dynamic) {
  results_.write_state(row, model, drawn(state, dynamic));
}

void ResultsObserver::converged_step(HistoryRow& row, const Model& model,
                                     const StructureState& state, bool dynamic) {
  // Every output.every-th step goes to history.csv, with the tracked quantities.
  if (row.step % output_.every == 0) {
    for (const Track& t : output_.track) row.tracked.push_back(tracked_value(t, model, state));
    results_.write_step(row);
  }
  results_.write_state(row, model, drawn(state, dynamic));
}

void ResultsObserver::segment_ended(const Model& model, const StructureState& state, bool dynamic) {
  results_.end_segment(model, drawn(state, dynamic));
}

}  // namespace chord
