/// Element state determination per second (issue 12): one trial (forces and tangent, in
/// global coordinates, through the chord transformations) of a quartic 2D/3D element and of
/// the elasto-plastic cubic element with N monitoring points per Gauss section (bilinear
/// steel, displacements that yield the section), repeated from the same committed state.
#include <benchmark/benchmark.h>

#include <Eigen/Dense>
#include <chord/element.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/cubic3d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_cubic/cubic_plastic.hpp>
#include <chord_materials/bilinear_material.hpp>
#include <chord_sections/section_types.hpp>
#include <memory>
#include <vector>

namespace {

constexpr double E = 210000.0, G = 81000.0, L = 4000.0;  // N, mm
const Eigen::Vector2d kA2(0.0, 0.0), kB2(L, 0.0);
const Eigen::Vector3d kA3(0.0, 0.0, 0.0), kB3(L, 0.0, 0.0), kUp(0.0, 0.0, 1.0);

chord::sections::GeometricSection i_beam() {
  return chord::sections::GeometricSection(
      chord::sections::Shape::i_section, {200.0, 15.0, 320.0, 10.0},
      std::make_unique<chord::materials::BilinearMaterial>(E, 355.0, 0.01, G));
}

/// Repeated trials of `element` at displacements `u` (total and increment alike: from the
/// initial, committed state).
void run(benchmark::State& state, chord::Element& element, const Eigen::VectorXd& u) {
  chord::ElementResponse response;
  for (auto _ : state) {
    element.compute(chord::ElementTrial{u, u, nullptr, true}, response);
    benchmark::DoNotOptimize(response.stiffness.data());
  }
  state.counters["per_second"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

// End rotations of 0.02 and 0.01 rad, a shortening of 2 mm and a sway of 20 mm: well past
// first yield of the I-section for the cubic element.
Eigen::VectorXd displacements(int dim) {
  Eigen::VectorXd u = Eigen::VectorXd::Zero(dim == 2 ? 6 : 12);
  if (dim == 2) {
    u << 0.0, 0.0, 0.02, -2.0, 20.0, -0.01;
  } else {
    u << 0.0, 0.0, 0.0, 0.0, -0.005, 0.02, -2.0, 20.0, 10.0, 0.001, 0.004, -0.01;
  }
  return u;
}

void BM_Quartic2d(benchmark::State& state) {
  chord::beam::BeamElement2d<chord::beam::Quartic2d> element(
      {0, 1}, chord::beam::Chord2d(kA2, kB2), chord::beam::Quartic2d({E * 8.0e3, E * 2.0e8}, L));
  run(state, element, displacements(2));
}

void BM_Quartic3d(benchmark::State& state) {
  chord::beam::BeamElement3d<chord::beam::Quartic3d> element(
      {0, 1}, chord::beam::Chord3d(kA3, kB3, kUp),
      chord::beam::Quartic3d({E * 8.0e3, E * 2.0e7, E * 2.0e8, G * 5.0e5}, L));
  run(state, element, displacements(3));
}

/// The elastic 3D cubic (cubic3d.hpp): the 3D chord transformation around the cheapest law.
void BM_ElasticCubic3d(benchmark::State& state) {
  chord::beam::BeamElement3d<chord::beam::Cubic3d> element(
      {0, 1}, chord::beam::Chord3d(kA3, kB3, kUp),
      chord::beam::Cubic3d({E * 8.0e3, E * 2.0e7, E * 2.0e8, G * 5.0e5}, L));
  run(state, element, displacements(3));
}

/// The 3D chord transformation alone (Chord3d::evaluate with second derivatives, and the
/// global forces and tangent of fixed chord forces and tangent).
void BM_Chord3d(benchmark::State& state) {
  chord::beam::Chord3d chord(kA3, kB3, kUp);
  const chord::beam::Vector12d u = displacements(3);
  chord::beam::Vector6d f;
  f << 1.0e6, -2.0e6, 3.0e5, 4.0e6, -1.0e4, 2.0e5;
  const chord::beam::Matrix6d k = chord::beam::Matrix6d::Identity() * 1.0e7;
  for (auto _ : state) {
    const chord::beam::Chord3dState& st = chord.trial(u, true);
    chord::beam::Matrix12d K = st.global_tangent(f, k);
    benchmark::DoNotOptimize(K.data());
  }
  state.counters["per_second"] =
      benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}

/// Argument: monitoring points per Gauss section.
void BM_Cubic2d(benchmark::State& state) {
  const auto section = i_beam();
  const auto material = section.material();
  chord::beam::BeamElement2d<chord::cubic::CubicPlastic2d> element(
      {0, 1}, chord::beam::Chord2d(kA2, kB2),
      chord::cubic::CubicPlastic2d(section.monitoring_points(2, static_cast<int>(state.range(0))),
                                   *material, L));
  run(state, element, displacements(2));
  state.counters["points"] = static_cast<double>(state.range(0));
}

void BM_Cubic3d(benchmark::State& state) {
  const auto section = i_beam();
  const auto material = section.material();
  const auto points = section.monitoring_points(3, static_cast<int>(state.range(0)));
  chord::beam::BeamElement3d<chord::cubic::CubicPlastic3d> element(
      {0, 1}, chord::beam::Chord3d(kA3, kB3, kUp),
      chord::cubic::CubicPlastic3d(points, *material, L, G * 5.0e5));
  run(state, element, displacements(3));
  state.counters["points"] = static_cast<double>(points.size());
}

BENCHMARK(BM_Quartic2d);
BENCHMARK(BM_Quartic3d);
BENCHMARK(BM_ElasticCubic3d);
BENCHMARK(BM_Chord3d);
BENCHMARK(BM_Cubic2d)->Arg(10)->Arg(20)->Arg(50);
BENCHMARK(BM_Cubic3d)->Arg(10)->Arg(20)->Arg(50);

}  // namespace

BENCHMARK_MAIN();
