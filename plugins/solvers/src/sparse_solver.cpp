/// \file sparse_solver.cpp
/// Assembly of K_ff and K_fc from the element matrices, and the two factorizations of
/// sparse_solver.hpp.

#include <chord_solvers/sparse_solver.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace chord::solvers {

namespace {
using Index = Eigen::Index;
using Triplet = Eigen::Triplet<double, int>;

/// Position of (row, col) in a compressed column-major matrix (the entry must exist).
int position_in(const Eigen::SparseMatrix<double, Eigen::ColMajor, int>& a, int row, int col) {
  const int* inner = a.innerIndexPtr();
  const int* begin = inner + a.outerIndexPtr()[col];
  const int* end = inner + a.outerIndexPtr()[col + 1];
  return static_cast<int>(std::lower_bound(begin, end, row) - inner);
}
}  // namespace

void SparseSolver::set_topology(SolverTopology topology) {
  if (topology.dofs_per_node < 1)
    throw std::invalid_argument("sparse solver: dofs_per_node must be positive");
  if (topology.num_nodes < 0) throw std::invalid_argument("sparse solver: negative num_nodes");
  const std::size_t num_elements = topology.element_nodes.size();
  if (topology.order.size() != num_elements)
    throw std::invalid_argument("sparse solver: the assembly order lists " +
                                std::to_string(topology.order.size()) + " elements, there are " +
                                std::to_string(num_elements));
  std::vector<bool> listed(num_elements, false);
  for (const std::size_t e : topology.order) {
    if (e >= num_elements || listed[e])
      throw std::invalid_argument("sparse solver: the assembly order is not a permutation");
    listed[e] = true;
  }
  for (std::size_t e = 0; e < num_elements; ++e)
    for (const int v : topology.element_nodes[e])
      if (v < 0 || v >= topology.num_nodes)
        throw std::invalid_argument("sparse solver: element " + std::to_string(e) +
                                    " refers to node " + std::to_string(v));
  topology_ = std::move(topology);
  pattern_ready_ = false;
  factorized_ = false;
  statistics_ = SolverStatistics{};
}

void SparseSolver::build_pattern(const std::vector<bool>& fixed) {
  const int d = topology_.dofs_per_node;
  const std::size_t n = static_cast<std::size_t>(topology_.num_nodes) * static_cast<std::size_t>(d);
  in_system_.assign(n, 0);
  for (const auto& nodes : topology_.element_nodes)
    for (const int v : nodes)
      for (int j = 0; j < d; ++j) in_system_[static_cast<std::size_t>(v * d + j)] = 1;
  equation_.assign(n, -1);
  freedom_of_.clear();
  fixed_of_.clear();
  std::vector<int> fixed_column(n, -1);
  for (std::size_t g = 0; g < n; ++g) {
    if (!in_system_[g]) continue;
    if (fixed[g]) {
      fixed_column[g] = static_cast<int>(fixed_of_.size());
      fixed_of_.push_back(static_cast<int>(g));
    } else {
      equation_[g] = static_cast<int>(freedom_of_.size());
      freedom_of_.push_back(static_cast<int>(g));
    }
  }
  const int nf = static_cast<int>(freedom_of_.size());
  const int nc = static_cast<int>(fixed_of_.size());
  std::vector<Triplet> k, c;
  std::vector<int> local;
  for (const auto& nodes : topology_.element_nodes) {
    local.clear();
    for (const int v : nodes)
      for (int j = 0; j < d; ++j) local.push_back(v * d + j);
    for (const int gj : local)
      for (const int gi : local) {
        const int row = equation_[static_cast<std::size_t>(gi)];
        if (row < 0) continue;
        const int col = equation_[static_cast<std::size_t>(gj)];
        if (col >= 0)
          k.emplace_back(row, col, 1.0);
        else
          c.emplace_back(row, fixed_column[static_cast<std::size_t>(gj)], 1.0);
      }
  }
  K_.resize(nf, nf);
  K_.setFromTriplets(k.begin(), k.end());
  K_.makeCompressed();
  C_.resize(nf, nc);
  C_.setFromTriplets(c.begin(), c.end());
  C_.makeCompressed();
  position_.resize(topology_.element_nodes.size());
  for (std::size_t e = 0; e < topology_.element_nodes.size(); ++e) {
    local.clear();
    for (const int v : topology_.element_nodes[e])
      for (int j = 0; j < d; ++j) local.push_back(v * d + j);
    std::vector<int>& pos = position_[e];
    pos.assign(local.size() * local.size(), -1);
    std::size_t at = 0;
    for (const int gj : local)
      for (const int gi : local) {
        const int row = equation_[static_cast<std::size_t>(gi)];
        const int col = equation_[static_cast<std::size_t>(gj)];
        if (row >= 0 && col >= 0)
          pos[at] = position_in(K_, row, col);
        else if (row >= 0)
          pos[at] = -2 - position_in(C_, row, fixed_column[static_cast<std::size_t>(gj)]);
        ++at;
      }
  }
  fixed_ = fixed;
  pattern_ready_ = true;
  ldlt_analyzed_ = lu_analyzed_ = false;
#ifdef CHORD_HAVE_CHOLMOD
  supernodal_analyzed_ = false;
#endif
}

