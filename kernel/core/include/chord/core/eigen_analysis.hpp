#pragma once
/// \file eigen_analysis.hpp
/// Eigenvalue analysis (thesis 7.5.1.1): the lowest modes of K·φ = ω²·M·φ with the
/// structural tangent K and the mass M of the mass elements, at the initial state or after
/// the initial loads.

#include <chord/core/analysis_observer.hpp>
#include <chord/core/analysis_settings.hpp>
#include <chord/core/model.hpp>
#include <chord/core/run_record.hpp>
#include <vector>

namespace chord {

/// The modes found, lowest first.
struct VibrationModes {
  std::vector<double> omega;       ///< circular frequencies (rad/s)
  std::vector<int> free_freedoms;  ///< the model freedoms the shapes are given at
  Matrix shapes;                   ///< one column per mode, largest component ±1
};

/// Up to settings.modes modes (fewer when massless freedoms leave fewer finite ones). False
/// with summary.status "stopped" and summary.message when the initial loads cannot be applied
/// or the tangent is not positive definite.
bool compute_vibration_modes(Model& model, const AnalysisSettings& settings,
                             AnalysisObserver& observer, RunSummary& summary,
                             VibrationModes& modes);

}  // namespace chord
