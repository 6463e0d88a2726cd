// The frontal solver (thesis 7.3.2) with row replacement at supports (7.4), checked against
// dense solutions of the same row-replaced system; and the sparse solver plugin
// (plugins/solvers) against the frontal solver on the same systems.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <chord/core/element_ordering.hpp>
#include <chord/core/frontal_solver.hpp>
#include <chord/core/solution_refinement.hpp>
#include <chord_solvers/sparse_solver.hpp>
#include <cmath>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Eigen::MatrixXd;
using Eigen::Vector2d;
using Order = std::vector<std::size_t>;
constexpr int kDofs = 3;  // u, v, theta

// Plane Euler-Bernoulli beam, global axes (u, v, theta at both ends). ei = 0: pin-ended bar.
MatrixXd beam_stiffness(const Vector2d& a, const Vector2d& b, double ea, double ei) {
  const Vector2d d = b - a;
  const double l = d.norm();
  const double c = d.x() / l;
  const double s = d.y() / l;
  MatrixXd k = MatrixXd::Zero(6, 6);
  k(0, 0) = k(3, 3) = ea / l;
  k(0, 3) = k(3, 0) = -ea / l;
  k(1, 1) = k(4, 4) = 12 * ei / (l * l * l);
  k(1, 4) = k(4, 1) = -12 * ei / (l * l * l);
  k(1, 2) = k(2, 1) = k(1, 5) = k(5, 1) = 6 * ei / (l * l);
  k(2, 4) = k(4, 2) = k(4, 5) = k(5, 4) = -6 * ei / (l * l);
  k(2, 2) = k(5, 5) = 4 * ei / l;
  k(2, 5) = k(5, 2) = 2 * ei / l;
  MatrixXd t = MatrixXd::Zero(6, 6);
  for (int n = 0; n < 2; ++n) {
    t(3 * n, 3 * n) = c;
    t(3 * n, 3 * n + 1) = s;
    t(3 * n + 1, 3 * n) = -s;
    t(3 * n + 1, 3 * n + 1) = c;
    t(3 * n + 2, 3 * n + 2) = 1;
  }
  return t.transpose() * k * t;
}

struct Model {
  int num_nodes = 0;
  std::vector<Vector2d> xy;
  std::vector<std::vector<int>> element_nodes;
  std::vector<MatrixXd> matrices;
  std::vector<bool> fixed;
};

// Portable uniform numbers from the raw mt19937 stream.
double uniform(std::mt19937& rng, double lo, double hi) {
  return lo + (hi - lo) * (static_cast<double>(rng()) / 4294967296.0);
}

Order identity(std::size_t n) {
  Order o(n);
  for (std::size_t i = 0; i < n; ++i) o[i] = i;
  return o;
}

Order random_order(std::size_t n, std::uint32_t seed) {
  std::mt19937 rng(seed);
  Order p = identity(n);
  for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[rng() % i]);
  return p;
}

// Random plane frame: nodes on a jittered nx x ny grid (row 0 on the ground), beams between
// grid neighbours and on about a third of the bay diagonals, random EA and EI (EA/EI ~ 50-400
// per unit length squared, bay size ~1). With `supports`, each ground node is fixed, pinned
// (u, v) or on a roller (v) at random, node 0 always fixed.
Model random_frame(int nx, int ny, std::uint32_t seed, bool supports = true) {
  std::mt19937 rng(seed);
  Model m;
  m.num_nodes = nx * ny;
  const auto id = [nx](int i, int j) { return j * nx + i; };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      m.xy.emplace_back(i + uniform(rng, -0.2, 0.2), j + uniform(rng, -0.2, 0.2));
    }
  }
  const auto add_beam = [&](int a, int b) {
    m.element_nodes.push_back({a, b});
    const auto ua = static_cast<std::size_t>(a);
    const auto ub = static_cast<std::size_t>(b);
    m.matrices.push_back(
        beam_stiffness(m.xy[ua], m.xy[ub], uniform(rng, 1e3, 4e3), uniform(rng, 10.0, 20.0)));
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (i + 1 < nx) add_beam(id(i, j), id(i + 1, j));
      if (j + 1 < ny) add_beam(id(i, j), id(i, j + 1));
      if (i + 1 < nx && j + 1 < ny && rng() % 3 == 0) add_beam(id(i, j), id(i + 1, j + 1));
    }
  }
  m.fixed.assign(static_cast<std::size_t>(m.num_nodes * kDofs), false);
  if (supports) {
    for (int i = 0; i < nx; ++i) {
      const auto g = static_cast<std::size_t>(id(i, 0) * kDofs);
      const unsigned kind = i == 0 ? 0 : rng() % 3;
      m.fixed[g + 1] = true;
      if (kind <= 1) m.fixed[g] = true;
      if (kind == 0) m.fixed[g + 2] = true;
    }
  }
  return m;
}

// Nodes without elements: `count` more nodes, the first fully fixed, the others free.
void add_unconnected_nodes(Model& m, int count) {
  for (int k = 0; k < count; ++k) {
    m.xy.emplace_back(-5.0, -5.0 - k);
    for (int j = 0; j < kDofs; ++j) m.fixed.push_back(k == 0);
  }
  m.num_nodes += count;
}

MatrixXd assemble_dense(const Model& m) {
  const int n = m.num_nodes * kDofs;
  MatrixXd k = MatrixXd::Zero(n, n);
  for (std::size_t e = 0; e < m.element_nodes.size(); ++e) {
    const auto& nodes = m.element_nodes[e];
    for (std::size_t a = 0; a < nodes.size(); ++a) {
      for (std::size_t b = 0; b < nodes.size(); ++b) {
        k.block(nodes[a] * kDofs, nodes[b] * kDofs, kDofs, kDofs) +=
            m.matrices[e].block(static_cast<Eigen::Index>(a) * kDofs,
                                static_cast<Eigen::Index>(b) * kDofs, kDofs, kDofs);
      }
    }
  }
  return k;
}

std::vector<bool> in_system(const Model& m) {
  std::vector<bool> used(static_cast<std::size_t>(m.num_nodes * kDofs), false);
  for (const auto& nodes : m.element_nodes) {
    for (const int v : nodes) {
      for (int j = 0; j < kDofs; ++j) used[static_cast<std::size_t>(v * kDofs + j)] = true;
    }
  }
  return used;
}

