// The elasto-plastic cubic element (thesis 3.3, eq. 3.32-3.48): elastic limit against the
// elastic cubic formulation (chord_beam's Cubic2d and an independent 3D energy), chord and
// global tangents against finite differences at plastic states, commit/revert, and the
// fully plastic section resultants.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/cubic3d.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <chord_cubic/cubic_plastic.hpp>
#include <chord_materials/bilinear_material.hpp>
#include <chord_materials/elastic_material.hpp>
#include <chord_materials/multisurface_material.hpp>
#include <chord_sections/section_types.hpp>

namespace {

using chord::MonitoringPoint;
using chord::UniaxialMaterial;
using chord::beam::BeamElement2d;
using chord::beam::BeamElement3d;
using chord::beam::Chord2d;
using chord::beam::Chord3d;
using chord::beam::Cubic2d;
using chord::beam::Cubic3d;
using chord::beam::Matrix12d;
using chord::beam::Matrix6d;
using chord::beam::Vector12d;
using chord::beam::Vector6d;
using chord::cubic::CubicPlastic2d;
using chord::cubic::CubicPlastic3d;
using chord::materials::BilinearMaterial;
using chord::materials::ElasticMaterial;
using chord::materials::MultisurfaceCurves;
using chord::materials::MultisurfaceMaterial;
using chord::sections::GeometricSection;
using chord::sections::Shape;
using Eigen::Vector3d;

constexpr double E = 210000.0;  // N/mm^2
constexpr double G = 81000.0;

template <class A, class B>
double rel_err(const A& a, const B& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

GeometricSection rectangle(std::unique_ptr<UniaxialMaterial> m, double b = 50.0, double d = 100.0) {
  return GeometricSection(Shape::rectangular, {b, d}, std::move(m));
}
GeometricSection tube(std::unique_ptr<UniaxialMaterial> m) {
  return GeometricSection(Shape::circular_hollow, {114.3, 6.0}, std::move(m));
}
GeometricSection i_beam(std::unique_ptr<UniaxialMaterial> m) {
  return GeometricSection(Shape::i_section, {200.0, 15.0, 320.0, 10.0}, std::move(m));
}
std::unique_ptr<UniaxialMaterial> elastic() { return std::make_unique<ElasticMaterial>(E, G); }
std::unique_ptr<UniaxialMaterial> bilinear(double mu) {
  return std::make_unique<BilinearMaterial>(E, 450.0, mu, G);
}
std::unique_ptr<UniaxialMaterial> multisurface() {
  auto c = std::make_shared<MultisurfaceCurves>();
  c->virgin = chord::materials::PiecewiseCubicCurve(chord::materials::default_virgin_curve());
  c->cyclic = chord::materials::PiecewiseCubicCurve(chord::materials::default_cyclic_curve());
  c->weighting = chord::materials::PiecewiseCubicCurve(chord::materials::default_weighting_curve());
  return std::make_unique<MultisurfaceMaterial>(E, G, c, 1e-8);
}

/// Σ a·f(point) over a list of monitoring points.
template <class F>
double integrate(const std::vector<MonitoringPoint>& pts, F f) {
  double s = 0.0;
  for (const MonitoringPoint& p : pts) s += p.area * f(p);
  return s;
}

// ------------------------------------------------------------------ elastic limit, 2D

// With an elastic material the Gauss integration is exact along the element (quadratic
// integrands, eq. 3.36) and the section sums give EA and E·Σa·y² (the rectangle's layers:
// E·I(1 − 1/n²); eq. 3.43, 3.48 with E_m = E). So the chord forces and tangent must equal the
// elastic cubic (Cubic2d, Jennings 1968) with those rigidities, to rounding.
TEST(CubicPlastic, ElasticRectangleEqualsElasticCubicWithIntegratedRigidity) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_f = 0.0, worst_k = 0.0;
  for (int n : {2, 7, 20}) {
    const GeometricSection s = rectangle(elastic());
    const std::vector<MonitoringPoint> pts = s.monitoring_points(2, n);
    const double A = integrate(pts, [](auto&) { return 1.0; });
    const double I = integrate(pts, [](auto& p) { return p.y * p.y; });
    EXPECT_NEAR(A / s.properties().A, 1.0, 1e-14);
    EXPECT_NEAR(I / (s.properties().Iz * (1.0 - 1.0 / (n * n))), 1.0, 1e-13);  // midpoint rule
    const double L = 400.0;
    CubicPlastic2d law(pts, *s.material(), L);
    const Cubic2d reference({E * A, E * I}, L);
    for (int k = 0; k < 10; ++k) {
      const Vector3d q(0.05 * unit(rng), 0.05 * unit(rng), 2e-3 * L * unit(rng));
      const auto r = law.compute(q);
      const auto e = reference.compute(q);
      worst_f = std::max(worst_f, rel_err(r.force, e.force));
      worst_k = std::max(worst_k, rel_err(r.tangent, e.tangent));
      if (k % 3 == 0) law.commit();  // incremental strains from any committed state
    }
  }
  std::printf("[ measured ] elastic cubic (rectangle, integrated EI): force %.2e, tangent %.2e\n",
              worst_f, worst_k);
  EXPECT_LT(worst_f, 1e-10);
  EXPECT_LT(worst_k, 1e-10);
}

// The circular hollow section's ring points make Σa·y² = I exactly (section_geometry.hpp),
// so here the reference uses the section's own elastic resultants.
TEST(CubicPlastic, ElasticTubeEqualsElasticCubicExactly) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const GeometricSection s = tube(elastic());
  const chord::ElasticResultants r = s.elastic();
  double worst = 0.0;
  for (int n : {4, 9, 24}) {
    const double L = 700.0;
    CubicPlastic2d law(s.monitoring_points(2, n), *s.material(), L);
    const Cubic2d reference({r.E * r.A, r.E * r.Iz}, L);
    for (int k = 0; k < 10; ++k) {
      const Vector3d q(0.05 * unit(rng), 0.05 * unit(rng), 2e-3 * L * unit(rng));
      const auto a = law.compute(q);
      const auto b = reference.compute(q);
      worst = std::max({worst, rel_err(a.force, b.force), rel_err(a.tangent, b.tangent)});
      law.commit();
    }
  }
  std::printf("[ measured ] elastic cubic (tube, exact I): %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
}

// Through the 2D chord transformations (BeamElement2d) the global response matches too.
TEST(CubicPlastic, ElasticTubeGlobalResponseEqualsElasticCubicElement) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const GeometricSection s = tube(elastic());
  const chord::ElasticResultants r = s.elastic();
  const Chord2d chord(Eigen::Vector2d(10.0, 20.0), Eigen::Vector2d(600.0, 330.0));
  BeamElement2d<CubicPlastic2d> plastic(
      {0, 1}, chord, CubicPlastic2d(s.monitoring_points(2, 16), *s.material(), chord.length()));
  BeamElement2d<Cubic2d> reference({0, 1}, chord, Cubic2d({r.E * r.A, r.E * r.Iz}, chord.length()));
  double worst = 0.0;
  for (int k = 0; k < 12; ++k) {
    Vector6d u;
    for (int j = 0; j < 6; ++j) u(j) = (j % 3 == 2 ? 0.3 : 40.0) * unit(rng);
    Vector6d fa, fb;
    Matrix6d ka, kb;
    plastic.compute_global(u, true, fa, &ka);
    reference.compute_global(u, true, fb, &kb);
    worst = std::max({worst, rel_err(fa, fb), rel_err(ka, kb)});
    plastic.commit();
    reference.commit();
  }
  std::printf("[ measured ] elastic cubic global (tube): %.2e\n", worst);
  EXPECT_LT(worst, 1e-10);
}