bool SparseSolver::has_supernodal() {
#ifdef CHORD_HAVE_CHOLMOD
  return true;
#else
  return false;
#endif
}

#ifdef CHORD_HAVE_CHOLMOD
SparseSolver::Supernodal::Supernodal() {
  cholmod().print = 0;  // "not positive definite" is an answer here, not a warning
}

double SparseSolver::Supernodal::smallest_pivot(int& equation) const {
  // The factor's diagonal blocks (as Eigen's logDeterminant reads them): L_kk of pivot k,
  // whose equation is Perm[k].
  const cholmod_factor& f = *m_cholmodFactor;
  const double* x = static_cast<const double*>(f.x);
  const int* super = static_cast<const int*>(f.super);
  const int* pi = static_cast<const int*>(f.pi);
  const int* px = static_cast<const int*>(f.px);
  const int* perm = static_cast<const int*>(f.Perm);
  double smallest = std::numeric_limits<double>::infinity();
  equation = -1;
  for (std::size_t k = 0; k < f.nsuper; ++k) {
    const int columns = super[k + 1] - super[k], rows = pi[k + 1] - pi[k];
    for (int j = 0; j < columns; ++j) {
      const double l = x[px[k] + j * (rows + 1)];
      if (l * l < smallest) {
        smallest = l * l;
        equation = perm ? perm[super[k] + j] : super[k] + j;
      }
    }
  }
  return smallest;
}

bool SparseSolver::factorize_supernodal(double tolerance) {
  if (!supernodal_analyzed_) {
    supernodal_.analyzePattern(K_);
    supernodal_analyzed_ = true;
  }
  supernodal_.factorize(K_);
  if (supernodal_.info() != Eigen::Success) return false;
  int equation = -1;
  const double pivot = supernodal_.smallest_pivot(equation);
  if (!(pivot > tolerance) && equation >= 0) singular(equation, pivot);
  return true;
}
#endif

void SparseSolver::singular(int equation, double pivot) const {
  const int g = freedom_of_[static_cast<std::size_t>(equation)];
  throw SingularPivot(g / topology_.dofs_per_node, g % topology_.dofs_per_node, pivot);
}

int SparseSolver::inertia(
    const Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>>& f,
    double tolerance) const {
  // P K Pᵀ = L D Lᵀ: D's k-th entry belongs to equation Pinv(k).
  const Eigen::VectorXd D = f.vectorD();
  int negative = 0;
  for (Index k = 0; k < D.size(); ++k) {
    if (!(std::abs(D[k]) > tolerance)) singular(f.permutationPinv().indices()[k], D[k]);
    if (D[k] < 0.0) ++negative;
  }
  return negative;
}

