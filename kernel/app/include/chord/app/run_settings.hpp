#pragma once
/// \file run_settings.hpp
/// The analysis and output parts of a run file, validated against the model.

#include <chord/core/analysis_settings.hpp>
#include <chord/core/model.hpp>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace chord {

struct OutputSettings {
  std::string directory;  ///< empty: results/<run file stem>
  int every = 1;
  std::vector<Track> track;
  bool vtk = true;        ///< ParaView files: steps.pvd (modes.pvd) and vtk/*.vtu
  int vtk_every = 0;      ///< write every n-th converged step to VTK; 0: as `every`
  int vtk_segments = 8;   ///< polyline segments per element drawn along its deflected shape
  bool plots = true;      ///< plots at the end of the run (plots.hpp)
  bool plot_svg = true;   ///< output.plot_formats: SVG, written by chord
  bool plot_png = false;  ///< PNG, drawn by gnuplot when installed
  bool report = true;     ///< report.md at the end of the run
};

/// Size limits, checked when the run file is read (docs/robustness.md): a run file asking for
/// more is refused with exit 2 before anything is allocated or a step taken.
inline constexpr long max_steps = 10'000'000;   ///< steps of one phase or stage; output every
inline constexpr long max_iterations = 10'000;  ///< iterations, reformations per step
inline constexpr long max_modes = 10'000;       ///< eigen modes

/// A run file's analysis and output settings.
struct RunSettings : AnalysisSettings {
  std::string title;
  OutputSettings output;
};

/// Validate the `analysis:` and `output:` parts of a run file against the model (and the
/// registry, for the integrator).
RunSettings read_run_settings(const Value& root, const Model& model, const Registry& registry);

/// The kernel's own schemas for run-file blocks (for `chord describe` and the reference).
const ParamSchema& phase_schema();
const ParamSchema& solution_schema();
const ParamSchema& output_schema();
const ParamSchema& stage_schema();
const ParamSchema& curve_schema();

}  // namespace chord
