/// \file frontal_solver.cpp
/// The frontal method (Irons 1970; thesis 7.3.2) with row replacement for supports (7.4).
///
/// The front is a dense matrix kept compact: the active nodes occupy the leading node slots
/// (dofs_per_node rows/columns each). A node is eliminated right after its last element has
/// been assembled: its slot is swapped to the end of the front, so that
///   F = [ F_AA  F_Ap ]   A: freedoms staying in the front, p: the node's freedoms,
///       [ F_pA  F_pp ]
/// and the front is reduced by F_AA -= F_Ap F_pp^-1 F_pA.
///
/// Row replacement (7.4): the row of a fixed freedom is the unit row from the moment its
/// node enters the front (element contributions to it are not assembled), its column is
/// assembled as usual. A unit row is unchanged by the elimination of other nodes and leaves
/// the free-free part of the front untouched, so this is the same as replacing the row of
/// the assembled matrix; in solve() the known value, held in the right-hand side, is carried
/// to the other equations through the column.
///
/// Pivot block: the node's freedoms are put in block order, fixed ones first. Then
///   F_pp = [ I  0 ]  (rows and columns: fixed, free),   F_pp^-1 F_pA = [    0    ]
///          [ C  B ]                                                    [ B^-1 F_fA ]
/// The fixed columns are eliminated without interchange (pivot 1); B, the free-free pivot
/// block, by LU with partial pivoting among its rows (no symmetry or definiteness assumed).
/// A pivot of B with |pivot| <= 1e-13 x (largest free diagonal magnitude of the element
/// matrices assembled so far) is a zero pivot: SingularPivot names the node and the local
/// freedom of that column.
///
/// Negative pivots (the stability count): the free-free part of the front evolves as block
/// Gaussian elimination of the free-free tangent K_ff, unaffected by the unit rows. For a
/// symmetric K_ff, Sylvester's law with the inertia additivity of Schur complements
/// (Haynsworth) gives: negative eigenvalues of K_ff = sum over blocks of the negative
/// eigenvalues of B. So each block counts the negative eigenvalues of its B (a small
/// symmetric eigenproblem) - exact whatever the row interchanges inside B. If B is not
/// symmetric (unsymmetric tangent) the negative real parts of its eigenvalues are counted,
/// which keeps the parity (the sign of det K_ff) right.
///
/// Panels (blocked elimination, for speed): a node whose last element has been assembled is
/// made ready but not eliminated at once; the ready nodes are eliminated together, in the
/// same sequence, when they hold about an eighth of the front's freedoms (at most
/// kPanelFreedoms, at least one node) or at the end. The panel is moved to the end of the
/// front; its nodes are eliminated one after the other within the panel exactly as above
/// (their pivot blocks, pivoting, zero-pivot tolerances and inertia are the same), only
/// the update of the rest of the front is gathered into one rank-(panel free freedoms)
/// product F_AA -= [F_Af1 .. F_Afq] [W_1; ..; W_q] (a matrix product at the machine's
/// dense rate, where one node's rank-dofs_per_node update is bound by memory traffic).
/// A node's stored factors cover the nodes that were in the front of the order when its
/// last element was assembled (the others' entries are zero), so the factors, their size
/// and solve() are those of one-node elimination. The schedule (which steps end a panel)
/// depends on the topology only and is computed once by set_topology().
///
/// Stored per block for solve(): LU of the block (d x d, with interchanges), F_Ap (front
/// rows x d: forward reduction), W = B^-1 F_fA (free freedoms x front, row by row: back
/// substitution),
/// the block's freedom order and the nodes in the front at that moment. All blocks live in
/// two pools (doubles, ints) sized exactly from the elimination schedule and reused by later
/// factorizations; the front is allocated once at its widest (known from the topology).

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chord/core/frontal_solver.hpp>
#include <cmath>
#include <sstream>
#include <string>
#include <utility>

