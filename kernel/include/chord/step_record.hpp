#pragma once
/// \file step_record.hpp
/// What the analysis drivers (static_analysis.cpp, time_history.cpp) write for each
/// converged step: the progress log's numbers, the history row with the tracked quantities,
/// and the drawn state.

#include <chord/equilibrium.hpp>
#include <chord/model.hpp>
#include <chord/results.hpp>
#include <chord/run_settings.hpp>
#include <chord/vtk_output.hpp>
#include <string>

namespace chord {

/// A number as the progress log prints it: `precision` significant digits.
std::string log_number(double x, int precision = 6);

/// The history row of a converged step (every output.every-th step, with the tracked
/// quantities at the committed state) and its drawn state (ParaView files).
void write_converged_step(ResultsWriter& results, const OutputSettings& output,
                          const Equilibrium& equilibrium, const Model& model, HistoryRow& row,
                          const DrawnState& drawn);

}  // namespace chord
