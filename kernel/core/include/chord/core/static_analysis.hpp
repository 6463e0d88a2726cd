#pragma once
/// \file static_analysis.hpp
/// Static proportional loading (thesis 7.1): initial loads first, then the phases in order
/// (load, displacement, element displacement and automatic control), each step re-applied
/// in n_R sub-steps over up to three reduction levels when it fails (7.3.1.2).

#include <chord/core/analysis_observer.hpp>
#include <chord/core/analysis_settings.hpp>
#include <chord/core/model.hpp>
#include <chord/core/run_record.hpp>

namespace chord {

/// Runs the analysis, reporting to `observer` as it goes (and resuming from its checkpoint
/// when it has one); fills `summary` (status, message, counts).
void run_static_analysis(Model& model, const AnalysisSettings& settings, AnalysisObserver& observer,
                         RunSummary& summary);

}  // namespace chord