namespace chord {
namespace {

using Eigen::Index;

constexpr double kZeroPivot = 1e-13;  // relative to the largest free diagonal seen
constexpr int kPanelFreedoms = 64;    // largest panel eliminated together (unless one step
                                      // readies more)
constexpr Index kLanes = 4;           // doubles in a vector register (AVX2), for the padding
constexpr Index kDirectUpdate = 96;   // fronts up to this many freedoms: coefficient-wise update

/// A panel is eliminated when its ready freedoms reach this, for a front of `front` freedoms.
/// Narrow fronts (up to kDirectUpdate freedoms): one node a panel, its update by
/// rank_update() (panels pay from about 200 freedoms, docs/performance.md).
int panel_target(int front, int dofs_per_node) {
  if (front <= kDirectUpdate) return dofs_per_node;
  return std::clamp(front / 8, dofs_per_node, std::max(kPanelFreedoms, dofs_per_node));
}

/// LU with row interchanges, in place, of a d x d column-major pivot block whose first
/// `fixed` rows are unit rows: those columns are eliminated without interchange, the others
/// with partial pivoting. Returns the first column whose pivot is not above `tolerance`
/// (its value in `pivot`), or -1.
int factor_block(double* lu, int d, int fixed, int* perm, double tolerance, double* pivot) {
  const auto at = [d, lu](int row, int col) -> double& { return lu[col * d + row]; };
  for (int k = 0; k < d; ++k) {
    int p = k;
    if (k >= fixed) {
      double best = std::abs(at(k, k));
      for (int i = k + 1; i < d; ++i) {
        if (std::abs(at(i, k)) > best) {
          best = std::abs(at(i, k));
          p = i;
        }
      }
    }
    perm[k] = p;
    if (p != k) {
      for (int j = 0; j < d; ++j) std::swap(at(k, j), at(p, j));
    }
    const double pk = at(k, k);
    if (k >= fixed && !(std::abs(pk) > tolerance)) {
      *pivot = pk;
      return k;
    }
    for (int i = k + 1; i < d; ++i) at(i, k) /= pk;
    for (int j = k + 1; j < d; ++j) {
      const double ukj = at(k, j);
      if (ukj == 0.0) continue;
      for (int i = k + 1; i < d; ++i) at(i, j) -= at(i, k) * ukj;
    }
  }
  return -1;
}

/// solve_block() for a block of D freedoms whose trailing M are solved (first = D - M), the
/// sizes known at compile time: one column at a time in registers, fully unrolled. With
/// many columns the pivots are inverted once (the general loop divides: results differ in
/// the last bits, which the refined solves do not see).
template <int D, int M>
void solve_block_fixed(const double* lu, const int* perm, double* x, Index ldx, Index columns) {
  if constexpr (M == 0) return;  // every freedom fixed: nothing to solve
  constexpr int first = D - M;
  const auto at = [lu](int row, int col) { return lu[col * D + row]; };
  // Many columns (W = B^-1 F_fA in the factorization): the pivots inverted once, a product
  // per column; a few (the solves): divisions, no set-up.
  const bool invert = columns > 2;
  double inverse[M > 0 ? M : 1];
  if (invert)
    for (int k = 0; k < M; ++k) inverse[k] = 1.0 / at(first + k, first + k);
  for (Index c = 0; c < columns; ++c) {
    double* xc = x + c * ldx;
    for (int k = 0; k < M; ++k) {
      const int p = perm[first + k] - first;
      if (p != k) std::swap(xc[k], xc[p]);
    }
    double v[M > 0 ? M : 1];
    for (int k = 0; k < M; ++k) v[k] = xc[k];
    for (int k = 0; k < M; ++k) {
      const double xk = v[k];
      if (xk == 0.0) continue;
      for (int i = k + 1; i < M; ++i) v[i] -= at(first + i, first + k) * xk;
    }
    for (int k = M - 1; k >= 0; --k) {
      if (invert)
        v[k] *= inverse[k];
      else
        v[k] /= at(first + k, first + k);
      const double xk = v[k];
      for (int i = 0; i < k; ++i) v[i] -= at(first + i, first + k) * xk;
    }
    for (int k = 0; k < M; ++k) xc[k] = v[k];
  }
}

template <int D, int... M>
bool solve_block_dispatch(const double* lu, const int* perm, int first, double* x, Index ldx,
                          Index columns, std::integer_sequence<int, M...> /*unused*/) {
  return ((D - M == first ? (solve_block_fixed<D, M>(lu, perm, x, ldx, columns), true) : false) ||
          ...);
}

/// Solves with the trailing part (rows/columns first..d-1) of a factor_block() result:
/// x has d - first rows (leading dimension ldx) and `columns` columns.
void solve_block(const double* lu, int d, const int* perm, int first, double* x, Index ldx,
                 Index columns) {
  // The usual node blocks (2D: 3 freedoms, 3D: 6) by the unrolled version.
  if (d == 3 && solve_block_dispatch<3>(lu, perm, first, x, ldx, columns,
                                        std::make_integer_sequence<int, 4>{}))
    return;
  if (d == 6 && solve_block_dispatch<6>(lu, perm, first, x, ldx, columns,
                                        std::make_integer_sequence<int, 7>{}))
    return;
  const auto at = [d, lu](int row, int col) { return lu[col * d + row]; };
  const int m = d - first;
  for (Index c = 0; c < columns; ++c) {
    double* xc = x + c * ldx;  // xc[i] holds row first + i
    for (int k = 0; k < m; ++k) {
      const int p = perm[first + k] - first;
      if (p != k) std::swap(xc[k], xc[p]);
    }
    for (int k = 0; k < m; ++k) {
      const double xk = xc[k];
      if (xk == 0.0) continue;
      for (int i = k + 1; i < m; ++i) xc[i] -= at(first + i, first + k) * xk;
    }
    for (int k = m - 1; k >= 0; --k) {
      xc[k] /= at(first + k, first + k);
      const double xk = xc[k];
      for (int i = 0; i < k; ++i) xc[i] -= at(first + i, first + k) * xk;
    }
  }
}

/// solve_block() for many columns at once (x: d - first rows, leading dimension ldx),
/// through Eigen's triangular solves.
void solve_block_columns(const double* lu, int d, const int* perm, int first, double* x, Index ldx,
                         Index columns) {
  const int m = d - first;
  if (m == 0 || columns == 0) return;
  Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> xm(x, m, columns, Eigen::OuterStride<>(ldx));
  for (int k = 0; k < m; ++k) {
    const int p = perm[first + k] - first;
    if (p != k) xm.row(k).swap(xm.row(p));
  }
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> b(lu + first * d + first, m, m,
                                                                     Eigen::OuterStride<>(d));
  b.triangularView<Eigen::UnitLower>().solveInPlace(xm);
  b.triangularView<Eigen::Upper>().solveInPlace(xm);
}

/// W = B^-1 F_fA for a single node's elimination: the M trailing rows of a factor_block()
/// result (first = D - M) applied to W, M rows of `a` columns stored row by row (row stride
/// a), in place. Column by column the operations of solve_block_fixed() with the pivots
/// inverted (the same bits); the columns run in the inner loop, so they go in vector
/// registers side by side.
template <int D, int M>
[[gnu::always_inline]] inline void solve_rows_fixed(const double* lu, const int* perm, double* w,
                                                    Index a) {
  if constexpr (M == 0) {
    return;
  } else {
    constexpr int first = D - M;
    const auto at = [lu](int row, int col) { return lu[col * D + row]; };
    for (int k = 0; k < M; ++k) {  // the row interchanges (rare), whole rows
      const int p = perm[first + k] - first;
      if (p != k) std::swap_ranges(w + k * a, w + (k + 1) * a, w + p * a);
    }
    double l[M > 0 ? M : 1][M > 0 ? M : 1];
    double inverse[M > 0 ? M : 1];
    for (int k = 0; k < M; ++k) {
      inverse[k] = 1.0 / at(first + k, first + k);
      for (int i = 0; i < M; ++i) l[i][k] = at(first + i, first + k);
    }
    for (Index c = 0; c < a; ++c) {
      double v[M > 0 ? M : 1];
      for (int k = 0; k < M; ++k) v[k] = w[k * a + c];
      for (int k = 0; k < M; ++k)
        for (int i = k + 1; i < M; ++i) v[i] -= l[i][k] * v[k];
      for (int k = M - 1; k >= 0; --k) {
        v[k] *= inverse[k];
        for (int i = 0; i < k; ++i) v[i] -= l[i][k] * v[k];
      }
      for (int k = 0; k < M; ++k) w[k * a + c] = v[k];
    }
  }
}

template <int D, int... M>
void solve_rows_dispatch(const double* lu, const int* perm, int first, double* w, Index a,
                         std::integer_sequence<int, M...> /*unused*/) {
  (void)((D - M == first ? (solve_rows_fixed<D, M>(lu, perm, w, a), true) : false) || ...);
}

/// solve_rows_fixed() for a node of d freedoms of which the trailing d - first are free.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void solve_rows(const double* lu, int d, const int* perm, int first, double* w, Index a) {
  if (d == 3) {
    solve_rows_dispatch<3>(lu, perm, first, w, a, std::make_integer_sequence<int, 4>{});
  } else if (d == 6) {
    solve_rows_dispatch<6>(lu, perm, first, w, a, std::make_integer_sequence<int, 7>{});
  } else {  // other node sizes: a column at a time (rows -> a column and back)
    const int m = d - first;
    std::vector<double> column(static_cast<std::size_t>(m));
    for (Index c = 0; c < a; ++c) {
      for (int k = 0; k < m; ++k) column[static_cast<std::size_t>(k)] = w[k * a + c];
      solve_block(lu, d, perm, first, column.data(), m, 1);
      for (int k = 0; k < m; ++k) w[k * a + c] = column[static_cast<std::size_t>(k)];
    }
  }
}

/// Columns j0..j0+J-1 of F -= C W from row `first` to `rows` (a multiple of kLanes): the
/// entries of C loaded once for the J columns. Each entry: sum_k C(i,k) W(k,j) in order k,
/// subtracted once (the same bits column by column or blocked).
template <int M, int J>
[[gnu::always_inline]] inline void update_columns(double* __restrict f, Index ldf,
                                                  const double* __restrict c, Index ldc,
                                                  const double* __restrict w, Index ldw, Index j0,
                                                  Index first, Index rows) {
  double wj[J][M];
  for (int q = 0; q < J; ++q)
    for (int k = 0; k < M; ++k) wj[q][k] = w[k * ldw + j0 + q];
  double* __restrict fj = f + j0 * ldf;
#pragma GCC ivdep
  for (Index i = first; i < rows; ++i) {
    double ck[M];
    for (int k = 0; k < M; ++k) ck[k] = c[k * ldc + i];
    for (int q = 0; q < J; ++q) {
      double sum = ck[0] * wj[q][0];
      for (int k = 1; k < M; ++k) sum += ck[k] * wj[q][k];
      fj[q * ldf + i] -= sum;
    }
  }
}

/// F(0:a, 0:a) -= C W for C (rows x M, leading dimension ldc) and W (M x a, stored row by
/// row with row stride ldw), four columns at a time; M known at compile time. The rows run
/// to a multiple of kLanes past a (F and C padded there, C with zeros): whole vectors, no
/// remainder. `fixed` (symmetric fronts, else null): only the lower triangle is updated
/// (from the vector holding the diagonal of the block's first column down; the entries
/// above the diagonal are stale in a symmetric front anyway), except the whole columns of
/// fixed freedoms (their rows are unit rows, their columns not symmetric to them).
template <int M>
[[gnu::always_inline]] inline void rank_update_fixed(double* f, Index ldf, const double* c,
                                                     Index ldc, const double* w, Index ldw, Index a,
                                                     const char* fixed) {
  constexpr int J = 4;
  const Index rows = (a + kLanes - 1) / kLanes * kLanes;
  const auto first = [&](Index j, Index count) -> Index {
    if (!fixed) return 0;
    for (Index q = 0; q < count; ++q)
      if (fixed[j + q]) return 0;
    return j / kLanes * kLanes;
  };
  Index j = 0;
  for (; j + J <= a; j += J) update_columns<M, J>(f, ldf, c, ldc, w, ldw, j, first(j, J), rows);
  for (; j < a; ++j) update_columns<M, 1>(f, ldf, c, ldc, w, ldw, j, first(j, 1), rows);
}

/// The rank-m update of a front of a freedoms by one node (m its free freedoms, 1..6);
/// `fixed`: see rank_update_fixed(). Compiled twice, with and without AVX2 (wider vectors,
/// no FMA: the same bits), chosen when the library loads.
#if defined(__GNUC__) && defined(__x86_64__) && !defined(__clang__)
__attribute__((target_clones("avx2", "default")))
#endif
void rank_update(double* f, Index ldf, const double* c, Index ldc, const double* w, Index ldw,
                 Index a, int m, const char* fixed) {
  switch (m) {
    case 1:
      return rank_update_fixed<1>(f, ldf, c, ldc, w, ldw, a, fixed);
    case 2:
      return rank_update_fixed<2>(f, ldf, c, ldc, w, ldw, a, fixed);
    case 3:
      return rank_update_fixed<3>(f, ldf, c, ldc, w, ldw, a, fixed);
    case 4:
      return rank_update_fixed<4>(f, ldf, c, ldc, w, ldw, a, fixed);
    case 5:
      return rank_update_fixed<5>(f, ldf, c, ldc, w, ldw, a, fixed);
    case 6:
      return rank_update_fixed<6>(f, ldf, c, ldc, w, ldw, a, fixed);
    default:
      break;
  }
  for (Index j = 0; j < a; ++j)  // more freedoms a node: the same, m at run time
    for (Index i = fixed && !fixed[j] ? j : 0; i < a; ++i) {
      double sum = c[i] * w[j];
      for (int k = 1; k < m; ++k) sum += c[k * ldc + i] * w[k * ldw + j];
      f[j * ldf + i] -= sum;
    }
}

/// True when every element matrix is symmetric where both freedoms are free, to 1e-14 of its
/// largest entry (the products forming a tangent leave it symmetric to about 1e-17).
/// `fixed`: per global freedom, nonzero where fixed.
bool free_part_symmetric(const LinearSolver::ElementMatrix& element_matrix,
                         const std::vector<std::vector<int>>& element_nodes, int d,
                         const char* fixed) {
  std::vector<Index> free;  // the element's free local freedoms
  for (std::size_t e = 0; e < element_nodes.size(); ++e) {
    const Eigen::MatrixXd& ke = element_matrix(e);
    const std::vector<int>& nodes = element_nodes[e];
    const Index n = ke.rows();
    if (n != ke.cols() || n != static_cast<Index>(nodes.size()) * d) return false;
    free.resize(static_cast<std::size_t>(n));
    std::size_t nf = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const char* node_fixed =
          fixed + static_cast<std::size_t>(nodes[k]) * static_cast<std::size_t>(d);
      for (int j = 0; j < d; ++j)
        if (!node_fixed[j]) free[nf++] = static_cast<Index>(k) * d + j;
    }
    // The largest magnitude (a maximum: the same in any order), then the largest asymmetry.
    const double largest = ke.cwiseAbs().maxCoeff();
    const double* k = ke.data();
    double asymmetry = 0.0;
    for (std::size_t q = 0; q < nf; ++q) {
      const Index c = free[q];
      for (std::size_t p = q + 1; p < nf; ++p) {
        const Index r = free[p];
        asymmetry = std::max(asymmetry, std::abs(k[c * n + r] - k[r * n + c]));
      }
    }
    if (!(asymmetry <= 1e-14 * largest)) return false;
  }
  return true;
}

