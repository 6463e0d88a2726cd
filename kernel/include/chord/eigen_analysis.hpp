#pragma once
/// \file eigen_analysis.hpp
/// Eigenvalue analysis (thesis 7.5.1.1): the lowest modes of K·φ = ω²·M·φ with the
/// structural tangent K and the mass M of the mass elements, at the initial state or after
/// the initial loads. Writes modes.csv (mode, omega, frequency, period) and mode_shapes.csv.

#include <chord/model.hpp>
#include <chord/results.hpp>
#include <chord/run_settings.hpp>

namespace chord {

void run_eigen_analysis(Model& model, const RunSettings& settings, ResultsWriter& results,
                        RunSummary& summary);

}  // namespace chord
