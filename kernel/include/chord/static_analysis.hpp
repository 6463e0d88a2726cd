#pragma once
/// \file static_analysis.hpp
/// Static proportional loading (thesis 7.1): initial loads first, then the phases in order
/// (load, displacement, element displacement and automatic control), each step re-applied
/// in n_R sub-steps over up to three reduction levels when it fails (7.3.1.2).

#include <chord/checkpoint.hpp>
#include <chord/model.hpp>
#include <chord/results.hpp>
#include <chord/run_settings.hpp>

namespace chord {

/// Runs the analysis, writing results as it goes; fills `summary` (status, message, counts).
/// `checkpoints`: written every so many committed steps; or the state to resume from.
void run_static_analysis(Model& model, const RunSettings& settings, ResultsWriter& results,
                         RunSummary& summary, Checkpoints& checkpoints);

}  // namespace chord