/// Negative eigenvalues of a symmetric m x m matrix (column-major, overwritten) by
/// Sylvester's law: LDL^T with Bunch-Kaufman 1x1/2x2 pivots (a congruence, so the inertia
/// of D is that of the matrix). A 2x2 pivot with negative determinant has one negative
/// eigenvalue, with positive determinant the sign of its diagonal twice.
int symmetric_negative_count(double* s, int m) {
  const auto at = [m, s](int row, int col) -> double& { return s[col * m + row]; };
  const auto swap_symmetric = [&](int i, int j) {  // exchange freedoms i and j
    for (int c = 0; c < m; ++c) std::swap(at(i, c), at(j, c));
    for (int r = 0; r < m; ++r) std::swap(at(r, i), at(r, j));
  };
  const double alpha = (1.0 + std::sqrt(17.0)) / 8.0;
  int negative = 0;
  int k = 0;
  while (k < m) {
    double lambda = 0.0;
    int r = k;
    for (int i = k + 1; i < m; ++i) {
      if (std::abs(at(i, k)) > lambda) {
        lambda = std::abs(at(i, k));
        r = i;
      }
    }
    bool two_by_two = false;
    if (lambda > 0.0 && std::abs(at(k, k)) < alpha * lambda) {
      double sigma = 0.0;
      for (int i = k; i < m; ++i) {
        if (i != r) sigma = std::max(sigma, std::abs(at(i, r)));
      }
      if (std::abs(at(k, k)) * sigma >= alpha * lambda * lambda) {
        // 1x1 pivot at k
      } else if (std::abs(at(r, r)) >= alpha * sigma) {
        swap_symmetric(k, r);  // 1x1 pivot at r
      } else {
        swap_symmetric(k + 1, r);  // 2x2 pivot on k, r
        two_by_two = true;
      }
    }
    if (!two_by_two) {
      const double p = at(k, k);
      if (p < 0.0) ++negative;
      if (p != 0.0) {
        for (int j = k + 1; j < m; ++j) {
          const double f = at(k, j) / p;
          for (int i = k + 1; i < m; ++i) at(i, j) -= at(i, k) * f;
        }
      }
      k += 1;
      continue;
    }
    const double d11 = at(k, k);
    const double d12 = at(k + 1, k);
    const double d22 = at(k + 1, k + 1);
    const double det = d11 * d22 - d12 * d12;
    negative += det < 0.0 ? 1 : (d11 + d22 < 0.0 ? 2 : 0);
    for (int j = k + 2; j < m; ++j) {  // rows k, k+1 of D^-1 times the pivot rows
      const double f1 = (d22 * at(k, j) - d12 * at(k + 1, j)) / det;
      const double f2 = (d11 * at(k + 1, j) - d12 * at(k, j)) / det;
      for (int i = k + 2; i < m; ++i) at(i, j) -= at(i, k) * f1 + at(i, k + 1) * f2;
    }
    k += 2;
  }
  return negative;
}

/// Negative eigenvalues of the free pivot block B (trailing block of `lu` from row and
/// column `first`, before factor_block()): exact inertia when B is symmetric, else the
/// number of eigenvalues with negative real part (unsymmetric tangents; parity exact).
int count_negative_eigenvalues(const double* lu, int d, int first) {
  const int m = d - first;
  const Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>> b(lu + first * d + first, m, m,
                                                                     Eigen::OuterStride<>(d));
  const double size = b.cwiseAbs().maxCoeff();
  if ((b - b.transpose()).cwiseAbs().maxCoeff() <= 1e-8 * size) {
    constexpr int kSmall = 8;  // usual node blocks: no heap allocation
    double small[kSmall * kSmall];
    std::vector<double> large;
    double* s = small;
    if (m > kSmall) {
      large.resize(static_cast<std::size_t>(m) * static_cast<std::size_t>(m));
      s = large.data();
    }
    Eigen::Map<Eigen::MatrixXd> sym(s, m, m);
    sym = 0.5 * (b + b.transpose());
    return symmetric_negative_count(s, m);
  }
  const Eigen::EigenSolver<Eigen::MatrixXd> eig(Eigen::MatrixXd(b), false);
  return static_cast<int>((eig.eigenvalues().real().array() < 0.0).count());
}