// Dense reference: rows of fixed freedoms (and of freedoms outside the system) replaced by
// unit rows (7.4); right-hand side: the prescribed value, or zero outside the system.
MatrixXd dense_solve(const Model& m, const MatrixXd& rhs) {
  MatrixXd k = assemble_dense(m);
  MatrixXd b = rhs;
  const std::vector<bool> used = in_system(m);
  for (Eigen::Index g = 0; g < k.rows(); ++g) {
    const auto ug = static_cast<std::size_t>(g);
    if (m.fixed[ug] || !used[ug]) {
      k.row(g).setZero();
      k(g, g) = 1.0;
      if (!m.fixed[ug]) b.row(g).setZero();
    }
  }
  return k.fullPivLu().solve(b);
}

// Free-free part of the assembled matrix (freedoms in the system only).
MatrixXd free_free(const Model& m) {
  const MatrixXd k = assemble_dense(m);
  const std::vector<bool> used = in_system(m);
  std::vector<Eigen::Index> free;
  for (Eigen::Index g = 0; g < k.rows(); ++g) {
    const auto ug = static_cast<std::size_t>(g);
    if (used[ug] && !m.fixed[ug]) free.push_back(g);
  }
  MatrixXd kff(free.size(), free.size());
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (std::size_t j = 0; j < free.size(); ++j) kff(i, j) = k(free[i], free[j]);
  }
  return kff;
}

// Forces at free freedoms, prescribed values at fixed ones (column 0: zero values).
MatrixXd random_rhs(const Model& m, int columns, std::uint32_t seed) {
  std::mt19937 rng(seed);
  MatrixXd b(m.num_nodes * kDofs, columns);
  for (Eigen::Index g = 0; g < b.rows(); ++g) {
    for (Eigen::Index c = 0; c < columns; ++c) {
      b(g, c) = m.fixed[static_cast<std::size_t>(g)] ? (c == 0 ? 0.0 : uniform(rng, -0.01, 0.01))
                                                     : uniform(rng, -10.0, 10.0);
    }
  }
  return b;
}

struct FrontalRun {
  MatrixXd x;
  chord::FrontalStatistics statistics;
};

FrontalRun frontal_solve(const Model& m, const Order& order, const MatrixXd& rhs) {
  chord::FrontalSolver solver;
  solver.set_topology({kDofs, m.num_nodes, m.element_nodes, order});
  solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
  EXPECT_TRUE(solver.factorized());
  FrontalRun run{rhs, solver.statistics()};
  solver.solve(run.x);
  return run;
}

double relative_error(const MatrixXd& x, const MatrixXd& reference) {
  return (x - reference).norm() / reference.norm();
}

int negative_eigenvalues(const MatrixXd& symmetric) {
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(symmetric, Eigen::EigenvaluesOnly);
  return static_cast<int>((eig.eigenvalues().array() < 0.0).count());
}

TEST(FrontalSolver, CantileverTipLoadAndPrescribedTipDeflection) {
  // One beam, node 0 clamped. Tip load P: v = P L^3 / 3EI, theta = P L^2 / 2EI.
  const double l = 2.0;
  const double ea = 5e3;
  const double ei = 30.0;
  Model m;
  m.num_nodes = 2;
  m.element_nodes = {{0, 1}};
  m.matrices = {beam_stiffness({0, 0}, {l, 0}, ea, ei)};
  m.fixed = {true, true, true, false, false, false};
  chord::FrontalSolver solver;
  solver.set_topology({kDofs, 2, m.element_nodes, {0}});
  solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
  MatrixXd b = MatrixXd::Zero(6, 1);
  const double p = 3.0;
  b(3, 0) = 7.0;  // axial force
  b(4, 0) = p;
  solver.solve(b);
  EXPECT_NEAR(b(3, 0), 7.0 * l / ea, 1e-14);
  EXPECT_NEAR(b(4, 0), p * l * l * l / (3 * ei), 1e-12);
  EXPECT_NEAR(b(5, 0), p * l * l / (2 * ei), 1e-12);
  EXPECT_EQ(b(0, 0), 0.0);
  EXPECT_EQ(solver.statistics().negative_pivots, 0);
  EXPECT_EQ(solver.statistics().max_front_nodes, 2);
  EXPECT_EQ(solver.statistics().max_front_freedoms, 6);

  // Prescribed tip deflection delta (row replacement), rotation free: theta = 3 delta / 2L.
  m.fixed[4] = true;
  solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
  b.setZero();
  const double delta = 0.04;
  b(4, 0) = delta;
  solver.solve(b);
  EXPECT_EQ(b(4, 0), delta);
  EXPECT_NEAR(b(5, 0), 1.5 * delta / l, 1e-14);
  EXPECT_NEAR(b(3, 0), 0.0, 1e-16);
}

TEST(FrontalSolver, IndefinitePivotBlocksWithZeroDiagonal) {
  // A single node of d freedoms carrying one element: the whole system is one pivot block.
  // Random symmetric blocks, half of them with zero diagonal (e.g. [0 1; 1 0]), which need
  // interchanges in the LU and 2x2 pivots in the inertia count.
  std::mt19937 rng(5);
  for (const int d : {1, 2, 3, 6}) {
    for (int trial = 0; trial < 50; ++trial) {
      MatrixXd k(d, d);
      for (int j = 0; j < d; ++j) {
        for (int i = j; i < d; ++i) k(i, j) = k(j, i) = uniform(rng, -1.0, 1.0);
      }
      if (trial % 2 == 1 && d > 1) k.diagonal().setZero();
      chord::FrontalSolver solver;
      solver.set_topology({d, 1, {{0}}, {0}});
      solver.factorize([&k](std::size_t) -> const MatrixXd& { return k; },
                       std::vector<bool>(static_cast<std::size_t>(d), false));
      EXPECT_EQ(solver.statistics().negative_pivots, negative_eigenvalues(k));
      MatrixXd b = MatrixXd::Ones(d, 1);
      solver.solve(b);
      EXPECT_LE((k * b - MatrixXd::Ones(d, 1)).norm(), 1e-12 * (k.norm() * b.norm() + 1.0));
    }
  }
}

