#pragma once
/// \file eigen_output.hpp
/// Eigenvalue analysis as a run: the modes (chord/core/eigen_analysis.hpp) written to
/// modes.csv (mode, omega, frequency, period), mode_shapes.csv and, with VTK on, modes.pvd.

#include <chord/app/results.hpp>
#include <chord/app/run_settings.hpp>
#include <chord/core/analysis_observer.hpp>
#include <chord/core/model.hpp>

namespace chord {

/// The "no mass" message names the registered elements that declare they carry mass.
void run_eigen_analysis(Model& model, const RunSettings& settings, const Registry& registry,
                        ResultsWriter& results, AnalysisObserver& observer, RunSummary& summary);

}  // namespace chord