/// f.template operator()<D>(args...) with D = d for the usual freedoms a node (3 in 2D, 6 in
/// 3D: the per-node loops unroll), D = 0 (the size at run time) otherwise.
template <class F, class... Args>
void for_node_freedoms(int d, const F& f, Args&&... args) {
  if (d == 3)
    f.template operator()<3>(std::forward<Args>(args)...);
  else if (d == 6)
    f.template operator()<6>(std::forward<Args>(args)...);
  else
    f.template operator()<0>(std::forward<Args>(args)...);
}

}  // namespace

/// One eliminated node. Offsets into the solver's pools:
///   factor_values_[values ...]: LU (d x d), F_Ap (a x d) column-major, W (m x a) row-major,
///   factor_indices_[indices ...]: block order of the local freedoms (d), row interchanges
///   of the LU (d), the nodes in the front at elimination (front_nodes);
/// with a = front_nodes x d and m = d - num_fixed.
struct FrontalSolver::EliminatedBlock {
  int node = 0;
  int num_fixed = 0;
  int front_nodes = 0;
  std::size_t values = 0;
  std::size_t indices = 0;
};

FrontalSolver::FrontalSolver() = default;
FrontalSolver::~FrontalSolver() = default;
FrontalSolver::FrontalSolver(FrontalSolver&&) noexcept = default;
FrontalSolver& FrontalSolver::operator=(FrontalSolver&&) noexcept = default;

void FrontalSolver::set_topology(FrontalTopology topology) {
  if (topology.dofs_per_node < 1) {
    throw std::invalid_argument("frontal solver: dofs_per_node must be positive");
  }
  if (topology.num_nodes < 0) throw std::invalid_argument("frontal solver: negative num_nodes");
  const std::size_t num_elements = topology.element_nodes.size();
  if (topology.order.size() != num_elements) {
    throw std::invalid_argument("frontal solver: the assembly order lists " +
                                std::to_string(topology.order.size()) + " elements, there are " +
                                std::to_string(num_elements));
  }
  const auto nn = static_cast<std::size_t>(topology.num_nodes);
  std::vector<int> last(nn, -1);
  std::vector<bool> listed(num_elements, false);
  for (std::size_t t = 0; t < num_elements; ++t) {
    const std::size_t e = topology.order[t];
    if (e >= num_elements || listed[e]) {
      throw std::invalid_argument("frontal solver: the assembly order is not a permutation");
    }
    listed[e] = true;
    for (const int v : topology.element_nodes[e]) {
      if (v < 0 || v >= topology.num_nodes) {
        throw std::invalid_argument("frontal solver: element " + std::to_string(e) +
                                    " refers to node " + std::to_string(v));
      }
      last[static_cast<std::size_t>(v)] = static_cast<int>(t);
    }
  }

  // The elimination schedule, exactly as factorize() will walk it: the front of the order
  // (one node at a time) and, alongside, the front held while panels wait.
  elimination_node_.clear();
  elimination_others_.clear();
  first_step_.assign(nn, -1);
  panel_after_.assign(num_elements, 0);
  std::vector<bool> in_front(nn, false);
  int front = 0;
  int widest = 0;
  int held = 0;   // nodes in the solver's front (the ready ones too)
  int ready = 0;  // nodes ready, waiting for their panel
  int widest_held = 0;
  int largest_panel = 0;
  const int d = topology.dofs_per_node;
  for (std::size_t t = 0; t < num_elements; ++t) {
    const auto& nodes = topology.element_nodes[topology.order[t]];
    for (const int v : nodes) {
      const auto u = static_cast<std::size_t>(v);
      if (!in_front[u] && last[u] >= static_cast<int>(t)) {
        in_front[u] = true;
        first_step_[u] = static_cast<int>(t);
        ++front;
        ++held;
      }
    }
    widest = std::max(widest, front);
    widest_held = std::max(widest_held, held);
    for (const int v : nodes) {
      const auto u = static_cast<std::size_t>(v);
      if (last[u] == static_cast<int>(t) && in_front[u]) {
        in_front[u] = false;
        --front;
        ++ready;
        elimination_node_.push_back(v);
        elimination_others_.push_back(front);
      }
    }
    if (ready > 0 && (ready * d >= panel_target(held * d, d) || t + 1 == num_elements)) {
      panel_after_[t] = 1;
      largest_panel = std::max(largest_panel, ready);
      held -= ready;
      ready = 0;
    }
  }
  factorized_ = false;
  last_step_ = std::move(last);
  front_nodes_ = widest;
  front_nodes_bound_ = widest_held;
  panel_nodes_bound_ = largest_panel;
  topology_ = std::move(topology);
  blocks_.clear();
  statistics_ = FrontalStatistics{};
  statistics_.max_front_nodes = widest;
  statistics_.max_front_freedoms = widest * topology_.dofs_per_node;
}