// ------------------------------------------------------------------ elastic limit, 3D

// Independent 3D elastic cubic: per plane the Jennings cubic (EIz for θ·y, EIy for θ·z),
// a common axial strain with the bowing of both planes (eq. 3.35.a), T = GJ/L·φ.
struct Elastic3dReference {
  double EA, EIy, EIz, GJ, L;
  Vector6d force(const Vector6d& q) const {
    const double bow_y = (2 * q(0) * q(0) + 2 * q(2) * q(2) - q(0) * q(2)) / 30.0;
    const double bow_z = (2 * q(1) * q(1) + 2 * q(3) * q(3) - q(1) * q(3)) / 30.0;
    const double F = EA * (q(4) / L + bow_y + bow_z);
    Vector6d f;
    f(0) = EIz / L * (4 * q(0) + 2 * q(2)) + F * L * (4 * q(0) - q(2)) / 30.0;
    f(2) = EIz / L * (2 * q(0) + 4 * q(2)) + F * L * (4 * q(2) - q(0)) / 30.0;
    f(1) = EIy / L * (4 * q(1) + 2 * q(3)) + F * L * (4 * q(1) - q(3)) / 30.0;
    f(3) = EIy / L * (2 * q(1) + 4 * q(3)) + F * L * (4 * q(3) - q(1)) / 30.0;
    f(4) = F;
    f(5) = GJ / L * q(5);
    return f;
  }
};