TEST(FrontalSolver, ModelWithoutElements) {
  chord::FrontalSolver solver;
  solver.set_topology({kDofs, 2, {}, {}});
  solver.factorize([](std::size_t) -> const MatrixXd& { throw std::logic_error("no elements"); },
                   {true, false, false, false, false, true});
  MatrixXd b = MatrixXd::Constant(6, 1, 2.5);
  solver.solve(b);
  EXPECT_EQ(b, (MatrixXd(6, 1) << 2.5, 0, 0, 0, 0, 2.5).finished());
  EXPECT_EQ(solver.statistics().max_front_nodes, 0);
}

TEST(FrontalSolver, RandomFramesMatchDenseSolve) {
  for (const std::uint32_t seed : {11u, 12u, 13u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    Model m = random_frame(16, 14, seed);  // 224 nodes, ~500 beams
    add_unconnected_nodes(m, 2);
    const MatrixXd rhs = random_rhs(m, 3, seed + 100);
    const MatrixXd reference = dense_solve(m, rhs);
    const Order shuffled = random_order(m.element_nodes.size(), seed + 200);
    const chord::ElementOrder automatic = chord::automatic_order(m.element_nodes, m.num_nodes);
    int fronts[2] = {0, 0};
    int run_index = 0;
    for (const Order* order : {&shuffled, &automatic.order}) {
      const FrontalRun run = frontal_solve(m, *order, rhs);
      for (Eigen::Index c = 0; c < rhs.cols(); ++c) {
        EXPECT_LE(relative_error(run.x.col(c), reference.col(c)), 1e-10) << "column " << c;
      }
      for (Eigen::Index g = 0; g < rhs.rows(); ++g) {  // prescribed values kept exactly
        if (m.fixed[static_cast<std::size_t>(g)]) {
          EXPECT_EQ(run.x.row(g), rhs.row(g));
        }
      }
      const Eigen::Index lone = (m.num_nodes - 1) * kDofs;  // free node without elements
      EXPECT_EQ(run.x.row(lone).norm(), 0.0);
      const int front = chord::max_front(m.element_nodes, m.num_nodes, *order);
      EXPECT_EQ(run.statistics.max_front_nodes, front);
      EXPECT_EQ(run.statistics.max_front_freedoms, kDofs * front);
      EXPECT_EQ(run.statistics.negative_pivots, 0);  // positive definite
      fronts[run_index++] = front;
    }
    EXPECT_EQ(fronts[1], automatic.max_front);
    EXPECT_LT(3 * fronts[1], fronts[0]);  // the ordering pays
  }
}

TEST(FrontalSolver, IndefiniteTangentMatchesDenseAndCountsNegativeEigenvalues) {
  // K - sigma I (a shifted tangent, as past limit points): one-node elements -sigma I at
  // every node, sigma between consecutive eigenvalues of the free-free K.
  const Model base = random_frame(12, 10, 21);
  const MatrixXd kff = free_free(base);
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(kff, Eigen::EigenvaluesOnly);
  const Eigen::VectorXd lambda = eig.eigenvalues();  // ascending
  for (const int below : {1, 6, 25}) {
    SCOPED_TRACE(testing::Message() << below << " eigenvalues below the shift");
    const double sigma = 0.5 * (lambda(below - 1) + lambda(below));
    Model m = base;
    for (int v = 0; v < m.num_nodes; ++v) {
      m.element_nodes.push_back({v});
      m.matrices.push_back(-sigma * MatrixXd::Identity(kDofs, kDofs));
    }
    const int expected_negative = negative_eigenvalues(free_free(m));
    ASSERT_EQ(expected_negative, below);
    const MatrixXd rhs = random_rhs(m, 2, 31);
    const MatrixXd reference = dense_solve(m, rhs);
    const Order shuffled = random_order(m.element_nodes.size(), 41);
    const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
    for (const Order* order : {&shuffled, &automatic}) {
      const FrontalRun run = frontal_solve(m, *order, rhs);
      EXPECT_LE(relative_error(run.x, reference), 1e-10);
      EXPECT_EQ(run.statistics.negative_pivots, expected_negative);
    }
  }
}

TEST(FrontalSolver, PanelsWithPrescribedFreedomsInsideMatchDense) {
  // A wide front (a frame in a shuffled order) eliminates its ready nodes in panels
  // of several nodes (frontal_solver.cpp): prescribed freedoms scattered over the panels'
  // nodes (about one in eight, any local freedom), a shifted (indefinite) tangent, and
  // several right-hand sides: the same solution as the dense solve with row replacement,
  // and the inertia of the free-free tangent.
  Model m = random_frame(30, 7, 91);
  std::mt19937 rng(92);
  for (std::size_t g = 3 * kDofs; g < m.fixed.size(); ++g) {
    if (rng() % 8 == 0) m.fixed[g] = true;
  }
  const MatrixXd kff = free_free(m);
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(kff, Eigen::EigenvaluesOnly);
  const double sigma = 0.5 * (eig.eigenvalues()(9) + eig.eigenvalues()(10));
  for (int v = 0; v < m.num_nodes; ++v) {
    m.element_nodes.push_back({v});
    m.matrices.push_back(-sigma * MatrixXd::Identity(kDofs, kDofs));
  }
  ASSERT_EQ(negative_eigenvalues(free_free(m)), 10);
  const MatrixXd rhs = random_rhs(m, 3, 93);
  const MatrixXd reference = dense_solve(m, rhs);
  const FrontalRun run = frontal_solve(m, random_order(m.element_nodes.size(), 94), rhs);
  EXPECT_GE(run.statistics.max_front_nodes, 25);
  EXPECT_LE(relative_error(run.x, reference), 1e-10);
  EXPECT_EQ(run.statistics.negative_pivots, 10);
  for (Eigen::Index g = 0; g < rhs.rows(); ++g) {
    if (m.fixed[static_cast<std::size_t>(g)]) {
      EXPECT_EQ(run.x.row(g), rhs.row(g));
    }
  }
}

TEST(FrontalSolver, NarrowSymmetricFrontWithPrescribedFreedomsInsideMatchesDense) {
  // A narrow front (the frame in its own order): nodes eliminated in place, the symmetric
  // free-free tangent kept by its lower triangle and the fixed freedoms' columns whole
  // (frontal_solver.cpp). Prescribed freedoms scattered over the nodes, a shifted
  // (indefinite) tangent, two right-hand sides: the dense solve with row replacement and the
  // inertia of the free-free tangent; then the same with an unsymmetric part (full updates).
  for (const bool unsymmetric : {false, true}) {
    SCOPED_TRACE(unsymmetric ? "unsymmetric" : "symmetric");
    Model m = random_frame(24, 4, 95);
    std::mt19937 rng(96);
    for (std::size_t g = 3 * kDofs; g < m.fixed.size(); ++g) {
      if (rng() % 7 == 0) m.fixed[g] = true;
    }
    const MatrixXd kff = free_free(m);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(kff, Eigen::EigenvaluesOnly);
    const double sigma = 0.5 * (eig.eigenvalues()(5) + eig.eigenvalues()(6));
    for (MatrixXd& k : m.matrices)  // shifted in the elements (the order stays narrow)
      k -= 0.5 * sigma * MatrixXd::Identity(k.rows(), k.cols());
    const int negative = negative_eigenvalues(free_free(m));
    ASSERT_GT(negative, 0);
    if (unsymmetric) {
      for (MatrixXd& k : m.matrices) {
        MatrixXd r(k.rows(), k.cols());
        for (Eigen::Index i = 0; i < r.size(); ++i) r(i) = uniform(rng, -1.0, 1.0);
        k += 1e-3 * k.norm() / r.norm() * r;
      }
    }
    const MatrixXd rhs = random_rhs(m, 2, 97);
    const MatrixXd reference = dense_solve(m, rhs);
    const FrontalRun run = frontal_solve(m, identity(m.element_nodes.size()), rhs);
    EXPECT_LE(run.statistics.max_front_freedoms, 96);
    EXPECT_LE(relative_error(run.x, reference), 1e-10);
    if (!unsymmetric) {
      EXPECT_EQ(run.statistics.negative_pivots, negative);
    }
    for (Eigen::Index g = 0; g < rhs.rows(); ++g) {
      if (m.fixed[static_cast<std::size_t>(g)]) {
        EXPECT_EQ(run.x.row(g), rhs.row(g));
      }
    }
  }
}

TEST(FrontalSolver, UnsymmetricTangentMatchesDense) {
  // Unsymmetric element matrices (as with follower loads): 5% random unsymmetric part.
  Model m = random_frame(10, 12, 51);
  std::mt19937 rng(52);
  for (MatrixXd& k : m.matrices) {
    MatrixXd r(k.rows(), k.cols());
    for (Eigen::Index i = 0; i < r.size(); ++i) r(i) = uniform(rng, -1.0, 1.0);
    k += 0.05 * k.norm() / r.norm() * r;
  }
  const MatrixXd rhs = random_rhs(m, 2, 53);
  const MatrixXd reference = dense_solve(m, rhs);
  const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
  EXPECT_LE(relative_error(frontal_solve(m, automatic, rhs).x, reference), 1e-10);
  const Order shuffled = random_order(m.element_nodes.size(), 54);
  EXPECT_LE(relative_error(frontal_solve(m, shuffled, rhs).x, reference), 1e-10);
}

TEST(FrontalSolver, OneAndThreeNodeElements) {
  // Springs to ground (one node) and pairs of consecutive beams along a floor joined into
  // one three-node element (9 x 9).
  Model m = random_frame(9, 8, 61);
  Model mixed = m;
  mixed.element_nodes.clear();
  mixed.matrices.clear();
  std::vector<bool> merged(m.element_nodes.size(), false);
  for (std::size_t e = 0; e + 2 < m.element_nodes.size(); ++e) {
    const auto& a = m.element_nodes[e];
    if (merged[e] || a[1] != a[0] + 1 || a[0] % 9 == 8) continue;
    for (std::size_t f = e + 1; f < m.element_nodes.size(); ++f) {  // next beam along the row
      const auto& b = m.element_nodes[f];
      if (merged[f] || b[0] != a[1] || b[1] != b[0] + 1 || b[0] % 9 == 8) continue;
      MatrixXd k = MatrixXd::Zero(9, 9);
      k.topLeftCorner(6, 6) += m.matrices[e];
      k.bottomRightCorner(6, 6) += m.matrices[f];
      mixed.element_nodes.push_back({a[0], a[1], b[1]});
      mixed.matrices.push_back(k);
      merged[e] = merged[f] = true;
      break;
    }
  }
  for (std::size_t e = 0; e < m.element_nodes.size(); ++e) {
    if (merged[e]) continue;
    mixed.element_nodes.push_back(m.element_nodes[e]);
    mixed.matrices.push_back(m.matrices[e]);
  }
  ASSERT_LT(mixed.element_nodes.size() + 10, m.element_nodes.size());  // >= 10 joined
  for (int v = 3; v < mixed.num_nodes; v += 7) {
    mixed.element_nodes.push_back({v});
    mixed.matrices.push_back(Eigen::Vector3d(50.0, 80.0, 5.0).asDiagonal());
  }
  const MatrixXd rhs = random_rhs(mixed, 2, 62);
  const MatrixXd reference = dense_solve(mixed, rhs);
  const Order automatic = chord::automatic_order(mixed.element_nodes, mixed.num_nodes).order;
  const FrontalRun run = frontal_solve(mixed, automatic, rhs);
  EXPECT_LE(relative_error(run.x, reference), 1e-10);
  EXPECT_EQ(run.statistics.negative_pivots, 0);
}

// A frame in which node kBarNode is connected by pin-ended bars only (a mechanism).
constexpr int kBarNode = 3 * 8 + 4;
Model frame_with_bar_node() {
  Model m = random_frame(8, 7, 71);
  for (std::size_t e = 0; e < m.element_nodes.size(); ++e) {
    const auto& nodes = m.element_nodes[e];
    if (nodes[0] == kBarNode || nodes[1] == kBarNode)
      m.matrices[e] = beam_stiffness(m.xy[static_cast<std::size_t>(nodes[0])],
                                     m.xy[static_cast<std::size_t>(nodes[1])], 2e3, 0.0);
  }
  return m;
}

TEST(FrontalSolver, NodeJoinedOnlyByBarsIsASingularPivotAtItsRotation) {
  // Node q's rotation has no stiffness at all (pivot exactly 0), whatever the order.
  const int q = kBarNode;
  const Model m = frame_with_bar_node();
  const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
  const Order shuffled = random_order(m.element_nodes.size(), 72);
  for (const Order* order : {&automatic, &shuffled}) {
    chord::FrontalSolver solver;
    solver.set_topology({kDofs, m.num_nodes, m.element_nodes, *order});
    try {
      solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
      ADD_FAILURE() << "no SingularPivot";
    } catch (const chord::SingularPivot& e) {
      EXPECT_EQ(e.node(), q);
      EXPECT_EQ(e.freedom(), 2);
      EXPECT_NE(std::string(e.what()).find("node " + std::to_string(q)), std::string::npos);
    }
    EXPECT_FALSE(solver.factorized());
    MatrixXd b = MatrixXd::Zero(m.num_nodes * kDofs, 1);
    EXPECT_THROW(solver.solve(b), std::logic_error);
  }
}

TEST(FrontalSolver, FloatingFrameIsASingularPivotAtTheLastNode) {
  // No supports: three rigid-body modes. Every Schur complement keeps them until only the
  // last node is left, whose 3x3 pivot block is then zero up to rounding.
  const Model m = random_frame(10, 9, 81, /*supports=*/false);
  const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
  const Order shuffled = random_order(m.element_nodes.size(), 82);
  for (const Order* order : {&automatic, &shuffled}) {
    chord::FrontalSolver solver;
    solver.set_topology({kDofs, m.num_nodes, m.element_nodes, *order});
    const int last_node = m.element_nodes[order->back()].back();  // eliminated last
    try {
      solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
      ADD_FAILURE() << "no SingularPivot";
    } catch (const chord::SingularPivot& e) {
      EXPECT_EQ(e.node(), last_node);
    }
  }
  // Supported (clamped at three ground nodes) it is fine again, and positive definite.
  Model supported = m;
  for (const int v : {0, 4, 9}) {
    for (int j = 0; j < kDofs; ++j) supported.fixed[static_cast<std::size_t>(v * kDofs + j)] = true;
  }
  const MatrixXd rhs = random_rhs(supported, 1, 83);
  const FrontalRun run = frontal_solve(supported, automatic, rhs);
  EXPECT_LE(relative_error(run.x, dense_solve(supported, rhs)), 1e-10);
  EXPECT_EQ(run.statistics.negative_pivots, 0);
}

TEST(FrontalSolver, RefactorizeKeepsTheTopology) {
  // Newton iterations: new element matrices and supports on the same topology.
  Model m = random_frame(7, 6, 91);
  chord::FrontalSolver solver;
  const Order order = chord::automatic_order(m.element_nodes, m.num_nodes).order;
  solver.set_topology({kDofs, m.num_nodes, m.element_nodes, order});
  const auto matrices = [&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; };
  for (int pass = 0; pass < 3; ++pass) {
    SCOPED_TRACE(testing::Message() << "pass " << pass);
    if (pass == 1) {
      for (MatrixXd& k : m.matrices) k *= 1.7;
    }
    if (pass == 2) m.fixed[static_cast<std::size_t>(kDofs * 30 + 1)] = true;  // a new support
    solver.factorize(matrices, m.fixed);
    const MatrixXd rhs = random_rhs(m, 2, 92 + static_cast<std::uint32_t>(pass));
    MatrixXd x = rhs;
    solver.solve(x);
    EXPECT_LE(relative_error(x, dense_solve(m, rhs)), 1e-10);
    MatrixXd again = rhs;  // the factors are not consumed by a solve
    solver.solve(again);
    EXPECT_EQ(again, x);
  }
  chord::FrontalSolver moved = std::move(solver);
  EXPECT_TRUE(moved.factorized());
  EXPECT_EQ(moved.statistics().max_front_nodes,
            chord::max_front(m.element_nodes, m.num_nodes, order));
}

// Six freedoms a node (3D frames) with nodes fixed in every number of freedoms (0 to 6 free:
// every unrolled pivot-block size), in a narrow front (one-node panels, direct updates) and a
// wide one (> 96 freedoms: panels), with 1, 2 and 5 right-hand sides (single-vector and
// blocked solves): unrefined solutions against a dense LU with the same unit rows.
TEST(FrontalSolver, SixFreedomsPerNodeWithPartlyFixedNodesMatchDense) {
  constexpr int d = 6;
  for (const int nx : {4, 19}) {
    constexpr int ny = 4;
    std::mt19937 rng(static_cast<std::uint32_t>(900 + nx));
    const int nodes = nx * ny;
    std::vector<std::vector<int>> element_nodes;
    std::vector<MatrixXd> matrices;
    const auto add = [&](int a, int b) {
      element_nodes.push_back({a, b});
      MatrixXd r(2 * d, 2 * d);
      for (Eigen::Index i = 0; i < r.size(); ++i) r.data()[i] = uniform(rng, -1.0, 1.0);
      MatrixXd k = r * r.transpose() + 2.0 * d * MatrixXd::Identity(2 * d, 2 * d);
      for (Eigen::Index i = 0; i < k.size(); ++i) k.data()[i] += 0.05 * uniform(rng, -1.0, 1.0);
      matrices.push_back(k);
    };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (i + 1 < nx) add(j * nx + i, j * nx + i + 1);
        if (j + 1 < ny) add(j * nx + i, (j + 1) * nx + i);
      }
    std::vector<bool> fixed(static_cast<std::size_t>(nodes * d), false);
    for (int v = 0; v < nodes; ++v) {
      const int count = v % 8 == 7 ? 0 : v % 7;  // 0..6 fixed freedoms
      for (int j = 0; j < count; ++j) fixed[static_cast<std::size_t>(v * d + (j + v) % d)] = true;
    }
    const int n = nodes * d;
    MatrixXd dense = MatrixXd::Zero(n, n);
    for (std::size_t e = 0; e < element_nodes.size(); ++e)
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b)
          dense.block(element_nodes[e][static_cast<std::size_t>(a)] * d,
                      element_nodes[e][static_cast<std::size_t>(b)] * d, d, d) +=
              matrices[e].block(a * d, b * d, d, d);
    for (int g = 0; g < n; ++g)
      if (fixed[static_cast<std::size_t>(g)]) {
        dense.row(g).setZero();
        dense(g, g) = 1.0;
      }
    const Eigen::FullPivLU<MatrixXd> lu(dense);
    chord::FrontalSolver solver;
    solver.set_topology({d, nodes, element_nodes, identity(element_nodes.size())});
    solver.factorize([&](std::size_t e) -> const MatrixXd& { return matrices[e]; }, fixed);
    EXPECT_EQ(solver.statistics().max_front_freedoms > 96, nx > 10);
    for (const int columns : {1, 2, 5}) {
      MatrixXd b(n, columns);
      for (Eigen::Index i = 0; i < b.size(); ++i) b.data()[i] = uniform(rng, -1.0, 1.0);
      MatrixXd x = b;
      solver.solve(x);
      const MatrixXd reference = lu.solve(b);
      EXPECT_LT(relative_error(x, reference), 1e-12) << nx << " nodes a row, " << columns;
    }
  }
}