void SparseSolver::factorize(const ElementMatrix& element_matrix, const std::vector<bool>& fixed) {
  factorized_ = false;
  const int d = topology_.dofs_per_node;
  const std::size_t n = static_cast<std::size_t>(topology_.num_nodes) * static_cast<std::size_t>(d);
  if (fixed.size() != n)
    throw std::invalid_argument("sparse solver: `fixed` has " + std::to_string(fixed.size()) +
                                " entries, the system " + std::to_string(n) + " freedoms");
  if (!pattern_ready_ || fixed != fixed_) build_pattern(fixed);
  statistics_ = SolverStatistics{};

  std::fill(K_.valuePtr(), K_.valuePtr() + K_.nonZeros(), 0.0);
  std::fill(C_.valuePtr(), C_.valuePtr() + C_.nonZeros(), 0.0);
  double largest_diagonal = 0.0, largest = 0.0, asymmetry = 0.0;
  for (const std::size_t e : topology_.order) {
    const Eigen::MatrixXd& k = element_matrix(e);
    const Index m = static_cast<Index>(topology_.element_nodes[e].size()) * d;
    if (k.rows() != m || k.cols() != m)
      throw std::invalid_argument("sparse solver: element " + std::to_string(e) + " matrix is " +
                                  std::to_string(k.rows()) + " x " + std::to_string(k.cols()) +
                                  ", expected " + std::to_string(m) + " x " + std::to_string(m));
    const std::vector<int>& pos = position_[e];
    const double* value = k.data();
    for (std::size_t at = 0; at < pos.size(); ++at) {
      if (pos[at] >= 0)
        K_.valuePtr()[pos[at]] += value[at];
      else if (pos[at] <= -2)
        C_.valuePtr()[-2 - pos[at]] += value[at];
    }
    for (Index i = 0; i < m; ++i) {
      if (pos[static_cast<std::size_t>(i * m + i)] >= 0)
        largest_diagonal = std::max(largest_diagonal, std::abs(k(i, i)));
      for (Index j = 0; j < i; ++j) {
        largest = std::max({largest, std::abs(k(i, j)), std::abs(k(j, i))});
        asymmetry = std::max(asymmetry, std::abs(k(i, j) - k(j, i)));
      }
    }
  }
  largest = std::max(largest, largest_diagonal);
  const double tolerance = 1e-13 * largest_diagonal;
  const bool symmetric = asymmetry <= 1e-14 * largest;
  used_lu_ = method_ == Method::lu || !symmetric;
  used_supernodal_ = false;
  if (K_.rows() > 0) {
#ifdef CHORD_HAVE_CHOLMOD
    if (!used_lu_ && method_ == Method::supernodal)
      used_supernodal_ = factorize_supernodal(tolerance);
#endif
    if (used_supernodal_) {
      statistics_.negative_pivots = 0;  // positive definite
    } else if (!used_lu_) {
      if (!ldlt_analyzed_) {
        ldlt_.analyzePattern(K_);
        ldlt_analyzed_ = true;
      }
      ldlt_.factorize(K_);
      statistics_.negative_pivots = inertia(ldlt_, tolerance);
    } else {
      // Stability count and zero pivots from the symmetric part (see the header).
      S_ = SparseMatrix(K_.transpose());
      S_ = 0.5 * (S_ + K_);
      symmetric_part_.compute(S_);
      statistics_.negative_pivots = inertia(symmetric_part_, tolerance);
      if (!lu_analyzed_) {
        lu_.analyzePattern(K_);
        lu_analyzed_ = true;
      }
      lu_.factorize(K_);
      if (lu_.info() != Eigen::Success) {
        // Singular although x·Kx is not: name the freedom of the smallest pivot of D.
        const Eigen::VectorXd D = symmetric_part_.vectorD();
        Index k = 0;
        D.cwiseAbs().minCoeff(&k);
        singular(symmetric_part_.permutationPinv().indices()[k], 0.0);
      }
      // The parity of the count is the sign of det K_ff (the sign rule of 7.5.1.9 uses
      // it): keep it exact, from the LU, where the symmetric part's inertia differs.
      if ((statistics_.negative_pivots % 2 == 1) != (lu_.signDeterminant() < 0.0))
        statistics_.negative_pivots += 1;
    }
  }
  factorized_ = true;
}

void SparseSolver::solve(Eigen::Ref<Eigen::MatrixXd> rhs) const {
  if (!factorized_) throw std::logic_error("sparse solver: solve() before factorize()");
  const Index n = static_cast<Index>(topology_.num_nodes) * topology_.dofs_per_node;
  if (rhs.rows() != n)
    throw std::invalid_argument("sparse solver: right-hand side has " + std::to_string(rhs.rows()) +
                                " rows, the system " + std::to_string(n) + " freedoms");
  const Index k = rhs.cols();
  const Index nf = K_.rows(), nc = C_.cols();
  if (k == 0) return;
  // b_f = f_f - K_fc u_c, then K_ff u_f = b_f.
  b_.resize(nf, k);
  for (Index i = 0; i < nf; ++i) b_.row(i) = rhs.row(freedom_of_[static_cast<std::size_t>(i)]);
  if (nc > 0) {
    x_.resize(nc, k);
    for (Index i = 0; i < nc; ++i) x_.row(i) = rhs.row(fixed_of_[static_cast<std::size_t>(i)]);
    b_.noalias() -= C_ * x_;
  }
  if (nf > 0) {
    if (used_lu_)
      x_ = lu_.solve(b_);
    else if (!used_supernodal_)
      x_ = ldlt_.solve(b_);
#ifdef CHORD_HAVE_CHOLMOD
    else
      x_ = supernodal_.solve(b_);
#endif
    for (Index i = 0; i < nf; ++i) rhs.row(freedom_of_[static_cast<std::size_t>(i)]) = x_.row(i);
  }
  // Freedoms outside the system (nodes without elements): prescribed value or zero.
  for (Index g = 0; g < n; ++g)
    if (!in_system_[static_cast<std::size_t>(g)] && !fixed_[static_cast<std::size_t>(g)])
      rhs.row(g).setZero();
}

}  // namespace chord::solvers