void FrontalSolver::factorize(const ElementMatrix& element_matrix, const std::vector<bool>& fixed) {
  factorized_ = false;
  const FrontalTopology& topo = topology_;
  const int d = topo.dofs_per_node;
  const auto nn = static_cast<std::size_t>(topo.num_nodes);
  const auto ud = static_cast<std::size_t>(d);
  if (fixed.size() != nn * ud) {
    throw std::invalid_argument("frontal solver: `fixed` has " + std::to_string(fixed.size()) +
                                " entries, the system " + std::to_string(nn * ud) + " freedoms");
  }
  fixed_ = fixed;
  // The same flags a byte each (read in the inner loops).
  fixed_mask_.resize(fixed.size());
  for (std::size_t g = 0; g < fixed.size(); ++g) fixed_mask_[g] = fixed[g] ? 1 : 0;
  const char* fixed_mask = fixed_mask_.data();
  // A symmetric free-free tangent in a narrow front, every node its own panel: the front is
  // kept by its lower triangle (eliminate_last), half the update flops.
  const bool narrow = (front_nodes_bound_ - 1) * d <= kDirectUpdate;
  symmetric_ = narrow && free_part_symmetric(element_matrix, topo.element_nodes, d, fixed_mask);
  blocks_.clear();
  statistics_ = FrontalStatistics{};

  // Exact factor storage, so that the pools never move during the reduction.
  std::size_t num_values = 0;
  std::size_t num_indices = 0;
  for (std::size_t i = 0; i < elimination_node_.size(); ++i) {
    const auto node = static_cast<std::size_t>(elimination_node_[i]);
    const auto a = static_cast<std::size_t>(elimination_others_[i]) * ud;
    std::size_t free = 0;
    for (std::size_t j = 0; j < ud; ++j) free += fixed[node * ud + j] ? 0 : 1;
    num_values += ud * ud + a * ud + free * a;
    num_indices += 2 * ud + static_cast<std::size_t>(elimination_others_[i]);
  }
  // Sized once (the same supports give the same sizes) and overwritten: no allocation, no
  // clearing on later factorizations.
  if (factor_values_.size() != num_values) factor_values_.resize(num_values);
  if (factor_indices_.size() != num_indices) factor_indices_.resize(num_indices);
  std::size_t values_used = 0;
  std::size_t indices_used = 0;
  blocks_.reserve(elimination_node_.size());

  // The front and the panel workspaces: allocated once for the topology.
  const Index capacity = static_cast<Index>(front_nodes_bound_) * d;
  const Index panel_capacity = static_cast<Index>(panel_nodes_bound_) * d;
  const auto ensure = [](Eigen::MatrixXd& m, Index rows, Index cols) {
    if (m.rows() < rows || m.cols() < cols) m.resize(rows, cols);
  };
  // Rows padded to a multiple of kLanes: the narrow updates run whole vectors down a column.
  const Index padded = (capacity + kLanes - 1) / kLanes * kLanes;
  if (front_.rows() < padded || front_.cols() < capacity) front_.setZero(padded, capacity);
  front_fixed_.resize(static_cast<std::size_t>(capacity));
  if (narrow) {
    elimination_cols_.resize(static_cast<std::size_t>(padded) * ud);
    elimination_rows_.resize(static_cast<std::size_t>(capacity) * ud);
    elimination_fixed_.resize(static_cast<std::size_t>(capacity));
  }
  ensure(panel_, panel_capacity, panel_capacity);
  ensure(panel_cols_, capacity, panel_capacity);
  ensure(panel_rows_, panel_capacity, capacity);
  ensure(update_left_, capacity, panel_capacity);
  ensure(update_right_, panel_capacity, capacity);
  ensure(pivot_rows_, d, capacity + panel_capacity);
  Eigen::MatrixXd& front = front_;
  slot_of_.assign(nn, -1);  // front slot of an active node
  node_at_.assign(static_cast<std::size_t>(front_nodes_bound_), -1);
  is_ready_.assign(nn, 0);
  ready_.clear();
  ready_scale_.clear();
  int active = 0;
  double scale = 0.0;  // largest free diagonal of the element matrices so far

  const auto is_fixed = [&](int node, int local) {
    return fixed_mask[static_cast<std::size_t>(node) * ud + static_cast<std::size_t>(local)] != 0;
  };

  // Narrow fronts: nodes stay in their slots; an eliminated node leaves a hole, which the
  // next node to enter takes (the lowest free slot), so slots up to `extent` are in use.
  int extent = 0;
  const auto enter = [&](int v) {
    int s = active++;
    if (narrow) {
      s = 0;
      while (node_at_[static_cast<std::size_t>(s)] >= 0) ++s;
      extent = std::max(extent, s + 1);
    }
    slot_of_[static_cast<std::size_t>(v)] = s;
    node_at_[static_cast<std::size_t>(s)] = v;
    const Index r0 = static_cast<Index>(s) * d;
    const Index size = static_cast<Index>(narrow ? extent : active) * d;
    // Its rows and columns zeroed (plain loops: d entries a column, too short for memset).
    double* values = front.data();
    const Index ld = front.outerStride();
    for (Index c = 0; c < size; ++c)
      for (int j = 0; j < d; ++j) values[c * ld + r0 + j] = 0.0;
    for (int j = 0; j < d; ++j)
      for (Index r = 0; r < size; ++r) values[(r0 + j) * ld + r] = 0.0;
    for (int j = 0; j < d; ++j) {
      const bool f = is_fixed(v, j);
      if (f) front(r0 + j, r0 + j) = 1.0;  // row replacement (7.4)
      front_fixed_[static_cast<std::size_t>(r0 + j)] = f ? 1 : 0;
    }
  };

  // Exchange the front slots s1 and s2 (rows and columns of the active front).
  const auto swap_slots = [&](int s1, int s2) {
    const Index size = static_cast<Index>(active) * d;
    for (int j = 0; j < d; ++j) {
      const Index r1 = static_cast<Index>(s1) * d + j;
      const Index r2 = static_cast<Index>(s2) * d + j;
      front.row(r1).head(size).swap(front.row(r2).head(size));
      front.col(r1).head(size).swap(front.col(r2).head(size));
      std::swap(front_fixed_[static_cast<std::size_t>(r1)],
                front_fixed_[static_cast<std::size_t>(r2)]);
    }
    const int v1 = node_at_[static_cast<std::size_t>(s1)];
    const int v2 = node_at_[static_cast<std::size_t>(s2)];
    node_at_[static_cast<std::size_t>(s1)] = v2;
    node_at_[static_cast<std::size_t>(s2)] = v1;
    slot_of_[static_cast<std::size_t>(v1)] = s2;
    slot_of_[static_cast<std::size_t>(v2)] = s1;
  };

  // The block of node v about to be eliminated: where its factors go in the pools, how many
  // of its freedoms are fixed.
  const auto start_block = [&](int v) {
    EliminatedBlock block;
    block.node = v;
    block.indices = indices_used;
    block.values = values_used;
    for (int j = 0; j < d; ++j) block.num_fixed += is_fixed(v, j) ? 1 : 0;
    return block;
  };

  // One node of a narrow front eliminated where it is (slot s; the front rows and columns
  // 0..n-1 held, holes included). Its columns C = F_Ap and free rows F_fA gathered into
  // workspaces in front order (zero at its own and at free slots), W = B^-1 F_fA solved in
  // place, F_AA -= C_f W over the front; the stored factors are the workspaces without
  // those zeros (the nodes in slot order). A symmetric front keeps its free-free part by the
  // lower triangle: an entry above it is read from its mirror, and the update is only of
  // the lower triangle (and the whole columns of fixed freedoms, not symmetric to their
  // unit rows).
  // D: the freedoms a node when known at compile time (3 in 2D, 6 in 3D; 0: d), so that its
  // loops over a node's freedoms unroll (the same operations in the same order).
  const auto eliminate_in_place = [&]<int D>(int v, double pivot_scale) {
    const int dn = D > 0 ? D : d;
    const auto udn = static_cast<std::size_t>(dn);
    const int s = slot_of_[static_cast<std::size_t>(v)];
    const Index n = static_cast<Index>(extent) * dn;
    const Index n4 = (n + kLanes - 1) / kLanes * kLanes;  // rows updated (padding: zero C)
    const Index ps = static_cast<Index>(s) * dn;
    EliminatedBlock block = start_block(v);
    const int nc = block.num_fixed;
    const int m = dn - nc;
    int* index = factor_indices_.data() + indices_used;
    int* perm = index + dn;
    int* kept = index + 2 * dn;
    {
      int c = 0;  // block order: fixed freedoms first
      for (int pass = 0; pass < 2; ++pass)
        for (int j = 0; j < dn; ++j)
          if (is_fixed(v, j) == (pass == 0)) index[c++] = j;
    }
    // Every other node in the front entered by this step: the front of the order.
    int na = 0;
    for (int t = 0; t < extent; ++t) {
      const int u = node_at_[static_cast<std::size_t>(t)];
      if (t != s && u >= 0) kept[na++] = u;
    }
    if (elimination_others_[blocks_.size()] != na)
      throw std::logic_error("frontal solver: schedule mismatch");
    const Index a = static_cast<Index>(na) * dn;
    block.front_nodes = na;
    indices_used += 2 * udn + static_cast<std::size_t>(na);
    values_used += udn * udn + static_cast<std::size_t>(a) * udn +
                   static_cast<std::size_t>(m) * static_cast<std::size_t>(a);

    const double* f = front.data();
    const Index ld = front.outerStride();
    const auto at = [f, ld](Index r, Index c) { return f[c * ld + r]; };
    const char* fixed_at = front_fixed_.data();
    double* cw = elimination_cols_.data();          // n4 x dn, column-major, columns in block order
    double* rw = elimination_rows_.data();          // m x n, row by row
    Index* fixed_rows = elimination_fixed_.data();  // up to n
    for (int c = 0; c < dn; ++c) {
      const Index col = ps + index[c];
      double* cc = cw + c * n4;
      std::copy(f + col * ld, f + col * ld + n, cc);  // the column, kept below the block
      std::fill(cc + n, cc + n4, 0.0);
      if (symmetric_ && c >= nc) {  // above it: the mirror (free rows)
        const double* row = f + col;
        for (Index x = 0; x < ps; ++x)
          if (!fixed_at[x]) cc[x] = row[x * ld];
      }
    }
    // Symmetric: the fixed freedoms of the front (their columns are whole, not mirrored).
    Index num_fixed_rows = 0;
    if (symmetric_ && m > 0)
      for (Index x = 0; x < n; ++x)
        if (fixed_at[x]) fixed_rows[num_fixed_rows++] = x;
    for (int r = 0; r < m; ++r) {  // the free rows of the node over the front
      const double* row = f + ps + index[nc + r];
      double* wr = rw + r * n;
      if (symmetric_) {  // the column where the freedom is free, else a fixed one's column
        const double* cc = cw + (nc + r) * n4;
        std::copy(cc, cc + n, wr);
        for (Index k = 0; k < num_fixed_rows; ++k) wr[fixed_rows[k]] = row[fixed_rows[k] * ld];
      } else {
        for (Index x = 0; x < n; ++x) wr[x] = row[x * ld];
      }
    }
    for (int t = 0; t < extent; ++t) {  // zero at the node itself and at free slots
      if (t != s && node_at_[static_cast<std::size_t>(t)] >= 0) continue;
      const Index x = static_cast<Index>(t) * dn;
      for (int c = 0; c < dn; ++c) std::fill(cw + c * n4 + x, cw + c * n4 + x + dn, 0.0);
      for (int r = 0; r < m; ++r) std::fill(rw + r * n + x, rw + r * n + x + dn, 0.0);
    }
    double* lu = factor_values_.data() + block.values;
    for (int c = 0; c < dn; ++c)
      for (int r = 0; r < dn; ++r) {
        const Index row = ps + index[r], col = ps + index[c];
        lu[c * dn + r] =
            symmetric_ && r >= nc && c >= nc && row < col ? at(col, row) : at(row, col);
      }
    if (m > 0 && count_negative_pivots_)
      statistics_.negative_pivots += count_negative_eigenvalues(lu, dn, nc);
    double pivot = 0.0;
    const int bad = factor_block(lu, dn, nc, perm, kZeroPivot * pivot_scale, &pivot);
    if (bad >= 0) throw SingularPivot(v, index[bad], pivot);
    if (m > 0) {
      solve_rows(lu, dn, perm, nc, rw, n);
    }
    // Stored factors: F_Ap (all dn columns) and W over the other nodes, in slot order.
    double* f_ap = lu + dn * dn;  // a x dn, column-major
    double* w = f_ap + a * dn;    // m x a, row by row
    Index kept_row = 0;
    for (int t = 0; t < extent;) {  // runs of other nodes' slots
      if (t == s || node_at_[static_cast<std::size_t>(t)] < 0) {
        ++t;
        continue;
      }
      int end = t + 1;
      while (end < extent && end != s && node_at_[static_cast<std::size_t>(end)] >= 0) ++end;
      const Index x = static_cast<Index>(t) * dn, length = static_cast<Index>(end - t) * dn;
      for (int c = 0; c < dn; ++c)
        std::copy(cw + c * n4 + x, cw + c * n4 + x + length, f_ap + c * a + kept_row);
      for (int r = 0; r < m; ++r)
        std::copy(rw + r * n + x, rw + r * n + x + length, w + r * a + kept_row);
      kept_row += length;
      t = end;
    }
    if (m > 0 && a > 0) {
      rank_update(front.data(), ld, cw + nc * n4, n4, rw, n, n, m, symmetric_ ? fixed_at : nullptr);
    }
    blocks_.push_back(block);
    slot_of_[static_cast<std::size_t>(v)] = -1;
    node_at_[static_cast<std::size_t>(s)] = -1;
    is_ready_[static_cast<std::size_t>(v)] = 0;
    --active;
    while (extent > 0 && node_at_[static_cast<std::size_t>(extent - 1)] < 0) --extent;
  };

  // Eliminate the ready nodes, in the order they became ready (a panel).
  const auto eliminate_panel = [&]() {
    const int q = static_cast<int>(ready_.size());
    if (narrow) {  // one node at a time, each where it is
      for (int i = 0; i < q; ++i) {
        const int v = ready_[static_cast<std::size_t>(i)];
        for_node_freedoms(d, eliminate_in_place, v, ready_scale_[static_cast<std::size_t>(i)]);
      }
      ready_.clear();
      ready_scale_.clear();
      return;
    }
    const int na = active - q;     // nodes staying in the front
    for (int i = 0; i < q; ++i) {  // the panel to the end of the front, in order
      const int target = na + i;
      const int s = slot_of_[static_cast<std::size_t>(ready_[static_cast<std::size_t>(i)])];
      if (s != target) swap_slots(s, target);
    }
    const Index a = static_cast<Index>(na) * d;
    const Index k = static_cast<Index>(q) * d;

    // Block order of each panel node's freedoms (fixed first), kept in factor_indices_ per
    // block; the panel's rows and columns in that order go to the workspaces.
    std::vector<int>& order_of = pivot_order_;
    order_of.resize(static_cast<std::size_t>(k));
    for (int i = 0; i < q; ++i) {
      const int v = ready_[static_cast<std::size_t>(i)];
      int n = 0;
      for (int pass = 0; pass < 2; ++pass) {
        for (int j = 0; j < d; ++j) {
          if (is_fixed(v, j) == (pass == 0)) order_of[static_cast<std::size_t>(i * d + n++)] = j;
        }
      }
    }
    const auto front_index = [&](Index panel_index) {
      return a + (panel_index / d) * d + order_of[static_cast<std::size_t>(panel_index)];
    };
    for (Index c = 0; c < k; ++c) {
      const Index fc = front_index(c);
      for (Index r = 0; r < k; ++r) panel_(r, c) = front(front_index(r), fc);
      if (a > 0) panel_cols_.col(c).head(a) = front.col(fc).head(a);
    }
    if (a > 0) {
      for (Index r = 0; r < k; ++r) panel_rows_.row(r).head(a) = front.row(front_index(r)).head(a);
    }

    Index gathered = 0;  // free freedoms of the panel so far (columns of update_left_)
    for (int i = 0; i < q; ++i) {
      const int v = ready_[static_cast<std::size_t>(i)];
      const Index o = static_cast<Index>(i) * d;
      const Index r = k - o - d;  // panel freedoms after this node
      const int ready_step = last_step_[static_cast<std::size_t>(v)];

      EliminatedBlock block = start_block(v);
      const int nc = block.num_fixed;
      const int m = d - nc;
      int* index = factor_indices_.data() + indices_used;
      for (int j = 0; j < d; ++j) index[j] = order_of[static_cast<std::size_t>(o + j)];
      // The nodes of the front of the order at this elimination: the others that had entered
      // when this node's last element was assembled (later ones meet it in no element).
      // (Their number is that of the schedule, for which the pools were sized.)
      const int expected = elimination_others_[blocks_.size()];
      int* listed = index + 2 * d;  // after the block order and the row interchanges
      int count = 0;
      const auto list = [&](int slot, int u) {
        if (first_step_[static_cast<std::size_t>(u)] > ready_step) return;
        if (count == expected) throw std::logic_error("frontal solver: schedule mismatch");
        listed[count++] = slot;
      };
      for (int s = 0; s < na; ++s) list(s, node_at_[static_cast<std::size_t>(s)]);
      for (int j = i + 1; j < q; ++j) list(na + j, ready_[static_cast<std::size_t>(j)]);
      if (count != expected) throw std::logic_error("frontal solver: schedule mismatch");
      block.front_nodes = count;
      indices_used += 2 * ud + static_cast<std::size_t>(count);
      const Index a_kept = static_cast<Index>(block.front_nodes) * d;
      values_used += ud * ud + static_cast<std::size_t>(a_kept) * ud +
                     static_cast<std::size_t>(m) * static_cast<std::size_t>(a_kept);

      const int* local = factor_indices_.data() + block.indices;
      int* perm = factor_indices_.data() + block.indices + d;
      int* kept = listed;  // slots for now, node ids below
      double* lu = factor_values_.data() + block.values;
      Eigen::Map<Eigen::MatrixXd>(lu, d, d) = panel_.block(o, o, d, d);
      if (m > 0 && count_negative_pivots_)
        statistics_.negative_pivots += count_negative_eigenvalues(lu, d, nc);
      double pivot = 0.0;
      const int bad = factor_block(lu, d, nc, perm,
                                   kZeroPivot * ready_scale_[static_cast<std::size_t>(i)], &pivot);
      if (bad >= 0) throw SingularPivot(v, local[bad], pivot);

      // W = B^-1 F_f,(A R) over the stay-in-front freedoms A and the panel's later ones R.
      const Index width = a + r;
      Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>> w(pivot_rows_.data(), m, width,
                                                             Eigen::OuterStride<>(d));
      if (m > 0 && width > 0) {
        if (a > 0) w.leftCols(a) = panel_rows_.block(o + nc, 0, m, a);
        if (r > 0) w.rightCols(r) = panel_.block(o + nc, o + d, m, r);
        if (width < 128) {  // small: the plain loops are faster than Eigen's blocked solve
          solve_block(lu, d, perm, nc, pivot_rows_.data(), d, width);
        } else {
          solve_block_columns(lu, d, perm, nc, pivot_rows_.data(), d, width);
        }
      }
      // Stored factors: F_Ap (all d columns) and W over the front of the order.
      Eigen::Map<Eigen::MatrixXd> f_ap(lu + d * d, a_kept, d);
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> w_kept(
          lu + d * d + a_kept * d, m, a_kept);
      for (int n = 0; n < block.front_nodes; ++n) {
        const int s = kept[n];
        const Index row = static_cast<Index>(n) * d;
        if (s < na) {
          const Index fr = static_cast<Index>(s) * d;
          f_ap.middleRows(row, d) = panel_cols_.block(fr, o, d, d);
          if (m > 0) w_kept.middleCols(row, d) = w.middleCols(fr, d);
        } else {
          const Index pr = static_cast<Index>(s - na) * d;  // panel offset of a later node
          for (int jj = 0; jj < d; ++jj) {  // its block order back to the natural one
            const Index j = order_of[static_cast<std::size_t>(pr + jj)];
            f_ap.row(row + j) = panel_.block(pr + jj, o, 1, d);
            if (m > 0) w_kept.col(row + j) = w.col(a + pr + jj - o - d);
          }
        }
        kept[n] = node_at_[static_cast<std::size_t>(s)];
      }
      // Updates within the panel now; that of the rest of the front gathered (F_AA below).
      if (m > 0) {
        if (r > 0) {
          const auto f_r = panel_.block(o + d, o + nc, r, m);
          panel_.block(o + d, o + d, r, r).noalias() -= f_r * w.rightCols(r);
          if (a > 0) {
            panel_cols_.block(0, o + d, a, r).noalias() -=
                panel_cols_.block(0, o + nc, a, m) * w.rightCols(r);
            panel_rows_.block(o + d, 0, r, a).noalias() -= f_r * w.leftCols(a);
          }
        }
        if (a > 0 && q == 1) {  // a panel of one node: its update directly
          front.topLeftCorner(a, a).noalias() -= panel_cols_.block(0, o + nc, a, m) * w.leftCols(a);
        } else if (a > 0) {
          update_left_.block(0, gathered, a, m) = panel_cols_.block(0, o + nc, a, m);
          update_right_.block(gathered, 0, m, a) = w.leftCols(a);
          gathered += m;
        }
      }
      blocks_.push_back(block);
      slot_of_[static_cast<std::size_t>(v)] = -1;
      is_ready_[static_cast<std::size_t>(v)] = 0;
    }
    if (gathered > 0) {  // F_AA -= sum over the panel of F_Af W  (one rank-`gathered` product)
      front.topLeftCorner(a, a).noalias() -=
          update_left_.topLeftCorner(a, gathered) * update_right_.topLeftCorner(gathered, a);
    }
    active = na;
    ready_.clear();
    ready_scale_.clear();
  };

  // F += ke, column by column (each entry added once, so in any order the same bits); the
  // rows of fixed freedoms are unit rows (7.4), not assembled. Then the zero-pivot scale:
  // the largest free diagonal so far (a maximum: any order). D as in eliminate_in_place.
  const auto assemble_element = [&]<int D>(const std::vector<int>& nodes,
                                           const Eigen::MatrixXd& ke) {
    const int dn = D > 0 ? D : d;
    const Index ne = static_cast<Index>(nodes.size()) * dn;
    const double* k = ke.data();
    double* f = front.data();
    const Index ld = front.outerStride();
    for (std::size_t bj = 0; bj < nodes.size(); ++bj) {
      const Index col = static_cast<Index>(slot_of_[static_cast<std::size_t>(nodes[bj])]) * dn;
      for (int j = 0; j < dn; ++j) {
        double* fc = f + (col + j) * ld;
        const double* kc = k + (static_cast<Index>(bj) * dn + j) * ne;
        for (std::size_t ai = 0; ai < nodes.size(); ++ai) {
          const auto u = static_cast<std::size_t>(nodes[ai]);
          const char* row_fixed = fixed_mask + u * static_cast<std::size_t>(dn);
          double* fr = fc + static_cast<Index>(slot_of_[u]) * dn;
          const double* kr = kc + static_cast<Index>(ai) * dn;
          for (int i = 0; i < dn; ++i)
            if (!row_fixed[i]) fr[i] += kr[i];
        }
      }
    }
    for (std::size_t ai = 0; ai < nodes.size(); ++ai) {
      const char* row_fixed =
          fixed_mask + static_cast<std::size_t>(nodes[ai]) * static_cast<std::size_t>(dn);
      for (int i = 0; i < dn; ++i) {
        const Index r = static_cast<Index>(ai) * dn + i;
        if (!row_fixed[i]) scale = std::max(scale, std::abs(k[r * ne + r]));
      }
    }
  };

  for (std::size_t t = 0; t < topo.order.size(); ++t) {
    const std::size_t e = topo.order[t];
    const std::vector<int>& nodes = topo.element_nodes[e];
    if (!nodes.empty()) {
      for (const int v : nodes) {
        if (slot_of_[static_cast<std::size_t>(v)] < 0) enter(v);
      }
      const Eigen::MatrixXd& ke = element_matrix(e);
      const Index ne = static_cast<Index>(nodes.size()) * d;
      if (ke.rows() != ne || ke.cols() != ne) {
        throw std::invalid_argument("frontal solver: element " + std::to_string(e) + " matrix is " +
                                    std::to_string(ke.rows()) + "x" + std::to_string(ke.cols()) +
                                    ", expected " + std::to_string(ne) + "x" + std::to_string(ne));
      }
      for_node_freedoms(d, assemble_element, nodes, ke);
      for (const int v : nodes) {
        const auto u = static_cast<std::size_t>(v);
        if (last_step_[u] == static_cast<int>(t) && slot_of_[u] >= 0 && !is_ready_[u]) {
          is_ready_[u] = 1;
          ready_.push_back(v);
          ready_scale_.push_back(scale);  // the zero-pivot scale when it would be eliminated
        }
      }
    }
    if (panel_after_[t] && !ready_.empty()) eliminate_panel();
  }
  statistics_.max_front_nodes = front_nodes_;
  statistics_.max_front_freedoms = front_nodes_ * d;
  factorized_ = true;
}

