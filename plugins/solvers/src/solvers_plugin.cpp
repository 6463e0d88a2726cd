/// \file solvers_plugin.cpp
/// Registers the linear solvers (`solver: {type: ...}` in a run file's analysis): the
/// kernel's frontal solver (thesis 7.3.2, the default) and the sparse direct solver.

#include <chord/frontal_solver.hpp>
#include <chord/plugin.hpp>

#include <chord_solvers/sparse_solver.hpp>

namespace chord::solvers {
namespace {

ParamSchema frontal_schema() { return ParamSchema{}; }

ParamSchema sparse_schema() {
  ParamSchema s;
  s.optional("method", ParamType::string, "auto",
             "auto: LDLᵀ (AMD ordering) for a symmetric tangent, LU (COLAMD ordering, partial "
             "pivoting) for an unsymmetric one; lu: always LU")
      .allowed({"auto", "lu"});
  return s;
}

void register_solvers(Registry& registry) {
  registry.add_solver(
      "frontal",
      "frontal solver (Irons; thesis 7.3.2), the default: elements assembled in the order "
      "chosen at the start (front minimisation), each node eliminated after its last element, "
      "blocked in panels; memory grows with elements x front. Best for frames, whose fronts "
      "stay narrow",
      frontal_schema(), [](const ParamSet&) -> std::unique_ptr<LinearSolver> {
        return std::make_unique<FrontalSolver>();
      });
  if (SparseSolver::has_supernodal())
    registry.add_solver(
        "cholmod",
        "sparse direct solver with CHOLMOD (SuiteSparse): supernodal LLᵀ (dense blocks through "
        "BLAS) for symmetric positive definite tangents, the sparse solver's LDLᵀ where the "
        "tangent is indefinite (past a limit point) and its LU for unsymmetric ones; for the "
        "widest fronts",
        ParamSchema{}, [](const ParamSet&) -> std::unique_ptr<LinearSolver> {
          return std::make_unique<SparseSolver>(SparseSolver::Method::supernodal);
        });
  registry.add_solver(
      "sparse",
      "sparse direct solver (Eigen): LDLᵀ with the AMD ordering for symmetric tangents, LU with "
      "COLAMD for unsymmetric ones (the stability count then from the symmetric part); the "
      "ordering and symbolic analysis reused until the supports or the topology change. For "
      "models with wide fronts",
      sparse_schema(), [](const ParamSet& p) -> std::unique_ptr<LinearSolver> {
        return std::make_unique<SparseSolver>(p.string("method") == "lu"
                                                  ? SparseSolver::Method::lu
                                                  : SparseSolver::Method::automatic);
      });
}

}  // namespace
}  // namespace chord::solvers

CHORD_PLUGIN(chord::solvers::register_solvers)