TEST(FrontalSolver, InvalidInputThrows) {
  const Model m = random_frame(3, 3, 101);
  const auto matrices = [&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; };
  chord::FrontalSolver solver;
  Order order = identity(m.element_nodes.size());
  order.back() = 0;
  EXPECT_THROW(solver.set_topology({kDofs, m.num_nodes, m.element_nodes, order}),
               std::invalid_argument);
  EXPECT_THROW(solver.set_topology({kDofs, m.num_nodes, m.element_nodes, {}}),
               std::invalid_argument);
  EXPECT_THROW(solver.set_topology({kDofs, 4, m.element_nodes, identity(m.element_nodes.size())}),
               std::invalid_argument);
  solver.set_topology({kDofs, m.num_nodes, m.element_nodes, identity(m.element_nodes.size())});
  MatrixXd b = MatrixXd::Zero(m.num_nodes * kDofs, 1);
  EXPECT_THROW(solver.solve(b), std::logic_error);
  EXPECT_THROW(solver.factorize(matrices, std::vector<bool>(5, false)), std::invalid_argument);
  const MatrixXd wrong = MatrixXd::Identity(3, 3);
  EXPECT_THROW(
      solver.factorize([&wrong](std::size_t) -> const MatrixXd& { return wrong; }, m.fixed),
      std::invalid_argument);
  solver.factorize(matrices, m.fixed);
  MatrixXd short_rhs = MatrixXd::Zero(4, 1);
  EXPECT_THROW(solver.solve(short_rhs), std::invalid_argument);
}