void FrontalSolver::solve(Eigen::Ref<Eigen::MatrixXd> rhs) const {
  if (!factorized_) throw std::logic_error("frontal solver: solve() before factorize()");
  const int d = topology_.dofs_per_node;
  const Index num_dofs = static_cast<Index>(topology_.num_nodes) * d;
  if (rhs.rows() != num_dofs) {
    throw std::invalid_argument("frontal solver: right-hand side has " +
                                std::to_string(rhs.rows()) + " rows, the system " +
                                std::to_string(num_dofs) + " freedoms");
  }
  const Index k = rhs.cols();
  if (k == 0) return;
  // Workspaces kept between solves (no allocation once they are large enough).
  // (Up to four columns a buffer of four: Newton's solves alternate between two right-hand
  // sides and one; more columns (solve_many) take it of their number.)
  const Index pivot_cols = k <= 4 ? 4 : k;
  if (solve_pivot_rows_.rows() != d || solve_pivot_rows_.cols() != pivot_cols)
    solve_pivot_rows_.resize(d, pivot_cols);
  if (k > 4 &&
      (solve_front_rows_.rows() < statistics_.max_front_freedoms || solve_front_rows_.cols() != k))
    solve_front_rows_.resize(std::max<Index>(statistics_.max_front_freedoms, 1), k);
  Eigen::MatrixXd& pivot_rows = solve_pivot_rows_;
  Eigen::MatrixXd& front_rows = solve_front_rows_;
  if (k <= 4) {  // a few columns: two at a time, each straight on its vector
    for (Index c = 0; c < k; c += 2) {
      double* columns[2] = {rhs.col(c).data(), c + 1 < k ? rhs.col(c + 1).data() : nullptr};
      const bool two = c + 1 < k;
      if (d == 3)
        two ? solve_columns<3, 2>(columns, pivot_rows.data())
            : solve_columns<3, 1>(columns, pivot_rows.data());
      else if (d == 6)
        two ? solve_columns<6, 2>(columns, pivot_rows.data())
            : solve_columns<6, 1>(columns, pivot_rows.data());
      else
        two ? solve_columns<0, 2>(columns, pivot_rows.data())
            : solve_columns<0, 1>(columns, pivot_rows.data());
    }
  } else {
    solve_many(rhs, pivot_rows, front_rows);
  }
  // Freedoms outside the system (nodes without elements): prescribed value or zero.
  for (std::size_t v = 0; v < last_step_.size(); ++v) {
    if (last_step_[v] >= 0) continue;
    for (int j = 0; j < d; ++j) {
      const auto g = v * static_cast<std::size_t>(d) + static_cast<std::size_t>(j);
      if (!fixed_[g]) rhs.row(static_cast<Index>(g)).setZero();
    }
  }
}

