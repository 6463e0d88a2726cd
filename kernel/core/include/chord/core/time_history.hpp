#pragma once
/// \file time_history.hpp
/// Time-history analysis (thesis 7.2): loads vary with time through curves; stages give the
/// end times and numbers of steps. Static (`time_history`: no inertia, stops at a limit
/// point) or dynamic (`dynamic`: a time integrator plugin, mass and damping elements,
/// support accelerations). Step reduction acts as automatic time stepping.

#include <chord/core/analysis_observer.hpp>
#include <chord/core/analysis_settings.hpp>
#include <chord/core/model.hpp>
#include <chord/core/run_record.hpp>

namespace chord {

void run_time_history(Model& model, const AnalysisSettings& settings, AnalysisObserver& observer,
                      RunSummary& summary);

}  // namespace chord
