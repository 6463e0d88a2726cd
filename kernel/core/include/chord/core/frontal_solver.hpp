#pragma once
/// \file frontal_solver.hpp
/// The frontal method (Irons 1970; thesis 7.3.2): element matrices are assembled in a given
/// order into a dense front; a node's freedoms are eliminated as soon as its last element
/// has been assembled. Restrained and prescribed freedoms are handled by row replacement
/// (thesis 7.4): the row becomes the unit row and the right-hand side carries the required
/// increment. The factors are kept, so further right-hand sides (displacement control's
/// second system, modified Newton) are solved without reassembly.

#include <Eigen/Core>
#include <chord/linear_solver.hpp>
#include <cstddef>
#include <vector>

namespace chord {

using FrontalTopology = SolverTopology;
using FrontalStatistics = SolverStatistics;

/// The built-in solver (registered as `frontal` by the solvers plugin). Negative pivots:
/// exact for a symmetric free-free tangent (the inertia of each node's pivot block, summed);
/// for an unsymmetric one, the blocks' eigenvalues with negative real part. A zero pivot is
/// |pivot| <= 1e-13 x the largest free diagonal term of the element matrices assembled so far.
class FrontalSolver final : public LinearSolver {
 public:
  /// Set or change the topology (after subdivision). Freedoms of nodes without elements
  /// are left out of the system: their solution is the prescribed value (or zero).
  /// `order` must be a permutation of the elements (std::invalid_argument otherwise).
  void set_topology(FrontalTopology topology) override;
  const FrontalTopology& topology() const { return topology_; }

  /// Assemble and reduce. `fixed[g]` marks restrained/prescribed global freedoms
  /// (row replacement); its size is num_nodes x dofs_per_node. Element matrices must be
  /// square of size (nodes of e) x dofs_per_node, any symmetry or definiteness. Throws
  /// SingularPivot on a zero pivot (factorized() is then false), std::invalid_argument on
  /// wrong sizes. May be called again with new matrices/supports on the same topology.
  void factorize(const ElementMatrix& element_matrix, const std::vector<bool>& fixed) override;

  /// Solve with the stored factors, in place: each column of `rhs` (global freedom order)
  /// holds forces at free freedoms and required displacement values at fixed ones;
  /// on return it holds the displacements. Uses workspaces of the solver: not for
  /// concurrent calls on the same object.
  void solve(Eigen::Ref<Eigen::MatrixXd> rhs) const override;

  bool factorized() const override { return factorized_; }
  const FrontalStatistics& statistics() const override { return statistics_; }
  /// Not wanted: the pivot blocks' inertia is not computed (negative_pivots stays 0).
  void count_negative_pivots(bool wanted) override { count_negative_pivots_ = wanted; }

 private:
  struct EliminatedBlock;  // one node's pivot block with its rows/columns over the front
  /// solve() of K (1 or 2) right-hand sides b[0..K) in place (y: K x d doubles of
  /// workspace), of several.
  template <int D, int K>
  void solve_columns(double* const* b, double* y) const;
  void solve_many(Eigen::Ref<Eigen::MatrixXd> rhs, Eigen::MatrixXd& pivot_rows,
                  Eigen::MatrixXd& front_rows) const;
  FrontalTopology topology_;
  std::vector<EliminatedBlock> blocks_;
  std::vector<bool> fixed_;
  std::vector<char> fixed_mask_;  // fixed_ a byte a freedom, for the inner loops
  FrontalStatistics statistics_;
  bool factorized_ = false;

  // Elimination schedule of the topology (set_topology): per node the positions in `order`
  // of its first and last elements (-1: no elements); per elimination, in sequence, the node
  // and the number of other nodes in the front at that moment (of the order); the steps
  // after which the nodes made ready so far are eliminated together (a panel); the widest
  // front of the order and the widest the solver holds (panels wait), in nodes; the
  // largest panel in nodes.
  std::vector<int> last_step_;
  std::vector<int> first_step_;
  std::vector<int> elimination_node_;
  std::vector<int> elimination_others_;
  std::vector<char> panel_after_;
  int front_nodes_ = 0;
  int front_nodes_bound_ = 0;
  int panel_nodes_bound_ = 0;
  // Factors of all eliminated blocks (offsets in EliminatedBlock), reused between
  // factorizations; the front itself (capacity front_nodes_bound_ x dofs_per_node) and the
  // workspaces of a panel elimination, allocated at the first factorization and reused.
  std::vector<double> factor_values_;
  std::vector<int> factor_indices_;
  Eigen::MatrixXd front_;
  Eigen::MatrixXd panel_;                 // panel x panel freedoms (block order)
  Eigen::MatrixXd panel_cols_;            // front x panel: the panel's columns
  Eigen::MatrixXd panel_rows_;            // panel x front: the panel's rows
  Eigen::MatrixXd update_left_;           // front x panel: the free columns of every pivot
  Eigen::MatrixXd update_right_;          // panel x front: the rows of W over the front
  Eigen::MatrixXd pivot_rows_;            // dofs_per_node x (front + panel): one node's W
  std::vector<int> pivot_order_;          // block order of the panel's freedoms
  std::vector<char> front_fixed_;         // per front row/column: a fixed freedom (unit row)
  std::vector<double> elimination_cols_;  // narrow fronts: one node's columns over the front
  std::vector<double> elimination_rows_;  // and its free rows
  bool symmetric_ = false;  // this factorization keeps the front by its lower triangle
  bool count_negative_pivots_ = true;
  // Narrow symmetric fronts: the front's fixed freedoms at one elimination.
  std::vector<Eigen::Index> elimination_fixed_;
  // solve()'s workspaces (so solve() on one solver object is not for concurrent use).
  mutable Eigen::MatrixXd solve_pivot_rows_;
  mutable Eigen::MatrixXd solve_front_rows_;
  std::vector<int> slot_of_;
  std::vector<int> node_at_;
  std::vector<int> ready_;
  std::vector<double> ready_scale_;
  std::vector<char> is_ready_;

 public:
  FrontalSolver();
  ~FrontalSolver() override;
  FrontalSolver(FrontalSolver&&) noexcept;
  FrontalSolver& operator=(FrontalSolver&&) noexcept;
};

}  // namespace chord