template <int D, int K>
void FrontalSolver::solve_columns(double* const* b, double* y) const {
  // One or two right-hand sides (the usual Newton solve and its refinements): the same
  // reduction and back substitution as solve_many(), straight on the vectors (no gathered
  // copies), the K columns together in one pass over the factors (each with the operations
  // of a single column: the same bits). D: the freedoms per node when known at compile time
  // (3 in 2D, 6 in 3D), else 0. y: K x d doubles.
  const int d = D > 0 ? D : topology_.dofs_per_node;
  for (const EliminatedBlock& block : blocks_) {
    const double* lu = factor_values_.data() + block.values;
    const int* local = factor_indices_.data() + block.indices;
    const int* perm = local + d;
    const int* nodes = local + 2 * d;
    const Index base = static_cast<Index>(block.node) * d;
    for (int q = 0; q < K; ++q)
      for (int r = 0; r < d; ++r) y[q * d + r] = b[q][base + local[r]];
    solve_block(lu, d, perm, 0, y, d, K);
    for (int q = 0; q < K; ++q)
      for (int r = 0; r < d; ++r) b[q][base + local[r]] = y[q * d + r];
    const Index a = static_cast<Index>(block.front_nodes) * d;
    const double* f_ap = lu + d * d;  // a x d, column-major
    for (int i = 0; i < block.front_nodes; ++i) {
      const Index g = static_cast<Index>(nodes[i]) * d;
      const Index row = static_cast<Index>(i) * d;
      for (int j = 0; j < d; ++j) {
        double sum[K];
        for (int q = 0; q < K; ++q) sum[q] = 0.0;
        for (int c = 0; c < d; ++c) {
          const double f = f_ap[c * a + row + j];
          for (int q = 0; q < K; ++q) sum[q] += f * y[q * d + c];
        }
        for (int q = 0; q < K; ++q) b[q][g + j] -= sum[q];
      }
    }
  }
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
    const EliminatedBlock& block = *it;
    const int m = d - block.num_fixed;
    const Index a = static_cast<Index>(block.front_nodes) * d;
    if (m == 0 || a == 0) continue;
    const double* lu = factor_values_.data() + block.values;
    const int* local = factor_indices_.data() + block.indices;
    const int* nodes = local + 2 * d;
    const double* w = lu + d * d + a * d;  // m x a, row by row
    for (int r = 0; r < K * m; ++r) y[r] = 0.0;
    for (int i = 0; i < block.front_nodes; ++i) {
      const Index g = static_cast<Index>(nodes[i]) * d;
      const Index col = static_cast<Index>(i) * d;
      for (int j = 0; j < d; ++j) {
        double x[K];
        for (int q = 0; q < K; ++q) x[q] = b[q][g + j];
        for (int r = 0; r < m; ++r) {
          const double wr = w[r * a + col + j];
          for (int q = 0; q < K; ++q) y[q * m + r] += wr * x[q];
        }
      }
    }
    const Index base = static_cast<Index>(block.node) * d;
    for (int q = 0; q < K; ++q)
      for (int r = 0; r < m; ++r) b[q][base + local[block.num_fixed + r]] -= y[q * m + r];
  }
}

