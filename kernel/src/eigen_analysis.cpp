#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cerrno>
#include <chord/assembler.hpp>
#include <chord/eigen_analysis.hpp>
#include <chord/equilibrium.hpp>
#include <chord/initial_loads.hpp>
#include <chord/output_file.hpp>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <numbers>

namespace chord {
namespace {

/// Dense matrix over the free freedoms from the assembler's element tangents.
Matrix assemble_free(const Assembler& assembler, const std::vector<int>& free_index, int n_free) {
  Matrix K = Matrix::Zero(n_free, n_free);
  for (std::size_t e = 0; e < assembler.element_nodes().size(); ++e) {
    const auto& dofs = assembler.element_freedoms(e);
    const Matrix& k = assembler.tangent(e);
    for (std::size_t i = 0; i < dofs.size(); ++i) {
      const int fi = free_index[static_cast<std::size_t>(dofs[i])];
      if (fi < 0) continue;
      for (std::size_t j = 0; j < dofs.size(); ++j) {
        const int fj = free_index[static_cast<std::size_t>(dofs[j])];
        if (fj >= 0) K(fi, fj) += k(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j));
      }
    }
  }
  return K;
}

}  // namespace

void run_eigen_analysis(Model& model, const RunSettings& settings, ResultsWriter& results,
                        RunSummary& summary) {
  Equilibrium equilibrium(model, settings.solution, plan_assembly_order(model, results, summary));
  if (!apply_initial_loads(equilibrium, model, settings.solution, results, summary)) {
    summary.status = "stopped";
    return;
  }
  // Free freedoms of nodes that carry freedoms.
  const int n = model.num_freedoms();
  std::vector<int> free_index(static_cast<std::size_t>(n), -1);
  std::vector<int> free_freedoms;
  for (int g = 0; g < n; ++g)
    if (!model.restrained()[static_cast<std::size_t>(g)] &&
        model.node(g / model.freedoms_per_node()).has_freedoms) {
      free_index[static_cast<std::size_t>(g)] = static_cast<int>(free_freedoms.size());
      free_freedoms.push_back(g);
    }
  const int m = static_cast<int>(free_freedoms.size());
  const Vector& U = equilibrium.displacements();
  Assembler assembler(model);
  ForceFamilies forces;
  assembler.evaluate(U, U, nullptr, true, forces);
  const Matrix K = assemble_free(assembler, free_index, m);
  const Vector zero = Vector::Zero(n);
  GlobalKinematics at_rest{&zero, &zero, EffectiveFactors{0.0, 0.0, 1.0}};
  assembler.evaluate(U, U, &at_rest, true, forces);
  const Matrix M = assemble_free(assembler, free_index, m);
  assembler.revert();

  // K = L·Lᵀ; the symmetric problem L⁻¹·M·L⁻ᵀ·ψ = (1/ω²)·ψ tolerates massless freedoms.
  const Eigen::LLT<Matrix> llt(K);
  if (llt.info() != Eigen::Success) {
    summary.status = "stopped";
    summary.message = "the tangent stiffness is not positive definite (a mechanism or an unstable "
                      "state): no vibration modes";
    results.log(summary.message);
    return;
  }
  Matrix S = llt.matrixL().solve(M);
  S = llt.matrixL().solve(S.transpose()).transpose();
  const Eigen::SelfAdjointEigenSolver<Matrix> eig(0.5 * (S + S.transpose()));
  const Vector mu = eig.eigenvalues();  // ascending: the largest 1/ω² last
  const double mu_max = mu.size() ? mu.maxCoeff() : 0.0;
  std::ofstream modes(results.directory() / "modes.csv");
  std::ofstream shapes(results.directory() / "mode_shapes.csv");
  modes << "mode,omega,frequency,period\n";
  shapes << "mode,node,dof,value\n";
  // Mode shapes for ParaView: modes.pvd, the mode number as the time value.
  std::unique_ptr<VtkSeries> vtk;
  if (results.vtk_enabled())
    vtk = std::make_unique<VtkSeries>(results.directory() / "vtk", "mode",
                                      results.directory() / "modes.pvd", results.vtk_segments());
  int found = 0;
  for (Eigen::Index k = mu.size() - 1; k >= 0 && found < settings.modes; --k) {
    if (!(mu[k] > 1e-12 * mu_max) || mu_max <= 0.0) break;  // massless freedoms: ω = ∞
    ++found;
    const double omega = 1.0 / std::sqrt(mu[k]);
    const double frequency = omega / (2.0 * std::numbers::pi);
    modes << found << ',' << std::setprecision(12) << omega << ',' << frequency << ','
          << 1.0 / frequency << '\n';
    Vector phi = llt.matrixU().solve(eig.eigenvectors().col(k));  // φ = L⁻ᵀ·ψ
    phi /= phi.cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i) {
      const int g = free_freedoms[static_cast<std::size_t>(i)];
      shapes << found << ',' << model.node(g / model.freedoms_per_node()).id << ','
             << model.freedom_names()[static_cast<std::size_t>(g % model.freedoms_per_node())]
             << ',' << std::setprecision(10) << phi[i] << '\n';
    }
    if (vtk) {
      Vector shape = Vector::Zero(n);
      for (int i = 0; i < m; ++i) shape[free_freedoms[static_cast<std::size_t>(i)]] = phi[i];
      DrawnState state{&shape};
      state.deflected_shapes = false;  // straight lines between the nodes' modal displacements
      vtk->write(model, found, static_cast<double>(found),
                 {{"mode", static_cast<double>(found)},
                  {"omega", omega},
                  {"frequency", frequency},
                  {"period", 1.0 / frequency}},
                 state);
    }
    results.log("mode " + std::to_string(found) + ": omega " + std::to_string(omega) +
                " rad/s, period " + std::to_string(1.0 / frequency) + " s");
  }
  modes.flush();
  shapes.flush();
  if (!modes) throw OutputError(write_failure(results.directory() / "modes.csv", errno));
  if (!shapes) throw OutputError(write_failure(results.directory() / "mode_shapes.csv", errno));
  if (found == 0) {
    summary.status = "stopped";
    summary.message = "no mass: add lumped_mass or cubic_mass elements for an eigen analysis";
    results.log(summary.message);
    return;
  }
  summary.status = "completed";
  summary.message = std::to_string(found) + " modes written to modes.csv";
}

}  // namespace chord