// The sparse solver against the frontal one: both solve the same row-replaced system
// (backward stable), so on these well-conditioned frames (condition numbers ~1e4) the two
// solutions agree to 1e-12 relative — the accuracy issue 12 asks between them.
chord::solvers::SparseSolver::Method sparse_method(bool lu) {
  return lu ? chord::solvers::SparseSolver::Method::lu
            : chord::solvers::SparseSolver::Method::automatic;
}

struct SparseRun {
  MatrixXd x;
  int negative_pivots = 0;
  bool used_lu = false;
};

SparseRun sparse_solve(const Model& m, const MatrixXd& rhs, bool lu = false) {
  chord::solvers::SparseSolver solver(sparse_method(lu));
  solver.set_topology({kDofs, m.num_nodes, m.element_nodes, identity(m.element_nodes.size())});
  solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
  EXPECT_TRUE(solver.factorized());
  SparseRun run{rhs, solver.statistics().negative_pivots, solver.used_lu()};
  solver.solve(run.x);
  return run;
}

TEST(SparseSolver, RandomFramesMatchTheFrontalSolver) {
  for (const std::uint32_t seed : {11u, 12u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    Model m = random_frame(16, 14, seed);
    add_unconnected_nodes(m, 2);
    const MatrixXd rhs = random_rhs(m, 3, seed + 100);
    const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
    const FrontalRun frontal = frontal_solve(m, automatic, rhs);
    for (const bool lu : {false, true}) {
      const SparseRun sparse = sparse_solve(m, rhs, lu);
      EXPECT_EQ(sparse.used_lu, lu);
      EXPECT_LE(relative_error(sparse.x, frontal.x), 1e-12);
      EXPECT_EQ(sparse.negative_pivots, 0);
      for (Eigen::Index g = 0; g < rhs.rows(); ++g)
        if (m.fixed[static_cast<std::size_t>(g)]) {
          EXPECT_EQ(sparse.x.row(g), rhs.row(g));
        }
      EXPECT_EQ(sparse.x.row((m.num_nodes - 1) * kDofs).norm(), 0.0);  // node without elements
    }
  }
}

TEST(SparseSolver, IndefiniteTangentCountsNegativeEigenvaluesAsTheFrontalSolver) {
  Model m = random_frame(30, 7, 91);
  std::mt19937 rng(92);
  for (std::size_t g = 3 * kDofs; g < m.fixed.size(); ++g)
    if (rng() % 8 == 0) m.fixed[g] = true;  // prescribed freedoms scattered over the frame
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(free_free(m), Eigen::EigenvaluesOnly);
  const double sigma = 0.5 * (eig.eigenvalues()(9) + eig.eigenvalues()(10));
  for (int v = 0; v < m.num_nodes; ++v) {
    m.element_nodes.push_back({v});
    m.matrices.push_back(-sigma * MatrixXd::Identity(kDofs, kDofs));
  }
  const MatrixXd rhs = random_rhs(m, 3, 93);
  const FrontalRun frontal = frontal_solve(m, random_order(m.element_nodes.size(), 94), rhs);
  ASSERT_EQ(frontal.statistics.negative_pivots, 10);
  for (const bool lu : {false, true}) {  // LU: the count from the symmetric part, here K itself
    const SparseRun sparse = sparse_solve(m, rhs, lu);
    EXPECT_LE(relative_error(sparse.x, frontal.x), 1e-12);
    EXPECT_EQ(sparse.negative_pivots, 10);
  }
}

TEST(SparseSolver, UnsymmetricTangentUsesLuAndMatchesTheFrontalSolver) {
  // Unsymmetric parts of 5 % (as the frontal test) and 0.1 % of the element matrices, on a
  // shifted (indefinite) tangent. The solutions agree; the stability count has the parity of
  // det K_ff (from the dense LU), and for the mild asymmetry (the plastic hinge's tangent is
  // of that kind) it is the number of eigenvalues of K_ff with negative real part.
  for (const double asymmetry : {0.05, 0.001}) {
    SCOPED_TRACE(testing::Message() << "asymmetry " << asymmetry);
    Model m = random_frame(10, 12, 51);
    std::mt19937 rng(52);
    for (MatrixXd& k : m.matrices) {
      MatrixXd r(k.rows(), k.cols());
      for (Eigen::Index i = 0; i < r.size(); ++i) r(i) = uniform(rng, -1.0, 1.0);
      k += asymmetry * k.norm() / r.norm() * r;
    }
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(free_free(m), Eigen::EigenvaluesOnly);
    const double sigma = 0.5 * (eig.eigenvalues()(2) + eig.eigenvalues()(3));
    for (int v = 0; v < m.num_nodes; ++v) {
      m.element_nodes.push_back({v});
      m.matrices.push_back(-sigma * MatrixXd::Identity(kDofs, kDofs));
    }
    const MatrixXd kff = free_free(m);
    const Eigen::VectorXcd lambda = kff.eigenvalues();
    const int negative_real = static_cast<int>((lambda.real().array() < 0.0).count());
    const bool negative_determinant = kff.partialPivLu().determinant() < 0.0;
    const MatrixXd rhs = random_rhs(m, 2, 53);
    const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
    const FrontalRun frontal = frontal_solve(m, automatic, rhs);
    const SparseRun sparse = sparse_solve(m, rhs);
    EXPECT_TRUE(sparse.used_lu);
    EXPECT_LE(relative_error(sparse.x, frontal.x), 1e-12);
    EXPECT_EQ(sparse.negative_pivots % 2 == 1, negative_determinant);
    if (asymmetry < 0.01) {
      EXPECT_EQ(sparse.negative_pivots, negative_real);
      EXPECT_EQ(frontal.statistics.negative_pivots, negative_real);
    }
  }
}

TEST(SparseSolver, NodeJoinedOnlyByBarsIsASingularPivotAtItsRotation) {
  const int q = kBarNode;
  const Model m = frame_with_bar_node();
  for (const bool lu : {false, true}) {
    chord::solvers::SparseSolver solver(sparse_method(lu));
    solver.set_topology({kDofs, m.num_nodes, m.element_nodes, identity(m.element_nodes.size())});
    try {
      solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
      ADD_FAILURE() << "no SingularPivot";
    } catch (const chord::SingularPivot& e) {
      EXPECT_EQ(e.node(), q);
      EXPECT_EQ(e.freedom(), 2);
    }
    EXPECT_FALSE(solver.factorized());
  }
}

TEST(SparseSolver, SupernodalCholmodMatchesTheFrontalSolver) {
  using chord::solvers::SparseSolver;
  if (!SparseSolver::has_supernodal()) GTEST_SKIP() << "built without CHOLMOD";
  const auto solve = [](const Model& m, const MatrixXd& rhs, SparseRun& run) {
    SparseSolver solver(SparseSolver::Method::supernodal);
    solver.set_topology({kDofs, m.num_nodes, m.element_nodes, identity(m.element_nodes.size())});
    solver.factorize([&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; }, m.fixed);
    run = SparseRun{rhs, solver.statistics().negative_pivots, solver.used_lu()};
    solver.solve(run.x);
    return solver.used_supernodal();
  };
  // Positive definite: the supernodal LLᵀ, no negative pivots.
  Model m = random_frame(16, 14, 11);
  add_unconnected_nodes(m, 2);
  MatrixXd rhs = random_rhs(m, 3, 111);
  const Order automatic = chord::automatic_order(m.element_nodes, m.num_nodes).order;
  FrontalRun frontal = frontal_solve(m, automatic, rhs);
  SparseRun run;
  EXPECT_TRUE(solve(m, rhs, run));
  EXPECT_EQ(run.negative_pivots, 0);
  EXPECT_LE(relative_error(run.x, frontal.x), 1e-12);
  for (Eigen::Index g = 0; g < rhs.rows(); ++g)
    if (m.fixed[static_cast<std::size_t>(g)]) {
      EXPECT_EQ(run.x.row(g), rhs.row(g));
    }
  // Indefinite (10 negative eigenvalues): the LDLᵀ, its exact count.
  Model shifted = random_frame(30, 7, 91);
  const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(free_free(shifted), Eigen::EigenvaluesOnly);
  const double sigma = 0.5 * (eig.eigenvalues()(9) + eig.eigenvalues()(10));
  for (int v = 0; v < shifted.num_nodes; ++v) {
    shifted.element_nodes.push_back({v});
    shifted.matrices.push_back(-sigma * MatrixXd::Identity(kDofs, kDofs));
  }
  rhs = random_rhs(shifted, 2, 93);
  frontal = frontal_solve(shifted, random_order(shifted.element_nodes.size(), 94), rhs);
  EXPECT_FALSE(solve(shifted, rhs, run));
  EXPECT_EQ(run.negative_pivots, 10);
  EXPECT_LE(relative_error(run.x, frontal.x), 1e-12);
  // A mechanism (a node joined only by bars): the zero pivot named at its rotation.
  const Model bars = frame_with_bar_node();
  const int q = kBarNode;
  try {
    solve(bars, random_rhs(bars, 1, 72), run);
    ADD_FAILURE() << "no SingularPivot";
  } catch (const chord::SingularPivot& e) {
    EXPECT_EQ(e.node(), q);
    EXPECT_EQ(e.freedom(), 2);
  }
}

TEST(SparseSolver, RefactorizeWithNewSupportsAndTopology) {
  // Newton iterations (new matrices), a new support (pattern rebuilt), then a subdivided
  // topology (a node added in the middle of element 0): each time the frontal solution.
  Model m = random_frame(7, 6, 91);
  chord::solvers::SparseSolver solver(chord::solvers::SparseSolver::Method::automatic);
  const auto matrices = [&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; };
  for (int pass = 0; pass < 4; ++pass) {
    SCOPED_TRACE(testing::Message() << "pass " << pass);
    if (pass == 1)
      for (MatrixXd& k : m.matrices) k *= 1.7;
    if (pass == 2) m.fixed[static_cast<std::size_t>(kDofs * 30 + 1)] = true;
    if (pass == 3) {
      const int a = m.element_nodes[0][0], b = m.element_nodes[0][1];
      const Vector2d mid =
          0.5 * (m.xy[static_cast<std::size_t>(a)] + m.xy[static_cast<std::size_t>(b)]);
      m.xy.push_back(mid);
      const int c = m.num_nodes++;
      for (int j = 0; j < kDofs; ++j) m.fixed.push_back(false);
      m.element_nodes[0] = {a, c};
      m.matrices[0] = beam_stiffness(m.xy[static_cast<std::size_t>(a)], mid, 2e3, 1e2);
      m.element_nodes.push_back({c, b});
      m.matrices.push_back(beam_stiffness(mid, m.xy[static_cast<std::size_t>(b)], 2e3, 1e2));
    }
    if (pass == 0 || pass == 3)
      solver.set_topology({kDofs, m.num_nodes, m.element_nodes, identity(m.element_nodes.size())});
    solver.factorize(matrices, m.fixed);
    const MatrixXd rhs = random_rhs(m, 2, 92 + static_cast<std::uint32_t>(pass));
    MatrixXd x = rhs;
    solver.solve(x);
    const Order order = chord::automatic_order(m.element_nodes, m.num_nodes).order;
    EXPECT_LE(relative_error(x, frontal_solve(m, order, rhs).x), 1e-12);
    MatrixXd again = rhs;
    solver.solve(again);
    EXPECT_EQ(again, x);
  }
}

// Solution refinement (solution_refinement.hpp): double-double residuals from the element
// matrices make the solution independent of the factorization that produced it.
struct RefinedRun {
  MatrixXd raw, refined;
};

RefinedRun refined_solve(chord::LinearSolver& solver, const Model& m, const Order& order,
                         const MatrixXd& rhs) {
  const chord::SolverTopology topology{kDofs, m.num_nodes, m.element_nodes, order};
  solver.set_topology(topology);
  const auto matrix = [&m](std::size_t e) -> const MatrixXd& { return m.matrices[e]; };
  solver.factorize(matrix, m.fixed);
  RefinedRun run{rhs, rhs};
  solver.solve(run.raw);
  run.refined = run.raw;
  chord::SolutionRefinement refinement;
  refinement.set_topology(topology);
  refinement.refine(solver, matrix, m.fixed, rhs, run.refined);
  return run;
}

/// The factorizations of the same system: frontal in the automatic and in a random element
/// order, sparse LDLᵀ, sparse LU, and CHOLMOD's supernodal LLᵀ where built.
std::vector<RefinedRun> all_solvers(const Model& m, const MatrixXd& rhs, std::uint32_t seed) {
  std::vector<RefinedRun> runs;
  const std::size_t ne = m.element_nodes.size();
  for (const Order& order :
       {chord::automatic_order(m.element_nodes, m.num_nodes).order, random_order(ne, seed)}) {
    chord::FrontalSolver frontal;
    runs.push_back(refined_solve(frontal, m, order, rhs));
  }
  for (const bool lu : {false, true}) {
    chord::solvers::SparseSolver sparse(sparse_method(lu));
    runs.push_back(refined_solve(sparse, m, identity(ne), rhs));
  }
  if (chord::solvers::SparseSolver::has_supernodal()) {
    chord::solvers::SparseSolver cholmod(chord::solvers::SparseSolver::Method::supernodal);
    runs.push_back(refined_solve(cholmod, m, identity(ne), rhs));
  }
  return runs;
}

TEST(SolutionRefinement, EverySolverGivesTheSameBits) {
  for (const std::uint32_t seed : {21u, 22u, 23u}) {
    SCOPED_TRACE(testing::Message() << "seed " << seed);
    Model m = random_frame(16, 14, seed);
    add_unconnected_nodes(m, 2);
    const MatrixXd rhs = random_rhs(m, 3, seed + 100);
    const std::vector<RefinedRun> runs = all_solvers(m, rhs, seed + 200);
    int raw_differences = 0;
    for (std::size_t k = 1; k < runs.size(); ++k) {
      if (runs[k].raw != runs[0].raw) ++raw_differences;
      EXPECT_TRUE(runs[k].refined == runs[0].refined) << "factorization " << k;
    }
    // The factorizations themselves round differently (so the test means something).
    EXPECT_GT(raw_differences, 0);
    EXPECT_LE(relative_error(runs[0].refined, runs[0].raw), 1e-12);
  }
}

TEST(SolutionRefinement, RecoversAnExactlyRepresentableSolution) {
  // Integer element matrices (the frame's, x 8, rounded) and a solution of multiples of
  // 1/64: b = K·x is exact in double, so the exact solution of the system is x itself and the
  // refined solutions must be x, bit for bit; the unrefined ones are off by round-off.
  Model m = random_frame(12, 10, 31);
  add_unconnected_nodes(m, 2);
  for (MatrixXd& k : m.matrices) k = (8.0 * k).array().round().matrix();
  std::mt19937 rng(32);
  const std::vector<bool> used = in_system(m);
  MatrixXd x(m.num_nodes * kDofs, 2);
  for (Eigen::Index g = 0; g < x.rows(); ++g)
    for (Eigen::Index c = 0; c < 2; ++c) {
      const auto ug = static_cast<std::size_t>(g);
      x(g, c) = used[ug] || m.fixed[ug]
                    ? static_cast<double>(static_cast<int>(rng() % 2001) - 1000) / 64.0
                    : 0.0;
    }
  MatrixXd b = assemble_dense(m) * x;
  for (Eigen::Index g = 0; g < x.rows(); ++g)
    if (m.fixed[static_cast<std::size_t>(g)]) b.row(g) = x.row(g);
  int inexact = 0;
  for (const RefinedRun& run : all_solvers(m, b, 33)) {
    if (run.raw != x) ++inexact;
    EXPECT_TRUE(run.refined == x) << (run.refined - x).cwiseAbs().maxCoeff();
  }
  EXPECT_GT(inexact, 0);
}

}  // namespace