void FrontalSolver::solve_many(Eigen::Ref<Eigen::MatrixXd> rhs, Eigen::MatrixXd& pivot_rows,
                               Eigen::MatrixXd& front_rows) const {
  const int d = topology_.dofs_per_node;
  const Index k = rhs.cols();

  const auto gather = [&](const int* nodes, int count) {
    for (int i = 0; i < count; ++i) {
      for (int j = 0; j < d; ++j) {
        front_rows.row(static_cast<Index>(i) * d + j) =
            rhs.row(static_cast<Index>(nodes[i]) * d + j);
      }
    }
  };

  // Forward reduction: y_p = F_pp^-1 b_p, b_A -= F_Ap y_p.
  for (const EliminatedBlock& block : blocks_) {
    const double* lu = factor_values_.data() + block.values;
    const int* local = factor_indices_.data() + block.indices;
    const int* perm = local + d;
    const int* nodes = local + 2 * d;
    const Index base = static_cast<Index>(block.node) * d;
    for (int r = 0; r < d; ++r) pivot_rows.row(r) = rhs.row(base + local[r]);
    solve_block(lu, d, perm, 0, pivot_rows.data(), d, k);
    for (int r = 0; r < d; ++r) rhs.row(base + local[r]) = pivot_rows.row(r);
    const Index a = static_cast<Index>(block.front_nodes) * d;
    if (a == 0) continue;
    const Eigen::Map<const Eigen::MatrixXd> f_ap(lu + d * d, a, d);
    gather(nodes, block.front_nodes);
    front_rows.topRows(a).noalias() -= f_ap * pivot_rows;
    for (int i = 0; i < block.front_nodes; ++i) {
      for (int j = 0; j < d; ++j) {
        rhs.row(static_cast<Index>(nodes[i]) * d + j) =
            front_rows.row(static_cast<Index>(i) * d + j);
      }
    }
  }

  // Back substitution, last eliminated first: x_f = y_f - W x_A (x_fixed = prescribed).
  for (auto it = blocks_.rbegin(); it != blocks_.rend(); ++it) {
    const EliminatedBlock& block = *it;
    const int m = d - block.num_fixed;
    const Index a = static_cast<Index>(block.front_nodes) * d;
    if (m == 0 || a == 0) continue;
    const double* lu = factor_values_.data() + block.values;
    const int* local = factor_indices_.data() + block.indices;
    const int* nodes = local + 2 * d;
    const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>
        w(lu + d * d + a * d, m, a);
    gather(nodes, block.front_nodes);
    pivot_rows.topRows(m).noalias() = w * front_rows.topRows(a);
    const Index base = static_cast<Index>(block.node) * d;
    for (int r = 0; r < m; ++r) rhs.row(base + local[block.num_fixed + r]) -= pivot_rows.row(r);
  }
}

}  // namespace chord
