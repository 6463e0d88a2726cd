#pragma once
/// \file linear_solver.hpp
/// The linear solver of the equilibrium iterations (thesis 7.3.2): assembles the element
/// tangents, factorizes, and solves for several right-hand sides with the stored factors.
/// Restrained and prescribed freedoms are handled as row replacement (thesis 7.4): the row
/// becomes the unit row and the right-hand side carries the required value. Solvers are
/// chosen by name (`solver: {type: ...}` in the run file's analysis); the kernel names none.

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <stdexcept>
#include <vector>

namespace chord {

/// Freedom layout: global freedom number = node * dofs_per_node + local freedom.
struct SolverTopology {
  int dofs_per_node = 3;
  int num_nodes = 0;
  std::vector<std::vector<int>> element_nodes;  ///< per element, node indices
  std::vector<std::size_t> order;               ///< assembly order of the elements (frontal)
};

struct SolverStatistics {
  int max_front_nodes = 0;     ///< frontal: largest number of nodes in the front of the
                               ///< order (0 for solvers without a front)
  int max_front_freedoms = 0;  ///< frontal: max_front_nodes x dofs_per_node
  int negative_pivots = 0;     ///< among free freedoms: the number of negative eigenvalues
                               ///< of the tangent K_ff (Sylvester), for the stability checks
                               ///< (its parity is the sign of det K_ff)
};

/// Thrown when a pivot is (numerically) zero: a mechanism. Names node and local freedom.
class SingularPivot : public std::runtime_error {
 public:
  SingularPivot(int node, int freedom, double pivot);
  int node() const { return node_; }
  int freedom() const { return freedom_; }

 private:
  int node_;
  int freedom_;
};

class LinearSolver {
 public:
  /// Element matrix of element e (size: nodes of e × dofs_per_node, square).
  using ElementMatrix = std::function<const Eigen::MatrixXd&(std::size_t element)>;

  virtual ~LinearSolver() = default;

  /// Set or change the topology (after subdivision). Freedoms of nodes without elements
  /// are left out of the system: their solution is the prescribed value (or zero).
  /// `order` must be a permutation of the elements (std::invalid_argument otherwise).
  virtual void set_topology(SolverTopology topology) = 0;

  /// Assemble and factorize. `fixed[g]` marks restrained/prescribed global freedoms; its
  /// size is num_nodes x dofs_per_node. Element matrices: any symmetry or definiteness.
  /// Throws SingularPivot on a zero pivot (factorized() is then false), std::invalid_argument
  /// on wrong sizes. May be called again with new matrices/supports on the same topology.
  virtual void factorize(const ElementMatrix& element_matrix, const std::vector<bool>& fixed) = 0;

  /// Solve with the stored factors, in place: each column of `rhs` (global freedom order)
  /// holds forces at free freedoms and required displacement values at fixed ones; on
  /// return it holds the displacements. Not for concurrent calls on the same object.
  virtual void solve(Eigen::Ref<Eigen::MatrixXd> rhs) const = 0;

  virtual bool factorized() const = 0;
  /// Of the last factorize() (the front: of the last set_topology()).
  virtual const SolverStatistics& statistics() const = 0;

  /// Whether the following factorize() calls count statistics().negative_pivots (true until
  /// told otherwise). The kernel asks for the count only where it reads it (the stability
  /// sign of static analysis), so a solver may skip its cost otherwise; one that always
  /// counts ignores this. Not asked for, negative_pivots is unspecified.
  virtual void count_negative_pivots(bool wanted) { (void)wanted; }
};

}  // namespace chord
