#pragma once
/// \file solution_refinement.hpp
/// Extra-precise iterative refinement of the solves of the equilibrium iterations
/// (Wilkinson's refinement with residuals in double-double arithmetic, as in Demmel et al.,
/// ACM TOMS 32, 2006). The residual b − K·x is formed from the element matrices themselves,
/// in element order, in double-double; corrections come from the solver's stored factors;
/// x is carried in double-double until the corrections stop shrinking, then rounded. The
/// result is the solution of the system the elements define, rounded once, whatever solver
/// factorized it and in whatever order: the frontal and the sparse solvers give the same bits,
/// so path-dependent runs (plasticity, subdivision, automatic control) follow the same path.
/// Components below 1e-10 of a column's largest are set to zero (below the refinement's
/// resolution they would round as the factorization leaves them).

#include <Eigen/Core>
#include <chord/linear_solver.hpp>
#include <cstddef>
#include <vector>

namespace chord {

class SolutionRefinement {
 public:
  /// The system's layout (the solver's): which freedoms belong to elements.
  void set_topology(const SolverTopology& topology);

  /// Refine `x`, the solver's solution of each column of `b` (same layout as
  /// LinearSolver::solve: forces at free freedoms, required values at fixed ones), with the
  /// element matrices the solver factorized. Returns the corrections applied (0: the
  /// solver's solution was already the rounded one, or the system too ill-conditioned).
  int refine(const LinearSolver& solver, const LinearSolver::ElementMatrix& element_matrix,
             const std::vector<bool>& fixed, const Eigen::Ref<const Eigen::MatrixXd>& b,
             Eigen::Ref<Eigen::MatrixXd> x);

 private:
  /// r = b − K·(x_hi + x_lo) at free freedoms, b − x at fixed ones, in double-double, for
  /// one column (x_hi: that column of `x`, x_lo: of x_lo_).
  void residual(const LinearSolver::ElementMatrix& element_matrix, const std::vector<bool>& fixed,
                const Eigen::Ref<const Eigen::MatrixXd>& b, const Eigen::Ref<Eigen::MatrixXd>& x,
                Eigen::Index column);

  std::vector<std::vector<int>> element_freedoms_;  ///< global freedoms, element by element
  std::vector<char> in_system_;                     ///< freedom belongs to an element
  /// Work space, as many columns as the most right-hand sides so far (Newton's solves
  /// alternate between two and one: no allocation once sized).
  Eigen::MatrixXd x_lo_, r_hi_, r_lo_, correction_;
  std::vector<double> previous_;   ///< per column: the last correction's largest component
  std::vector<char> active_;       ///< per column: still refined
  std::vector<char> free_;         ///< per freedom: not fixed (a byte each, read per product)
  std::vector<double> element_x_;  ///< an element's x in double-double: hi, lo per freedom
};

}  // namespace chord