// Also against chord_beam's elastic 3D cubic (Cubic3d, the `cubic_elastic` law) with the
// integrated rigidities: forces and tangent to rounding.
TEST(CubicPlastic, Elastic3dEqualsIndependentElasticCubic) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst_f = 0.0, worst_k = 0.0, worst_cubic3d = 0.0;
  for (int which = 0; which < 3; ++which) {
    const GeometricSection s = which == 0   ? tube(elastic())
                               : which == 1 ? rectangle(elastic(), 60, 90)
                                            : i_beam(elastic());
    const std::vector<MonitoringPoint> pts = s.monitoring_points(3, 24);
    const double L = 500.0, GJ = G * s.properties().J;
    const Elastic3dReference ref{E * integrate(pts, [](auto&) { return 1.0; }),
                                 E * integrate(pts, [](auto& p) { return p.z * p.z; }),
                                 E * integrate(pts, [](auto& p) { return p.y * p.y; }), GJ, L};
    if (which == 0) {  // the ring is exact in 3D too
      EXPECT_NEAR(ref.EIy / (E * s.properties().Iy), 1.0, 1e-13);
      EXPECT_NEAR(ref.EIz / (E * s.properties().Iz), 1.0, 1e-13);
    }
    CubicPlastic3d law(pts, *s.material(), L, GJ);
    const Cubic3d cubic3d({ref.EA, ref.EIy, ref.EIz, GJ}, L);
    for (int k = 0; k < 10; ++k) {
      Vector6d q;
      for (int j = 0; j < 4; ++j) q(j) = 0.05 * unit(rng);
      q(4) = 2e-3 * L * unit(rng);
      q(5) = 0.1 * unit(rng);
      const auto r = law.compute(q);
      worst_f = std::max(worst_f, rel_err(r.force, ref.force(q)));
      const auto c = cubic3d.compute(q);
      worst_cubic3d =
          std::max({worst_cubic3d, rel_err(r.force, c.force), rel_err(r.tangent, c.tangent)});
      Matrix6d fd;  // the reference force is a quadratic-cubic polynomial: FD is accurate
      for (int j = 0; j < 6; ++j) {
        const double h = 1e-6 * (j == 4 ? L : 1.0);
        Vector6d p = q, m = q;
        p(j) += h;
        m(j) -= h;
        fd.col(j) = (ref.force(p) - ref.force(m)) / (2 * h);
      }
      worst_k = std::max(worst_k, rel_err(r.tangent, fd));
      law.commit();
    }
  }
  std::printf(
      "[ measured ] elastic 3D cubic: force %.2e, tangent vs FD of reference %.2e, "
      "vs Cubic3d %.2e\n",
      worst_f, worst_k, worst_cubic3d);
  EXPECT_LT(worst_f, 1e-10);
  EXPECT_LT(worst_cubic3d, 1e-10);
  EXPECT_LT(worst_k, 1e-7);
}

// ------------------------------------------------------------- tangent at plastic states

/// Central-difference check of a Jacobian, column by column, skipping a column when its
/// forward and backward differences disagree (a monitoring point crossing a yield kink
/// inside ±h: the response is only piecewise smooth). Returns the worst relative error.
template <int N, class Fn>
double fd_check(const Eigen::Matrix<double, N, N>& K, const Eigen::Matrix<double, N, 1>& x,
                const Eigen::Matrix<double, N, 1>& scale, Fn force, int& checked, int& skipped) {
  using V = Eigen::Matrix<double, N, 1>;
  const V f0 = force(x);
  double worst = 0.0;
  const double norm = K.cwiseAbs().maxCoeff();
  for (int j = 0; j < N; ++j) {
    const double h = 1e-7 * scale(j);
    V p = x, m = x;
    p(j) += h;
    m(j) -= h;
    const V fp = force(p), fm = force(m);
    const V forward = (fp - f0) / h, backward = (f0 - fm) / h;
    if ((forward - backward).cwiseAbs().maxCoeff() > 1e-3 * norm) {
      ++skipped;
      continue;
    }
    ++checked;
    worst = std::max(worst, ((fp - fm) / (2 * h) - K.col(j)).cwiseAbs().maxCoeff() / norm);
  }
  return worst;
}

