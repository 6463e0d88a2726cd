/// \file eigen_output.cpp
#include <cerrno>
#include <chord/app/eigen_output.hpp>
#include <chord/app/mass_check.hpp>
#include <chord/app/output_file.hpp>
#include <chord/core/eigen_analysis.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>

namespace chord {

void run_eigen_analysis(Model& model, const RunSettings& settings, const Registry& registry,
                        ResultsWriter& results, AnalysisObserver& observer, RunSummary& summary) {
  VibrationModes modes;
  if (!compute_vibration_modes(model, settings, observer, summary, modes)) return;
  const int n = model.num_freedoms();
  const auto m = static_cast<Eigen::Index>(modes.free_freedoms.size());
  std::ofstream table(results.directory() / "modes.csv");
  std::ofstream shapes(results.directory() / "mode_shapes.csv");
  table << "mode,omega,frequency,period\n";
  shapes << "mode,node,dof,value\n";
  // Mode shapes for ParaView: modes.pvd, the mode number as the time value.
  std::unique_ptr<VtkSeries> vtk;
  if (results.vtk_enabled())
    vtk = std::make_unique<VtkSeries>(results.directory() / "vtk", "mode",
                                      results.directory() / "modes.pvd", results.vtk_segments());
  for (std::size_t k = 0; k < modes.omega.size(); ++k) {
    const int number = static_cast<int>(k) + 1;
    const double omega = modes.omega[k];
    const double frequency = omega / (2.0 * std::numbers::pi);
    table << number << ',' << std::setprecision(12) << omega << ',' << frequency << ','
          << 1.0 / frequency << '\n';
    const auto phi = modes.shapes.col(static_cast<Eigen::Index>(k));
    for (Eigen::Index i = 0; i < m; ++i) {
      const int g = modes.free_freedoms[static_cast<std::size_t>(i)];
      shapes << number << ',' << model.node(g / model.freedoms_per_node()).id << ','
             << model.freedom_names()[static_cast<std::size_t>(g % model.freedoms_per_node())]
             << ',' << std::setprecision(10) << phi[i] << '\n';
    }
    if (vtk) {
      Vector shape = Vector::Zero(n);
      for (Eigen::Index i = 0; i < m; ++i)
        shape[modes.free_freedoms[static_cast<std::size_t>(i)]] = phi[i];
      DrawnState state{&shape};
      state.deflected_shapes = false;  // straight lines between the nodes' modal displacements
      vtk->write(model, number, static_cast<double>(number),
                 {{"mode", static_cast<double>(number)},
                  {"omega", omega},
                  {"frequency", frequency},
                  {"period", 1.0 / frequency}},
                 state);
    }
    results.log("mode " + std::to_string(number) + ": omega " + std::to_string(omega) +
                " rad/s, period " + std::to_string(1.0 / frequency) + " s");
  }
  table.flush();
  shapes.flush();
  if (!table) throw OutputError(write_failure(results.directory() / "modes.csv", errno));
  if (!shapes) throw OutputError(write_failure(results.directory() / "mode_shapes.csv", errno));
  if (modes.omega.empty()) {
    summary.status = "stopped";
    summary.message = "no mass: add " + mass_elements(registry) + " for an eigen analysis";
    results.log(summary.message);
    return;
  }
  summary.status = "completed";
  summary.message = std::to_string(modes.omega.size()) + " modes written to modes.csv";
}

}  // namespace chord
