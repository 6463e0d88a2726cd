/// \file solvers_plugin.cpp
/// Registers the sparse linear solvers (`solver: {type: ...}` in a run file's analysis):
/// Eigen's sparse direct solvers and CHOLMOD. The default, `frontal`, is the core's own
/// (kernel/core/src/core_solvers.cpp).

#include <chord/plugin.hpp>

#include "sparse_solver.hpp"

namespace chord::solvers {
namespace {

ParamSchema sparse_schema() {
  ParamSchema s;
  s.optional("method", ParamType::string, "auto",
             "auto: LDLᵀ (AMD ordering) for a symmetric tangent, LU (COLAMD ordering, partial "
             "pivoting) for an unsymmetric one; lu: always LU")
      .allowed({"auto", "lu"});
  return s;
}

void register_solvers(Registry& registry) {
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
