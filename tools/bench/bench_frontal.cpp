/// Frontal factorization rate against Eigen's dense LLT at the same front width (issue 12).
///
/// Model: a regular mesh of nodes, `width` columns by `length` rows, joined by two-node
/// elements along the rows and the columns (a wide frame), each element matrix a random
/// symmetric positive definite 2d x 2d block (d freedoms per node); elements in row order,
/// so the front is about width + 1 nodes. Flops of the frontal elimination: each node's
/// elimination with a freedoms left in the front costs 2 a^2 d (the Schur update, full, not
/// symmetric) + lower-order terms; counted from the elimination schedule. LLT of n x n:
/// n^3/3. Counters: GFLOPS (rate by each one's own count), front (freedoms).
#include <benchmark/benchmark.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <chord/core/frontal_solver.hpp>
#include <cstddef>
#include <random>
#include <vector>

namespace {

struct Mesh {
  chord::FrontalTopology topology;
  std::vector<Eigen::MatrixXd> matrices;
  double flops = 0.0;
  int front = 0;  // freedoms
};

Mesh make_mesh(int width, int length, int d) {
  Mesh m;
  m.topology.dofs_per_node = d;
  m.topology.num_nodes = width * length;
  std::mt19937 rng(7);
  std::normal_distribution<double> normal;
  const auto node = [width](int row, int col) { return row * width + col; };
  for (int row = 0; row < length; ++row) {
    for (int col = 0; col < width; ++col) {
      if (col + 1 < width) m.topology.element_nodes.push_back({node(row, col), node(row, col + 1)});
      if (row + 1 < length)
        m.topology.element_nodes.push_back({node(row, col), node(row + 1, col)});
    }
  }
  for (std::size_t e = 0; e < m.topology.element_nodes.size(); ++e) {
    m.topology.order.push_back(e);
    Eigen::MatrixXd b(2 * d, 2 * d);
    for (int i = 0; i < 2 * d; ++i)
      for (int j = 0; j < 2 * d; ++j) b(i, j) = normal(rng);
    m.matrices.push_back(b * b.transpose() + 2.0 * d * Eigen::MatrixXd::Identity(2 * d, 2 * d));
  }
  // Flops from the schedule of one-node elimination (the front of the order).
  std::vector<int> last(static_cast<std::size_t>(m.topology.num_nodes), -1);
  for (std::size_t t = 0; t < m.topology.order.size(); ++t)
    for (int v : m.topology.element_nodes[t])
      last[static_cast<std::size_t>(v)] = static_cast<int>(t);
  std::vector<bool> in(static_cast<std::size_t>(m.topology.num_nodes), false);
  int front = 0, widest = 0;
  for (std::size_t t = 0; t < m.topology.order.size(); ++t) {
    for (int v : m.topology.element_nodes[t])
      if (!in[static_cast<std::size_t>(v)]) in[static_cast<std::size_t>(v)] = true, ++front;
    widest = std::max(widest, front);
    for (int v : m.topology.element_nodes[t]) {
      if (last[static_cast<std::size_t>(v)] == static_cast<int>(t) &&
          in[static_cast<std::size_t>(v)]) {
        in[static_cast<std::size_t>(v)] = false;
        --front;
        const double a = static_cast<double>(front) * d;
        m.flops += 2.0 * a * a * d + 2.0 * a * d * d + 2.0 * d * d * d / 3.0;
      }
    }
  }
  m.front = widest * d;
  return m;
}

/// Rows of the mesh: enough for a steady front, few enough to keep the factors near 200 MB.
int rows_for(int width, int d) {
  const double bytes_per_row = 16.0 * width * (width * d) * d;
  return std::clamp(static_cast<int>(2.0e8 / bytes_per_row), 6, 4 * width + 20);
}

/// Arguments: front width in nodes, freedoms per node.
void BM_FrontalFactorize(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int d = static_cast<int>(state.range(1));
  const Mesh mesh = make_mesh(width, rows_for(width, d), d);
  chord::FrontalSolver solver;
  solver.set_topology(mesh.topology);
  const std::vector<bool> fixed(static_cast<std::size_t>(mesh.topology.num_nodes * d), false);
  const auto element = [&mesh](std::size_t e) -> const Eigen::MatrixXd& {
    return mesh.matrices[e];
  };
  solver.factorize(element, fixed);  // as in an analysis: later factorizations reuse memory
  for (auto _ : state) {
    solver.factorize(element, fixed);
    benchmark::ClobberMemory();
  }
  state.counters["front"] = mesh.front;
  state.counters["GFLOPS"] =
      benchmark::Counter(mesh.flops * 1e-9, benchmark::Counter::kIsIterationInvariantRate);
}

/// Dense Cholesky (Eigen LLT) of an n x n SPD matrix, n = the same front in freedoms.
void BM_EigenDenseLLT(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0) * state.range(1));
  std::mt19937 rng(11);
  std::normal_distribution<double> normal;
  Eigen::MatrixXd b(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) b(i, j) = normal(rng);
  const Eigen::MatrixXd a = b * b.transpose() + n * Eigen::MatrixXd::Identity(n, n);
  Eigen::LLT<Eigen::MatrixXd> llt(n);
  for (auto _ : state) {
    llt.compute(a);
    benchmark::DoNotOptimize(llt.matrixLLT().data());
  }
  state.counters["front"] = n;
  state.counters["GFLOPS"] = benchmark::Counter(static_cast<double>(n) * n * n / 3.0 * 1e-9,
                                                benchmark::Counter::kIsIterationInvariantRate);
}

/// Solve (forward and back substitution) with the stored factors, one right-hand side.
void BM_FrontalSolve(benchmark::State& state) {
  const int width = static_cast<int>(state.range(0));
  const int d = static_cast<int>(state.range(1));
  const Mesh mesh = make_mesh(width, rows_for(width, d), d);
  chord::FrontalSolver solver;
  solver.set_topology(mesh.topology);
  const std::vector<bool> fixed(static_cast<std::size_t>(mesh.topology.num_nodes * d), false);
  solver.factorize([&mesh](std::size_t e) -> const Eigen::MatrixXd& { return mesh.matrices[e]; },
                   fixed);
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Ones(mesh.topology.num_nodes * d, 1);
  for (auto _ : state) {
    rhs.setOnes();
    solver.solve(rhs);
    benchmark::DoNotOptimize(rhs.data());
  }
  state.counters["front"] = mesh.front;
}

void fronts(benchmark::internal::Benchmark* b) {
  for (int d : {3, 6})
    for (int nodes : {10, 20, 40, 80, 160})
      if (nodes * d <= 960) b->Args({nodes, d});
}

BENCHMARK(BM_FrontalFactorize)->Apply(fronts)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenDenseLLT)->Apply(fronts)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FrontalSolve)->Apply(fronts)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