// A cyclic path through plasticity (bending both ways with axial load), then trial states
// around it: the chord tangent (eq. 3.46-3.48) must be the derivative of the chord forces.
TEST(CubicPlastic, ChordTangentMatchesFiniteDifferencesAtPlasticStates2d) {
  const double L = 300.0;
  const double ky = 2 * 450.0 / E / 100.0;  // yield curvature of the 100-deep rectangle
  struct Case {
    const char* name;
    std::unique_ptr<UniaxialMaterial> material;
    bool i_section;
  };
  Case cases[] = {{"bilinear mu=0, rectangle", bilinear(0.0), false},
                  {"bilinear mu=0.018, rectangle", bilinear(0.018), false},
                  {"multisurface, rectangle", multisurface(), false},
                  {"bilinear mu=0.018, I-section", bilinear(0.018), true}};
  for (Case& c : cases) {
    const GeometricSection s =
        c.i_section ? i_beam(std::move(c.material)) : rectangle(std::move(c.material));
    CubicPlastic2d law(s.monitoring_points(2, 20), *s.material(), L);
    int checked = 0, skipped = 0;
    double worst = 0.0, max_yielded = 0.0;
    // Curvature amplitude: θ ~ κ·L/2; up to 6 yield curvatures, reversing.
    const double t = ky * L;
    const double path[][3] = {
        {1.5 * t, 0.5 * t, 0.2}, {3 * t, 2 * t, 0.4},   {6 * t, 4 * t, 0.3}, {2 * t, 1 * t, 0.0},
        {-3 * t, -2 * t, -0.3},  {-6 * t, -5 * t, 0.2}, {0, 0, 0.1},         {4 * t, 3 * t, -0.5}};
    for (const auto& p : path) {
      const Vector3d q(p[0], p[1], p[2]);
      law.compute(q, false);
      law.commit();
      max_yielded = std::max(max_yielded, law.yielded_fraction());
      // Trial states near the committed one and further along.
      for (double step : {0.1, 0.5}) {
        const Vector3d qt = q + step * Vector3d(t, 0.6 * t, 0.05);
        const auto r = law.compute(qt);
        const Vector3d scale(t, t, 1.0);
        worst = std::max(worst, fd_check<3>(
                                    r.tangent, qt, scale,
                                    [&](const Vector3d& x) { return law.compute(x, false).force; },
                                    checked, skipped));
      }
      law.revert();
    }
    std::printf(
        "[ measured ] chord tangent vs FD (%s): %.2e over %d columns (%d skipped at a "
        "kink), yielded fraction up to %.2f\n",
        c.name, worst, checked, skipped, max_yielded);
    EXPECT_GT(max_yielded, 0.5);
    EXPECT_GE(checked, 40);
    EXPECT_LT(worst, 1e-5) << c.name;
  }
}

