#pragma once
/// \file sparse_solver.hpp
/// A sparse direct solver for large models (issue 12): the free-free tangent K_ff is
/// assembled in compressed columns once the pattern is known (set_topology and the
/// supports), the fill-reducing ordering and symbolic analysis are reused by every later
/// factorization. Symmetric tangents: LDLᵀ with the AMD ordering (Eigen's SimplicialLDLT),
/// whose D gives the inertia exactly (Sylvester). Unsymmetric tangents (the plastic hinge's
/// consistent tangent): LU with partial pivoting and the COLAMD ordering (Eigen's SparseLU),
/// and the stability count from the LDLᵀ of the symmetric part ½(K_ff + K_ffᵀ) — the sign of
/// x·K_ff·x, equal to K_ff's for a nearly symmetric tangent), raised by one where its
/// parity disagrees with the sign of det K_ff from the LU (so the parity is always exact).
///
/// Supports (thesis 7.4): the equations are the free freedoms only; a fixed freedom's value
/// comes from the right-hand side and its column moves to the right-hand side through
/// K_fc — the same solution as row replacement. A pivot of D with |d| <= 1e-13 x the largest
/// free diagonal term of the element matrices is zero: SingularPivot names its node and
/// freedom (a mechanism).
///
/// Supernodal (method `supernodal`, built with CHOLMOD from SuiteSparse): a symmetric tangent
/// is factorized by CHOLMOD's supernodal LLᵀ (dense blocks through BLAS, the fastest for wide
/// fronts); success proves it positive definite (no negative pivots), and its smallest pivot
/// is checked as D's. Where it is not positive definite (past a limit point) that tangent
/// falls back to the LDLᵀ above, for the solution and the exact inertia.

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>
#include <chord/linear_solver.hpp>
#include <vector>
#ifdef CHORD_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

namespace chord::solvers {

class SparseSolver final : public LinearSolver {
 public:
  enum class Method { automatic, lu, supernodal };
  /// Whether this build has the supernodal method (CHOLMOD).
  static bool has_supernodal();
  explicit SparseSolver(Method method) : method_(method) {}

  void set_topology(SolverTopology topology) override;
  void factorize(const ElementMatrix& element_matrix, const std::vector<bool>& fixed) override;
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs) const override;
  bool factorized() const override { return factorized_; }
  const SolverStatistics& statistics() const override { return statistics_; }

  /// Of the last factorization: LU (true) or LDLᵀ (false); nonzeros of K_ff.
  bool used_lu() const { return used_lu_; }
  /// Of the last factorization: CHOLMOD's supernodal LLᵀ.
  bool used_supernodal() const { return used_supernodal_; }
  Eigen::Index nonzeros() const { return K_.nonZeros(); }

 private:
  using SparseMatrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
  void build_pattern(const std::vector<bool>& fixed);
  /// Count D's negative entries; throw SingularPivot at a zero one.
  int inertia(const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>& f,
              double tolerance) const;
  [[noreturn]] void singular(int equation, double pivot) const;

  Method method_;
  SolverTopology topology_;
  std::vector<bool> fixed_;  // supports the pattern was built for
  bool pattern_ready_ = false;
  std::vector<int> equation_;    // global freedom -> free equation (-1: fixed or no element)
  std::vector<int> freedom_of_;  // free equation -> global freedom
  std::vector<int> fixed_of_;    // column of K_fc -> global (fixed) freedom
  std::vector<char> in_system_;  // global freedom belongs to a node with elements
  // Per element, column-major over its m x m matrix: >= 0 position in K_'s values,
  // <= -2 position -(p + 2) in C_'s values, -1 not assembled (a fixed row).
  std::vector<std::vector<int>> position_;
  SparseMatrix K_;  // free x free
  SparseMatrix C_;  // free x fixed: K_fc
  SparseMatrix S_;  // ½(K + Kᵀ), unsymmetric tangents only
  Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_, symmetric_part_;
  Eigen::SparseLU<SparseMatrix, Eigen::COLAMDOrdering<int>> lu_;
  bool ldlt_analyzed_ = false, lu_analyzed_ = false, used_lu_ = false;
  bool used_supernodal_ = false;
#ifdef CHORD_HAVE_CHOLMOD
  /// CHOLMOD's supernodal LLᵀ with access to its factor's pivots.
  class Supernodal : public Eigen::CholmodSupernodalLLT<SparseMatrix, Eigen::Lower> {
   public:
    Supernodal();
    /// The smallest pivot L_kk² and the equation it belongs to.
    double smallest_pivot(int& equation) const;
  };
  Supernodal supernodal_;
  bool supernodal_analyzed_ = false;
  /// Try the supernodal LLᵀ; false when K_ff is not positive definite.
  bool factorize_supernodal(double tolerance);
#endif
  mutable Eigen::MatrixXd b_, x_;
  SolverStatistics statistics_;
  bool factorized_ = false;
};

}  // namespace chord::solvers
