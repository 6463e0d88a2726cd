/// \file solution_refinement.cpp
/// Double-double residuals and the refinement loop of solution_refinement.hpp.

#include <algorithm>
#include <chord/core/solution_refinement.hpp>
#include <cmath>

namespace chord {

namespace {

/// a + b = s + e exactly (Knuth's two-sum).
inline void two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

/// s + e normalized when |s| >= |e| (Dekker's fast two-sum).
inline void fast_two_sum(double a, double b, double& s, double& e) {
  s = a + b;
  e = b - (s - a);
}

/// (hi, lo) += (a_hi, a_lo), double-double accumulation.
inline void accumulate(double& hi, double& lo, double a_hi, double a_lo) {
  double s = 0.0, e = 0.0;
  two_sum(hi, a_hi, s, e);
  e += lo + a_lo;
  fast_two_sum(s, e, hi, lo);
}

/// Components below this fraction of a solution's largest are zero. The refined solution's
/// error floor is about 1e-31 of the largest component (double-double residuals, measured on
/// the dome and the frames), so a component of 1e-15 of it is only resolved to its last
/// place and would round as the factorization happens to leave it; from 1e-10 on the floor
/// is under 1e-5 of a component's last place. 1e-10 of the largest displacement or
/// rotation means nothing in a frame (0.1 nm a metre).
constexpr double kNoise = 1e-10;

template <class Matrix>
double largest(const Matrix& m, Eigen::Index column) {
  return m.rows() ? m.col(column).cwiseAbs().maxCoeff() : 0.0;
}

/// r −= K_e x_e over the free rows of one element (m x m, column-major; x_e in double-double,
/// hi and lo interleaved). Each row's products summed first (Ogita, Rump and Oishi's Dot2:
/// products exact by fma, their sum by two-sum with the errors carried, as accurate as in
/// twice the working precision), then accumulated once into r in double-double.
/// Compiled twice, with and without the FMA instruction, chosen when the library loads: the
/// same exact products either way (std::fma is exact), the FMA one without a call.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("fma", "default")))
#endif
void subtract_rows(const double* values, Eigen::Index m, const double* xe, const int* freedoms,
                   const char* free, double* r_hi, double* r_lo) {
  for (Eigen::Index i = 0; i < m; ++i) {
    const int gi = freedoms[i];
    if (!free[gi]) continue;
    double sum = 0.0, carry = 0.0;
    for (Eigen::Index j = 0; j < m; ++j) {
      const double a = values[j * m + i];
      const double p = a * xe[2 * j];
      const double p_lo = std::fma(a, xe[2 * j], -p) + a * xe[2 * j + 1];
      double s = 0.0, err = 0.0;
      two_sum(sum, p, s, err);
      sum = s;
      carry += err + p_lo;
    }
    accumulate(r_hi[gi], r_lo[gi], -sum, -carry);
  }
}

}  // namespace

void SolutionRefinement::set_topology(const SolverTopology& topology) {
  const int d = topology.dofs_per_node;
  in_system_.assign(static_cast<std::size_t>(topology.num_nodes) * static_cast<std::size_t>(d), 0);
  element_freedoms_.resize(topology.element_nodes.size());
  for (std::size_t e = 0; e < topology.element_nodes.size(); ++e) {
    std::vector<int>& freedoms = element_freedoms_[e];
    freedoms.clear();
    for (const int v : topology.element_nodes[e])
      for (int j = 0; j < d; ++j) {
        freedoms.push_back(v * d + j);
        in_system_[static_cast<std::size_t>(v * d + j)] = 1;
      }
  }
}

void SolutionRefinement::residual(const LinearSolver::ElementMatrix& element_matrix,
                                  const std::vector<bool>& fixed,
                                  const Eigen::Ref<const Eigen::MatrixXd>& b,
                                  const Eigen::Ref<Eigen::MatrixXd>& x, Eigen::Index c) {
  const Eigen::Index n = b.rows();
  double* r_hi = r_hi_.col(c).data();
  double* r_lo = r_lo_.col(c).data();
  const double* x_hi = x.col(c).data();
  const double* x_lo = x_lo_.col(c).data();
  for (Eigen::Index g = 0; g < n; ++g) {
    const std::size_t gs = static_cast<std::size_t>(g);
    r_hi[g] = r_lo[g] = 0.0;
    if (!in_system_[gs]) continue;
    if (fixed[gs]) {  // the unit row: b − x
      accumulate(r_hi[g], r_lo[g], b(g, c), 0.0);
      accumulate(r_hi[g], r_lo[g], -x_hi[g], -x_lo[g]);
    } else {
      r_hi[g] = b(g, c);
    }
  }
  // − K·x, element by element in element order (eq. 7.3: K is the sum of the element
  // tangents), row by row (subtract_rows).
  for (std::size_t e = 0; e < element_freedoms_.size(); ++e) {
    const std::vector<int>& freedoms = element_freedoms_[e];
    const Eigen::MatrixXd& k = element_matrix(e);
    const Eigen::Index m = static_cast<Eigen::Index>(freedoms.size());
    if (element_x_.size() < static_cast<std::size_t>(2 * m))
      element_x_.resize(static_cast<std::size_t>(2 * m));
    double* xe = element_x_.data();
    bool any = false;
    for (Eigen::Index j = 0; j < m; ++j) {
      const int gj = freedoms[static_cast<std::size_t>(j)];
      xe[2 * j] = x_hi[gj];
      xe[2 * j + 1] = x_lo[gj];
      any = any || x_hi[gj] != 0.0 || x_lo[gj] != 0.0;
    }
    if (!any) continue;
    subtract_rows(k.data(), m, xe, freedoms.data(), free_.data(), r_hi, r_lo);
  }
}

int SolutionRefinement::refine(const LinearSolver& solver,
                               const LinearSolver::ElementMatrix& element_matrix,
                               const std::vector<bool>& fixed,
                               const Eigen::Ref<const Eigen::MatrixXd>& b,
                               Eigen::Ref<Eigen::MatrixXd> x) {
  const Eigen::Index n = b.rows(), columns = b.cols();
  if (n == 0 || columns == 0) return 0;
  const auto ensure = [n, columns](Eigen::MatrixXd& m) {
    if (m.rows() != n || m.cols() < columns) m.resize(n, columns);
  };
  ensure(x_lo_);
  x_lo_.leftCols(columns).setZero();
  free_.resize(static_cast<std::size_t>(n));
  for (std::size_t g = 0; g < static_cast<std::size_t>(n); ++g) free_[g] = fixed[g] ? 0 : 1;
  ensure(r_hi_);
  ensure(r_lo_);
  ensure(correction_);
  // A correction is applied only while the corrections shrink (by half or better): the first
  // is measured against the solution itself. Where they stop shrinking the residual has
  // reached double-double round-off, or the system is too ill-conditioned to refine.
  previous_.resize(static_cast<std::size_t>(columns));
  active_.assign(static_cast<std::size_t>(columns), 1);
  for (Eigen::Index c = 0; c < columns; ++c) previous_[static_cast<std::size_t>(c)] = largest(x, c);
  constexpr int kMaxCorrections = 8;
  int applied = 0;
  for (int round = 0; round < kMaxCorrections; ++round) {
    bool any = false;
    for (Eigen::Index c = 0; c < columns; ++c) {
      if (!active_[static_cast<std::size_t>(c)]) {
        correction_.col(c).setZero();
        continue;
      }
      residual(element_matrix, fixed, b, x, c);
      correction_.col(c) = r_hi_.col(c);
      if (largest(correction_, c) == 0.0)
        active_[static_cast<std::size_t>(c)] = 0;
      else
        any = true;
    }
    if (!any) break;
    solver.solve(correction_.leftCols(columns));
    any = false;
    for (Eigen::Index c = 0; c < columns; ++c) {
      const std::size_t cs = static_cast<std::size_t>(c);
      if (!active_[cs]) continue;
      const double size = largest(correction_, c);
      if (!(size < 0.5 * previous_[cs])) {
        active_[cs] = 0;
        continue;
      }
      double* x_hi = x.col(c).data();
      double* x_lo = x_lo_.col(c).data();
      for (Eigen::Index g = 0; g < n; ++g) accumulate(x_hi[g], x_lo[g], correction_(g, c), 0.0);
      ++applied;
      // The corrections contract by about size/previous a round (cond(K)·eps): when the next
      // one is predicted below 1e-33 of the largest component, below what double-double
      // residuals resolve (~1e-32 of it), there is nothing left to gain.
      const double predicted = size * (size / previous_[cs]);
      previous_[cs] = size;
      if (predicted <= 1e-33 * largest(x, c))
        active_[cs] = 0;
      else
        any = true;
    }
    if (!any) break;
  }
  // Components below kNoise of the largest are zero.
  for (Eigen::Index c = 0; c < columns; ++c) {
    const double floor = kNoise * largest(x, c);
    for (Eigen::Index g = 0; g < n; ++g)
      if (std::abs(x(g, c)) <= floor) x(g, c) = 0.0;
  }
  return applied;
}

}  // namespace chord