// 3D: the whole element (chord_beam's BeamElement3d: Chord3d around CubicPlastic3d) at biaxial
// plastic states with twist and finite rotations: global tangent T·k·Tᵀ + Σf·G (eq. 2.14) against
// FD.
TEST(CubicPlastic, GlobalTangentMatchesFiniteDifferencesAtPlasticStates3d) {
  const double L = 400.0;
  for (int which = 0; which < 2; ++which) {
    const GeometricSection s = which == 0 ? i_beam(bilinear(0.018)) : tube(multisurface());
    const std::vector<MonitoringPoint> pts = s.monitoring_points(3, 24);
    BeamElement3d<CubicPlastic3d> el(
        {0, 1}, Chord3d(Vector3d(0, 0, 0), Vector3d(L * 0.6, L * 0.8, 0), Vector3d(0, 0, 1)),
        CubicPlastic3d(pts, *s.material(), L, G * s.properties().J));
    auto global = [&](const Vector12d& v, Matrix12d* k) {
      Vector12d f;
      el.compute_increment(v, k != nullptr, f, k);
      return f;
    };
    const Vector3d x = Vector3d(0.6, 0.8, 0), y = Vector3d(0, 0, 1), z = x.cross(y);
    int checked = 0, skipped = 0;
    double worst = 0.0;
    // Increments: end rotations about local z and y (both planes bend), a twist, and a
    // rigid rotation of the whole element, committed step by step.
    for (int stepno = 0; stepno < 6; ++stepno) {
      const double a = 0.01 * (stepno < 4 ? 1.0 : -2.0);
      Vector12d u = Vector12d::Zero();
      u.segment<3>(3) = a * z + 0.6 * a * y + 0.2 * a * x;
      u.segment<3>(9) = -0.5 * a * z - 0.8 * a * y - 0.1 * a * x;
      u.segment<3>(6) = 0.05 * L * a * x + 0.3 * L * a * y;
      Matrix12d k;
      global(u, &k);
      Vector12d scale;
      for (int j = 0; j < 12; ++j) scale(j) = j % 6 < 3 ? L * 0.01 : 0.01;
      worst =
          std::max(worst, fd_check<12>(
                              k, u, scale, [&](const Vector12d& v) { return global(v, nullptr); },
                              checked, skipped));
      global(u, nullptr);
      el.commit();
    }
    std::printf(
        "[ measured ] 3D global tangent vs FD (%s): %.2e over %d columns (%d skipped), "
        "yielded fraction %.2f\n",
        which == 0 ? "I-section bilinear" : "tube multisurface", worst, checked, skipped,
        el.local().yielded_fraction());
    EXPECT_GT(el.local().yielded_fraction(), 0.2);
    EXPECT_GE(checked, 60);
    EXPECT_LT(worst, 1e-5);
  }
}

// ------------------------------------------------------------------ commit and revert

TEST(CubicPlastic, TrialsStartFromTheCommittedStateAndRevertRestoresIt) {
  const double L = 300.0, t = 2 * 450.0 / E / 100.0 * L;
  const GeometricSection s = rectangle(bilinear(0.0));
  CubicPlastic2d law(s.monitoring_points(2, 20), *s.material(), L);
  const Vector3d q1(4 * t, 3 * t, 0.1), q2(8 * t, 6 * t, 0.2);
  const Vector3d f1 = law.compute(q1).force;
  law.commit();
  const double y1 = law.yielded_fraction();
  EXPECT_GT(y1, 0.3);
  EXPECT_LT(y1, 1.0);
  // Re-evaluating the committed q: zero strain increments, the same forces exactly.
  EXPECT_EQ(law.compute(q1).force, f1);
  // A trial further on, then back without revert: trials start from the committed state.
  const Vector3d f2 = law.compute(q2).force;
  EXPECT_EQ(law.compute(q1).force, f1);
  // Trial then revert: nothing committed changed.
  law.compute(q2);
  law.revert();
  EXPECT_EQ(law.yielded_fraction(), y1);
  EXPECT_EQ(law.compute(q1).force, f1);
  law.revert();
  // Committing q2 and stepping back a little unloads elastically (a curvature change below
  // 2 yield curvatures): no point is yielded any more, and the forces differ from those of
  // the monotonic path to the same q (plastic deformation: path dependence).
  EXPECT_EQ(law.compute(q2).force, f2);
  law.commit();
  const Vector3d q_back = q2 - Vector3d(0.5 * t, 0.3 * t, 0.0);
  const Vector3d back = law.compute(q_back).force;
  law.commit();
  EXPECT_EQ(law.yielded_fraction(), 0.0);  // bilinear μ = 0: unloading tangent is E
  CubicPlastic2d monotonic(s.monitoring_points(2, 20), *s.material(), L);
  EXPECT_GT((back - monotonic.compute(q_back).force).norm(), 1e-3 * back.norm());
  // Reported entries: committed generalized stresses at both sections.
  std::vector<std::pair<std::string, double>> report;
  law.append_report(report);
  ASSERT_EQ(report.size(), 5u);
  EXPECT_EQ(report[0].first, "yielded");
  EXPECT_EQ(report[2].first, "g1.Mz");
  EXPECT_EQ(report[2].second, law.committed_stresses(0)(1));
}

