#pragma once
/// \file time_history.hpp
/// Time-history analysis (thesis 7.2): loads vary with time through curves; stages give the
/// end times and numbers of steps. Static (`time_history`: no inertia, stops at a limit
/// point) or dynamic (`dynamic`: a time integrator plugin, mass and damping elements,
/// support accelerations). Step reduction acts as automatic time stepping.

#include <chord/checkpoint.hpp>
#include <chord/model.hpp>
#include <chord/results.hpp>
#include <chord/run_settings.hpp>

namespace chord {

void run_time_history(Model& model, const RunSettings& settings, ResultsWriter& results,
                      RunSummary& summary, Checkpoints& checkpoints);

}  // namespace chord