// Fully plastic sections: with μ = 0 and a curvature far past yield every point carries
// ±fy, and the layer patterns integrate |y| exactly (midpoint rule on each half; even
// layer counts), so Mz = fy·Z with Z = b·d²/4 (rectangle) and bf·tf·(hw + tf) + tw·hw²/4.
TEST(CubicPlastic, FullyPlasticMomentIsExactForEvenLayerCounts) {
  const double L = 300.0, fy = 450.0;
  for (int which = 0; which < 2; ++which) {
    const GeometricSection s = which == 0 ? rectangle(bilinear(0.0)) : i_beam(bilinear(0.0));
    const double Z = which == 0 ? 50.0 * 100.0 * 100.0 / 4.0
                                : 200.0 * 15.0 * (320.0 + 15.0) + 10.0 * 320.0 * 320.0 / 4.0;
    CubicPlastic2d law(s.monitoring_points(2, 20), *s.material(), L);
    // Uniform curvature κ: θ1 = −κL/2, θ2 = κL/2 (both Gauss sections alike, eq. 3.38).
    const double kappa = 1.0;        // 1/mm: ~10^4 yield curvatures
    const double a = kappa * L / 2;  // bowing (2a² + 2a² + a²)/30 = a²/6, cancelled by Δ
    law.compute(Vector3d(-a, a, -L * a * a / 6.0), false);
    law.commit();
    EXPECT_EQ(law.yielded_fraction(), 1.0);
    for (int g = 0; g < 2; ++g) {
      EXPECT_NEAR(law.committed_stresses(g)(1) / (fy * Z), 1.0, 1e-12);
      EXPECT_NEAR(law.committed_stresses(g)(0), 0.0, 1e-9 * fy * s.properties().A);
    }
    std::printf("[ measured ] fully plastic Mz / (fy Z) = %.15f (%s)\n",
                law.committed_stresses(0)(1) / (fy * Z), which == 0 ? "rectangle" : "I-section");
  }
}

TEST(CubicPlastic, RejectsBadInput) {
  const GeometricSection s = rectangle(elastic());
  EXPECT_THROW(CubicPlastic2d({}, *s.material(), 1.0), std::invalid_argument);
  EXPECT_THROW(CubicPlastic2d(s.monitoring_points(2, 4), *s.material(), 0.0),
               std::invalid_argument);
  EXPECT_THROW(CubicPlastic3d(s.monitoring_points(3, 4), *s.material(), 1.0, 0.0),
               std::invalid_argument);
}

}  // namespace

// ------------------------------------------------------------------ drawn shape

// The shape drawn for output (Element::deflected_shape) follows the cubic of eq. 3.33 along
// the current chord: with end rotations a and −a and no chord movement, v(x) = a·L/4 − a·x²/L
// normal to the chord. The plastic and the elastic cubic draw the same field.
TEST(CubicPlastic, DeflectedShapeIsTheCubicAlongTheChord) {
  const GeometricSection s = tube(elastic());
  const chord::ElasticResultants r = s.elastic();
  const Eigen::Vector2d x1(10.0, 20.0), x2(600.0, 330.0);
  const Chord2d chord(x1, x2);
  const double L = chord.length(), a = 0.004;
  BeamElement2d<CubicPlastic2d> plastic(
      {0, 1}, chord, CubicPlastic2d(s.monitoring_points(2, 16), *s.material(), L));
  BeamElement2d<Cubic2d> elastic_cubic({0, 1}, chord, Cubic2d({r.E * r.A, r.E * r.Iz}, L));
  Eigen::VectorXd u = Eigen::VectorXd::Zero(6);
  u(2) = a;
  u(5) = -a;
  const Eigen::Vector2d e = (x2 - x1) / L, n(-e.y(), e.x());
  for (chord::Element* element :
       {static_cast<chord::Element*>(&plastic), static_cast<chord::Element*>(&elastic_cubic)}) {
    chord::ElementResponse out;
    element->compute(chord::ElementTrial{u, u, nullptr, false}, out);
    element->commit();
    const auto points = element->deflected_shape(Eigen::Vector3d(x1.x(), x1.y(), 0.0), 4);
    ASSERT_EQ(points.size(), 5u);
    for (int i = 0; i <= 4; ++i) {
      const double xi = i / 4.0, x = (xi - 0.5) * L;
      const Eigen::Vector2d expected = x1 + xi * L * e + (a * L / 4.0 - a * x * x / L) * n;
      EXPECT_NEAR(points[static_cast<std::size_t>(i)].x(), expected.x(), 1e-12 * L) << i;
      EXPECT_NEAR(points[static_cast<std::size_t>(i)].y(), expected.y(), 1e-12 * L) << i;
      EXPECT_EQ(points[static_cast<std::size_t>(i)].z(), 0.0);
    }
  }
}
