// Unit tests of the steel materials (plugins/materials): the bilinear kinematic model
// (thesis 4.2.1, eq. 4.1-4.2) and the Petersson-Popov multisurface model (4.2.2,
// eq. 4.3-4.12; verification 4.3.1, fig. 4.10), with the curve fit of 4.2.2.1 (fig. 4.8).

#include <gtest/gtest.h>

#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <chord_materials/bilinear_material.hpp>
#include <chord_materials/multisurface_material.hpp>
#include <chord_materials/piecewise_cubic_curve.hpp>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace {

using chord::MaterialResponse;
using chord::UniaxialMaterial;
using chord::materials::BilinearMaterial;
using chord::materials::CurvePoint;
using chord::materials::MultisurfaceCurves;
using chord::materials::MultisurfaceMaterial;
using chord::materials::PiecewiseCubicCurve;

constexpr double E = 210000.0;

// ------------------------------------------------------------------------------ helpers

/// Drives a material along a strain path in committed steps; the strain of step i of a
/// segment is computed from i (not summed), so equal paths give bit-equal increments.
class StrainDriver {
 public:
  explicit StrainDriver(UniaxialMaterial& m) : m_(m) {}
  /// Go to `target` in `steps` equal committed steps; returns the stresses at each step.
  std::vector<double> go(double target, int steps) {
    std::vector<double> out;
    const double start = strain_;
    double previous = start;
    for (int i = 1; i <= steps; ++i) {
      const double next = i == steps ? target : start + (target - start) * i / steps;
      last_ = m_.trial(next - previous);
      m_.commit();
      previous = next;
      out.push_back(last_.stress);
    }
    strain_ = target;
    return out;
  }
  double strain() const { return strain_; }
  const MaterialResponse& last() const { return last_; }

 private:
  UniaxialMaterial& m_;
  double strain_ = 0.0;
  MaterialResponse last_{};
};

/// Central difference of trial() stress about the increment de, and the tangent there.
std::pair<double, double> fd_and_tangent(UniaxialMaterial& m, double de, double h) {
  const double tangent = m.trial(de).tangent;
  const double plus = m.trial(de + h).stress;
  const double minus = m.trial(de - h).stress;
  m.revert();
  return {(plus - minus) / (2.0 * h), tangent};
}

chord::SourceMark here() { return {"test.yaml", 7, 3}; }
chord::Value num(const std::string& text) { return chord::Value::scalar(text, here()); }
chord::Value str(const std::string& text) { return chord::Value::scalar(text, here()); }
chord::Value points(const std::vector<std::vector<double>>& pts) {
  std::vector<chord::Value> items;
  for (const auto& p : pts) {
    std::vector<chord::Value> xs;
    for (double x : p) {
      char buf[40];
      std::snprintf(buf, sizeof buf, "%.17g", x);
      xs.push_back(num(buf));
    }
    items.push_back(chord::Value::sequence(std::move(xs), here()));
  }
  return chord::Value::sequence(std::move(items), here());
}
chord::ParamSet params(const chord::ParamSchema& schema,
                       std::vector<std::pair<std::string, chord::Value>> e) {
  return chord::validate(schema, "material 'steel'", chord::Value::map(std::move(e), here()));
}

// ------------------------------------------------------------------------- bilinear

constexpr double fy = 355.0, mu = 0.01, ey = fy / E;

/// Monotonic bilinear curve, eq. 4.1 from the virgin state.
double bilinear_curve(double strain) {
  if (std::abs(strain) <= ey) return E * strain;
  return std::copysign(fy + mu * E * (std::abs(strain) - ey), strain);
}

TEST(BilinearMaterial, MonotonicCurveExact) {
  for (double sign : {1.0, -1.0}) {
    for (double target : {0.5 * ey, ey, 1.5 * ey, 0.01, 0.05, 0.2}) {
      BilinearMaterial one(E, fy, mu, 81000.0);  // one increment
      const MaterialResponse r = one.trial(sign * target);
      EXPECT_NEAR(r.stress, bilinear_curve(sign * target), 1e-12 * fy) << sign * target;
      EXPECT_EQ(r.tangent, target < ey ? E : mu * E) << "eq. 4.2, strain " << sign * target;
      BilinearMaterial many(E, fy, mu, 81000.0);  // 400 committed steps
      StrainDriver d(many);
      const std::vector<double> s = d.go(sign * target, 400);
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double strain = sign * target * static_cast<double>(i + 1) / 400.0;
        EXPECT_NEAR(s[i], bilinear_curve(strain), 1e-12 * fy) << "step " << i;
      }
    }
  }
}

TEST(BilinearMaterial, TangentMatchesFiniteDifferences) {
  BilinearMaterial m(E, fy, mu, 81000.0);
  StrainDriver d(m);
  const double h = 1e-8;
  // Virgin: inside the elastic range and in plastic loading.
  auto [fd1, t1] = fd_and_tangent(m, 0.5 * ey, h);
  EXPECT_NEAR(fd1, t1, 1e-6 * E);
  EXPECT_EQ(t1, E);
  auto [fd2, t2] = fd_and_tangent(m, 3.0 * ey, h);
  EXPECT_NEAR(fd2, t2, 1e-5 * mu * E);
  EXPECT_EQ(t2, mu * E);
  // On the upper edge after yielding: unloading elastic, reverse yield after 2 fy / E.
  d.go(0.01, 10);
  auto [fd3, t3] = fd_and_tangent(m, -ey, h);
  EXPECT_NEAR(fd3, t3, 1e-6 * E);
  EXPECT_EQ(t3, E);
  auto [fd4, t4] = fd_and_tangent(m, -3.0 * ey, h);
  EXPECT_NEAR(fd4, t4, 1e-5 * mu * E);
  EXPECT_EQ(t4, mu * E);
  auto [fd5, t5] = fd_and_tangent(m, 0.002, h);  // continued loading
  EXPECT_NEAR(fd5, t5, 1e-5 * mu * E);
  EXPECT_EQ(m.trial(0.0).tangent, mu * E) << "on the yield surface the tangent is mu E (4.2)";
}

TEST(BilinearMaterial, CyclicLoopClosedAfterFirstCycle) {
  BilinearMaterial m(E, fy, mu, 81000.0);
  StrainDriver d(m);
  const double a = 0.01;
  const int n = 200;
  d.go(a, n);
  std::vector<std::vector<double>> cycles;
  for (int c = 0; c < 3; ++c) {
    std::vector<double> s = d.go(-a, 2 * n);
    const std::vector<double> up = d.go(a, 2 * n);
    s.insert(s.end(), up.begin(), up.end());
    cycles.push_back(s);
  }
  // Kinematic hardening: the loop closes after the first cycle (thesis 4.3.3).
  for (std::size_t i = 0; i < cycles[1].size(); ++i)
    EXPECT_NEAR(cycles[2][i], cycles[1][i], 1e-12 * fy) << "step " << i;
  // The closed loop is symmetric: +/- (fy + mu E (a - ey)) at the tips.
  const double tip = fy + mu * E * (a - ey);
  EXPECT_NEAR(cycles[2][2 * n - 1], -tip, 1e-10 * fy);
  EXPECT_NEAR(cycles[2].back(), tip, 1e-10 * fy);
  EXPECT_NEAR(m.committed_centre(), tip - fy, 1e-10 * fy);
}

TEST(BilinearMaterial, OneLargeIncrementEqualsManySmall) {
  // From the virgin state and from a state on the upper edge (reverse through the whole
  // elastic range and yield in one increment, eq. 4.1.c), to several targets.
  for (double pre : {0.0, 0.02}) {
    for (double target : {0.03, -0.004, -0.05, 0.0}) {
      BilinearMaterial one(E, fy, mu, 81000.0), many(E, fy, mu, 81000.0);
      StrainDriver d1(one), dn(many);
      if (pre != 0.0) {
        d1.go(pre, 50);
        dn.go(pre, 50);
      }
      const double s1 = d1.go(target, 1).back();
      const double sn = dn.go(target, 5000).back();
      EXPECT_NEAR(s1, sn, 1e-11 * fy) << "pre " << pre << " target " << target;
      EXPECT_NEAR(one.committed_centre(), many.committed_centre(), 1e-11 * fy);
    }
  }
  // The single reversal increment against eq. 4.1.c by hand, from the upper edge at 0.02.
  BilinearMaterial m(E, fy, mu, 81000.0);
  StrainDriver d(m);
  d.go(0.02, 1);
  const double s0 = m.committed_stress();
  const double lower = s0 - 2.0 * fy;
  const double de = -0.05;
  EXPECT_NEAR(m.trial(de).stress, lower + mu * E * (de - (lower - s0) / E), 1e-12 * fy);
}

TEST(BilinearMaterial, RevertRestoresExactly) {
  BilinearMaterial m(E, fy, mu, 81000.0);
  StrainDriver d(m);
  d.go(0.01, 7);
  d.go(-0.003, 5);
  const double stress = m.committed_stress(), centre = m.committed_centre();
  const double strain = m.committed_strain();
  const MaterialResponse before = m.trial(0.004);
  m.trial(-0.03);  // a trial that yields the other way
  m.revert();
  EXPECT_EQ(m.committed_stress(), stress);
  EXPECT_EQ(m.committed_centre(), centre);
  EXPECT_EQ(m.committed_strain(), strain);
  const MaterialResponse after = m.trial(0.004);
  EXPECT_EQ(after.stress, before.stress);
  EXPECT_EQ(after.tangent, before.tangent);
  m.revert();
  EXPECT_EQ(m.trial(0.0).stress, stress);
}

TEST(BilinearMaterial, CommitSemantics) {
  BilinearMaterial m(E, fy, mu, 81000.0);
  // Trials are measured from the committed state, not from the previous trial.
  m.trial(0.001);
  const MaterialResponse r = m.trial(0.01);
  EXPECT_NEAR(r.stress, bilinear_curve(0.01), 1e-12 * fy);
  EXPECT_EQ(m.committed_stress(), 0.0);
  m.commit();
  EXPECT_EQ(m.committed_stress(), r.stress);
  EXPECT_EQ(m.committed_strain(), 0.01);
  // The next trial starts from the committed state.
  EXPECT_NEAR(m.trial(0.01).stress, bilinear_curve(0.02), 1e-12 * fy);
  EXPECT_EQ(m.trial(0.0).stress, r.stress);
  m.commit();  // commit of trial(0): nothing changes
  EXPECT_EQ(m.committed_stress(), r.stress);
  // A fresh copy is virgin with the same constants.
  auto copy = m.fresh_copy();
  EXPECT_NEAR(copy->trial(0.01).stress, bilinear_curve(0.01), 1e-12 * fy);
  EXPECT_EQ(copy->young_modulus(), E);
  EXPECT_EQ(copy->shear_modulus(), 81000.0);
}

// A point on the yield surface given a strain increment of rounding size (a step's predictor
// recomputes the committed strain to about 1e-14 of itself, of either sign) keeps its
// committed state and the tangent mu E, on both edges; a real unloading (1e-9 of the strain)
// is elastic; inside the elastic range a rounding increment gives E.
TEST(BilinearMaterial, RoundingIncrementKeepsTheCommittedTangent) {
  for (const double sign : {1.0, -1.0}) {
    BilinearMaterial m(E, fy, mu, 81000.0);
    const double strain = sign * 0.01;
    const double stress = m.trial(strain).stress;
    m.commit();
    for (const double noise : {1e-14 * strain, -1e-14 * strain, 0.0}) {
      const MaterialResponse r = m.trial(noise);
      EXPECT_EQ(r.stress, stress) << sign << " " << noise;
      EXPECT_EQ(r.tangent, mu * E) << sign << " " << noise;
    }
    const MaterialResponse unload = m.trial(-1e-9 * strain);
    EXPECT_EQ(unload.tangent, E);
    EXPECT_NEAR(unload.stress, stress - E * 1e-9 * strain, 1e-9 * fy);
  }
  BilinearMaterial elastic(E, fy, mu, 81000.0);
  elastic.trial(0.5 * ey);
  elastic.commit();
  EXPECT_EQ(elastic.trial(-1e-14 * ey).tangent, E);
}

TEST(BilinearMaterial, FactoryParameters) {
  const auto schema = chord::materials::bilinear_material_schema();
  auto make = [&](std::vector<std::pair<std::string, chord::Value>> e) {
    return chord::materials::make_bilinear_material(params(schema, std::move(e)));
  };
  // The run-file contract: {type: bilinear, E: 210000, fy: 355, hardening: 0.01}.
  auto m = make({{"E", num("210000")}, {"fy", num("355")}, {"hardening", num("0.01")}});
  EXPECT_EQ(m->young_modulus(), 210000.0);
  EXPECT_DOUBLE_EQ(m->shear_modulus(), 210000.0 / 2.6);
  EXPECT_NEAR(m->trial(0.01).stress, bilinear_curve(0.01), 1e-12 * fy);
  EXPECT_EQ(
      make({{"E", num("210000")}, {"fy", num("355")}, {"hardening", num("0")}, {"G", num("8e4")}})
          ->shear_modulus(),
      8e4);
  EXPECT_THROW(make({{"E", num("210000")}, {"fy", num("355")}, {"hardening", num("1")}}),
               chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"fy", num("355")}, {"hardening", num("-0.1")}}),
               chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"fy", num("0")}, {"hardening", num("0.01")}}),
               chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"fy", num("355")}}), chord::InputError);
}

// --------------------------------------------------------------------- curve fitting

void expect_continuous(const PiecewiseCubicCurve& c, const std::string& what) {
  for (std::size_t k = 1; k < c.pieces(); ++k) {
    const double x = c.joints()[k];
    const double scale_y = std::max(1.0, std::abs(c.value(x)));
    const double scale_s = std::max(1.0, std::abs(c.slope(x)));
    EXPECT_NEAR(c.piece_value(k - 1, x), c.piece_value(k, x), 1e-9 * scale_y)
        << what << ": value at joint " << k;
    EXPECT_NEAR(c.piece_slope(k - 1, x), c.piece_slope(k, x), 1e-9 * scale_s)
        << what << ": slope at joint " << k;
  }
}

TEST(PiecewiseCubicCurve, FiveCubicsAndALineContinuousAtJoints) {
  using chord::materials::default_cyclic_curve;
  using chord::materials::default_virgin_curve;
  using chord::materials::default_weighting_curve;
  for (const auto& [name, pts] : std::vector<std::pair<std::string, std::vector<CurvePoint>>>{
           {"virgin", default_virgin_curve()},
           {"cyclic", default_cyclic_curve()},
           {"weighting", default_weighting_curve()},
           {"given slopes", {{0, 1, 5.0}, {1, 2, {}}, {2, 2.5, 0.1}, {4, 4, {}}, {5, 4.5, {}}}}}) {
    const PiecewiseCubicCurve c(pts);
    EXPECT_EQ(c.pieces(), pts.size() - 1) << name;  // thesis: 7 points, 5 cubics + a line
    expect_continuous(c, name);
    for (const CurvePoint& p : pts) {  // every point is reproduced
      EXPECT_NEAR(c.value(p.x), p.y, 1e-12 * std::max(1.0, std::abs(p.y))) << name;
      if (p.slope) {
        EXPECT_NEAR(c.slope(p.x), *p.slope, 1e-12) << name;
      }
    }
    // The straight line through the last two points continues beyond them.
    const std::size_t n = pts.size();
    const double m = (pts[n - 1].y - pts[n - 2].y) / (pts[n - 1].x - pts[n - 2].x);
    EXPECT_NEAR(c.value(pts[n - 1].x + 1.0), pts[n - 1].y + m, 1e-9 * std::abs(pts[n - 1].y))
        << name;
    EXPECT_NEAR(c.slope(pts[n - 2].x), m, 1e-12 * std::max(1.0, std::abs(m))) << name;
  }
}

TEST(PiecewiseCubicCurve, ShapePreservingAndChecked) {
  // Monotone data give a monotone curve; the weighting stays within [0, 1].
  EXPECT_TRUE(PiecewiseCubicCurve(chord::materials::default_virgin_curve()).non_decreasing());
  EXPECT_TRUE(PiecewiseCubicCurve(chord::materials::default_cyclic_curve()).non_decreasing());
  const PiecewiseCubicCurve w(chord::materials::default_weighting_curve());
  EXPECT_TRUE(w.non_decreasing());
  for (double x = 0.0; x <= 0.1; x += 1e-4) {
    EXPECT_GE(w.value(x), -1e-15);
    EXPECT_LE(w.value(x), 1.0 + 1e-15);
  }
  // A plateau stays flat (zero slopes where the data turn), no overshoot.
  const PiecewiseCubicCurve plateau({{0, 1, {}}, {1, 1, {}}, {2, 3, {}}, {3, 3, {}}, {4, 3, {}}});
  for (double x = 0.0; x <= 4.0; x += 0.01) {
    EXPECT_GE(plateau.value(x), 1.0 - 1e-15);
    EXPECT_LE(plateau.value(x), 3.0 + 1e-15);
  }
  EXPECT_FALSE(
      PiecewiseCubicCurve({{0, 1, {}}, {1, 2, -50.0}, {2, 3, {}}, {3, 4, {}}}).non_decreasing());
  EXPECT_THROW(PiecewiseCubicCurve({{0, 1, {}}}), std::invalid_argument);
  EXPECT_THROW(PiecewiseCubicCurve({{0, 1, {}}, {0, 2, {}}}), std::invalid_argument);
  EXPECT_THROW(PiecewiseCubicCurve({{0, 1, {}}, {1, 2, {}}, {2, 3, 7.0}}), std::invalid_argument);
}

// ---------------------------------------------------------------------- multisurface

/// The default cyclic curve: the tips of stabilised loops (thesis 4.1).
PiecewiseCubicCurve cyclic_tips() {
  return PiecewiseCubicCurve(chord::materials::default_cyclic_curve());
}
std::shared_ptr<MultisurfaceCurves> default_curves(std::vector<CurvePoint> weighting = {}) {
  auto c = std::make_shared<MultisurfaceCurves>();
  c->virgin = PiecewiseCubicCurve(chord::materials::default_virgin_curve());
  c->cyclic = chord::materials::radii_from_loop_tips(chord::materials::default_cyclic_curve());
  c->weighting = PiecewiseCubicCurve(weighting.empty() ? chord::materials::default_weighting_curve()
                                                       : weighting);
  return c;
}
MultisurfaceMaterial default_multisurface(double fit_tolerance = 1e-8) {
  return MultisurfaceMaterial(E, 81000.0, default_curves(), fit_tolerance);
}
/// The cyclic curve from the start (thesis 4.3.2): w = 1 always.
MultisurfaceMaterial cyclic_state_multisurface() {
  return MultisurfaceMaterial(E, 81000.0, default_curves({{0, 1, {}}, {1, 1, {}}}), 1e-8);
}

/// Stress on a monotonic curve kappa(ep) at total strain e: solve ep + kappa(ep)/E = e.
double monotonic_stress(const PiecewiseCubicCurve& kappa, double strain) {
  double lo = 0.0, hi = strain;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (mid + kappa.value(mid) / E < strain ? lo : hi) = mid;
  }
  return kappa.value(0.5 * (lo + hi));
}

struct CycleStats {
  double max, min;
  double mean() const { return 0.5 * (max + min); }
  double amplitude() const { return 0.5 * (max - min); }
};

/// Strain-controlled cycles between mean +/- amplitude after loading to the mean.
std::vector<CycleStats> strain_cycles(UniaxialMaterial& m, double mean, double amplitude,
                                      int cycles, int steps = 100) {
  StrainDriver d(m);
  if (mean != 0.0) d.go(mean, steps);
  std::vector<CycleStats> out;
  for (int c = 0; c < cycles; ++c) {
    const double top = d.go(mean + amplitude, steps).back();
    const double bottom = d.go(mean - amplitude, steps).back();
    out.push_back({top, bottom});
  }
  return out;
}

TEST(MultisurfaceMaterial, MonotonicLoadingReproducesVirginCurveAtItsPoints) {
  // One increment from the virgin state to the total strain ep + sigma/E of each given
  // point: the point is an end of an interval of the post-yield curve, where the cubic fit
  // of eq. 4.11 takes the exact value (4.11.b), so the stress is the point's to rounding.
  for (double sign : {1.0, -1.0}) {
    for (const CurvePoint& p : chord::materials::default_virgin_curve()) {
      MultisurfaceMaterial m = default_multisurface();
      const double strain = p.x + p.y / E;
      EXPECT_NEAR(m.trial(sign * strain).stress, sign * p.y, 1e-9 * p.y) << "point " << p.x;
    }
  }
  // In 3000 committed steps: between the points the fit is within fit_tolerance (1e-8 of
  // the yield stress) and consecutive steps continue the same post-yield curve exactly
  // (eq. 4.4 keeps the leading edges), so the error stays at the fit tolerance's order.
  MultisurfaceMaterial m = default_multisurface();
  StrainDriver d(m);
  const PiecewiseCubicCurve virgin(chord::materials::default_virgin_curve());
  double previous = 0.0;
  for (const CurvePoint& p : chord::materials::default_virgin_curve()) {
    const double strain = p.x + p.y / E;
    if (strain <= previous) continue;
    d.go(strain, 500);
    previous = strain;
    EXPECT_NEAR(m.committed_stress(), p.y, 1e-7 * p.y) << "point " << p.x;
  }
  // And at arbitrary strains the stress is the virgin curve's (solved independently).
  for (double strain : {0.003, 0.0125, 0.031, 0.07, 0.1}) {
    MultisurfaceMaterial one = default_multisurface();
    EXPECT_NEAR(one.trial(strain).stress, monotonic_stress(virgin, strain), 1e-7 * 450.0) << strain;
  }
}

TEST(MultisurfaceMaterial, TangentMatchesFiniteDifferences) {
  // Tangent of eq. 4.12 against central differences of trial(): equal up to the accuracy
  // of the cubic fit (at the interval ends the fit's slope is eq. 4.12 exactly, 4.11.c).
  MultisurfaceMaterial m = default_multisurface();
  StrainDriver d(m);
  const double h = 1e-7;
  auto check = [&](double de, const std::string& where) {
    const auto [fd, t] = fd_and_tangent(m, de, h);
    EXPECT_NEAR(fd, t, 1e-4 * std::max(std::abs(t), 100.0)) << where << ", de " << de;
  };
  check(0.001, "virgin, elastic");
  for (double de : {0.004, 0.012, 0.02, 0.035, 0.06}) check(de, "virgin, plastic");
  d.go(0.02, 40);
  for (double de : {-0.001, -0.003, -0.006, -0.012, -0.03}) check(de, "first reversal");
  d.go(-0.01, 40);
  d.go(0.005, 40);
  for (double de : {0.001, 0.003, 0.008, -0.0015, -0.004, -0.02}) check(de, "after cycles");
  // On the yield surface the tangent is the plastic one, eq. 4.12 at de = 0.
  const double t0 = m.trial(h).tangent;
  m.revert();
  EXPECT_NEAR(m.trial(0.0).tangent, t0, 1e-3 * t0);
  EXPECT_LT(m.trial(0.0).tangent, 0.2 * E);
}

TEST(MultisurfaceMaterial, CyclicSofteningUnderSmallAmplitude) {
  // Fig. 4.10.d: at small strain amplitude (where the cyclic curve lies below the virgin
  // one) the stress amplitude falls cycle over cycle towards the cyclic curve.
  MultisurfaceMaterial m = default_multisurface();
  const double a = 0.004;
  const auto cycles = strain_cycles(m, 0.0, a, 20);
  for (int c = 0; c < 4; ++c)
    EXPECT_LT(cycles[c + 1].amplitude(), cycles[c].amplitude()) << "cycle " << c;
  const double virgin = monotonic_stress(m.curves().virgin, a);
  const double cyclic = monotonic_stress(cyclic_tips(), a);
  ASSERT_LT(cyclic, virgin);
  EXPECT_NEAR(cycles[0].max, virgin, 1e-6 * virgin) << "first loading on the virgin curve";
  const double stable = cycles.back().amplitude();
  EXPECT_LT(stable, cycles[0].amplitude() - 15.0);
  // The stabilised tips lie on the cyclic curve (StabilisedTipsOnTheCyclicCurve).
  EXPECT_LT(std::abs(stable - cyclic), std::abs(cycles[0].amplitude() - cyclic));
  EXPECT_NEAR(stable, cyclic, 0.02 * cyclic);
}

TEST(MultisurfaceMaterial, CyclicHardeningUnderLargeAmplitude) {
  // Fig. 4.10.e: at large strain amplitude (cyclic curve above the virgin one) the stress
  // amplitude grows towards the cyclic curve.
  MultisurfaceMaterial m = default_multisurface();
  const double a = 0.015;
  const auto cycles = strain_cycles(m, 0.0, a, 6);
  const double virgin = monotonic_stress(m.curves().virgin, a);
  const double cyclic = monotonic_stress(cyclic_tips(), a);
  ASSERT_GT(cyclic, virgin);
  EXPECT_NEAR(cycles[0].max, virgin, 1e-6 * virgin);
  EXPECT_GT(cycles[1].amplitude(), cycles[0].amplitude() + 10.0);
  const double stable = cycles.back().amplitude();
  EXPECT_NEAR(cycles[4].amplitude(), stable, 1e-6 * stable) << "stabilised";
  EXPECT_LT(std::abs(stable - cyclic), std::abs(cycles[0].amplitude() - cyclic));
  EXPECT_NEAR(stable, cyclic, 0.02 * cyclic);
  // Symmetric cycling relaxes the mean stress of the virgin first cycle to zero (4.1).
  EXPECT_GT(std::abs(cycles[0].mean()), 10.0);
  EXPECT_LT(std::abs(cycles.back().mean()), 1e-3);
}

TEST(MultisurfaceMaterial, StabilisedLoopDependsOnlyOnAmplitude) {
  // Thesis 4.1: constant-amplitude cycling converges to a saturation loop that depends on
  // the amplitude only: from the virgin state and from the cyclic state alike.
  for (double a : {0.003, 0.006, 0.02}) {
    MultisurfaceMaterial virgin_start = default_multisurface();
    MultisurfaceMaterial cyclic_start = cyclic_state_multisurface();
    const auto v = strain_cycles(virgin_start, 0.0, a, 40);
    const auto c = strain_cycles(cyclic_start, 0.0, a, 40);
    EXPECT_NEAR(v.back().max, c.back().max, 1e-3 * c.back().max) << a;
    EXPECT_NEAR(v.back().min, c.back().min, 1e-3 * c.back().max) << a;
  }
}

TEST(MultisurfaceMaterial, StabilisedTipsOnTheCyclicCurve) {
  using chord::materials::stabilised_tip;
  // Thesis 4.1: the cyclic curve is the curve through the tips of stabilised loops. With the
  // surface radii kappa_b taken as that curve (cyclic_curve: radii), eq. 4.4 puts the tips
  // at stabilised_tip(kappa_b, x) = c + H x + 2 sum (-1)^(k+1) r(2 k x), not at kappa_b(x)
  // (docs/derivations/multisurface.md, "Tips of stabilised loops"). The closed form agrees
  // with cycling the material to rounding (40 cycles, w = 1: a stabilised state).
  auto radii_as_given =
      std::make_shared<MultisurfaceCurves>(*default_curves({{0, 1, {}}, {1, 1, {}}}));
  radii_as_given->cyclic = cyclic_tips();
  for (double a : {0.003, 0.01, 0.03}) {
    MultisurfaceMaterial m(E, 81000.0, radii_as_given, 1e-8);
    const double tip = strain_cycles(m, 0.0, a, 40).back().max;
    const double x = a - tip / E;  // plastic strain amplitude
    EXPECT_NEAR(tip, stabilised_tip(radii_as_given->cyclic, x), 1e-6 * tip) << a;
    if (a == 0.003) {
      EXPECT_GT(tip, 1.03 * cyclic_tips().value(x)) << "the 0-4 % of the radii";
    }
  }
  // The radii solved from the tips (the default, cyclic_curve: loop_tips) put the closed-form
  // tips on the cyclic curve at its points exactly (Newton to 1e-11 of the yield stress).
  const PiecewiseCubicCurve radii =
      chord::materials::radii_from_loop_tips(chord::materials::default_cyclic_curve());
  for (const CurvePoint& p : chord::materials::default_cyclic_curve())
    EXPECT_NEAR(stabilised_tip(radii, p.x), p.y, 1e-8 * p.y) << "point " << p.x;
  EXPECT_TRUE(radii.non_decreasing());
  EXPECT_NEAR(radii.line_slope(), cyclic_tips().line_slope(), 1e-9) << "same bounding surface";
  // And cycling from the virgin state with the default weighting: at any strain amplitude
  // the stabilised peak is the cyclic curve's stress at that amplitude within 2 % (the
  // acceptance of issue 6; between the points the tips follow the interpolation of the
  // radii, measured within 0.7 % from 0.0025 to 0.05).
  for (double a : {0.0025, 0.003, 0.004, 0.006, 0.0088, 0.012, 0.015, 0.02, 0.03, 0.045}) {
    MultisurfaceMaterial m = default_multisurface();
    const auto cycles = strain_cycles(m, 0.0, a, 40);
    const double cyclic = monotonic_stress(cyclic_tips(), a);
    EXPECT_NEAR(cycles.back().max, cyclic, 0.02 * cyclic) << a;
    EXPECT_NEAR(-cycles.back().min, cyclic, 0.02 * cyclic) << a;
    EXPECT_NEAR(cycles[38].max, cycles[39].max, 1e-3 * cyclic) << "stabilised at " << a;
  }
}

TEST(MultisurfaceMaterial, MeanStressRelaxationUnderMeanStrain) {
  // Fig. 4.10.f: strain cycling about a mean strain; the mean stress relaxes cycle over
  // cycle, not to zero but to the line of the bounding surface's hardening (4.3.1):
  // mean stress -> Et_b * mean strain, Et_b = E H_b / (E + H_b), H_b the slope of the
  // curves' final straight line.
  const double mean = 0.004, a = 0.002;
  MultisurfaceMaterial m = default_multisurface();
  const auto cycles = strain_cycles(m, mean, a, 60);
  for (int c = 0; c < 6; ++c)
    EXPECT_LT(std::abs(cycles[c + 1].mean()), std::abs(cycles[c].mean())) << "cycle " << c;
  EXPECT_GT(cycles[0].mean(), 50.0);
  EXPECT_LT(cycles[6].mean(), 0.2 * cycles[0].mean());
  const double Hb = m.curves().cyclic.line_slope();
  const double line = E * Hb / (E + Hb) * mean;
  EXPECT_NEAR(cycles.back().mean(), line, 0.01 * line);

  // In the cyclic state (w = 1 from the start, thesis 4.3.2) the relaxation is the
  // kinematic part alone: monotone over 15 cycles (97 to 9.3 N/mm^2), then it settles on
  // the line within about 0.7 N/mm^2 either way (the memory of the reversals passing the
  // radii's last cubic, which ends at twice the tips' line start).
  MultisurfaceMaterial k = cyclic_state_multisurface();
  const auto kc = strain_cycles(k, mean, a, 60);
  for (int c = 0; c < 15; ++c)
    EXPECT_LT(std::abs(kc[c + 1].mean()), std::abs(kc[c].mean())) << "cycle " << c;
  EXPECT_NEAR(kc.back().mean(), line, 0.01 * line);
}

TEST(MultisurfaceMaterial, OneIncrementCloseToManySmall) {
  // Same-direction plastic flow continues the same post-yield curve (eq. 4.4), so one
  // increment and many agree to the order of the fit tolerance; also after reversals.
  for (double pre : {0.0, 0.012, -0.006}) {
    for (double target : {0.02, -0.015, 0.002}) {
      MultisurfaceMaterial one = default_multisurface(), many = default_multisurface();
      StrainDriver d1(one), dn(many);
      if (pre != 0.0) {
        d1.go(pre, 20);
        dn.go(pre, 20);
      }
      const double s1 = d1.go(target, 1).back();
      const double sn = dn.go(target, 400).back();
      EXPECT_NEAR(s1, sn, 1e-6 * 450.0) << "pre " << pre << " target " << target;
    }
  }
}

TEST(MultisurfaceMaterial, RevertAndCommitSemantics) {
  MultisurfaceMaterial m = default_multisurface();
  StrainDriver d(m);
  d.go(0.01, 10);
  d.go(-0.004, 10);
  const double stress = m.committed_stress(), strain = m.committed_strain();
  const double acc = m.accumulated_plastic_strain();
  const double up = m.yield_edge(1), down = m.yield_edge(-1);
  const std::size_t terms = m.memory_terms();
  const MaterialResponse before = m.trial(0.006);
  m.trial(-0.02);
  m.revert();
  EXPECT_EQ(m.committed_stress(), stress);
  EXPECT_EQ(m.committed_strain(), strain);
  EXPECT_EQ(m.accumulated_plastic_strain(), acc);
  EXPECT_EQ(m.yield_edge(1), up);
  EXPECT_EQ(m.yield_edge(-1), down);
  EXPECT_EQ(m.memory_terms(), terms);
  const MaterialResponse after = m.trial(0.006);
  EXPECT_EQ(after.stress, before.stress);
  EXPECT_EQ(after.tangent, before.tangent);
  // Trials are from the committed state; commit accepts the last trial.
  m.trial(0.05);
  EXPECT_EQ(m.trial(0.006).stress, before.stress);
  m.commit();
  EXPECT_EQ(m.committed_stress(), before.stress);
  EXPECT_EQ(m.trial(0.0).stress, before.stress);
  EXPECT_GT(m.accumulated_plastic_strain(), acc);
  EXPECT_EQ(m.yield_edge(1), before.stress) << "after plastic flow the stress is on the surface";
  // Elastic unloading inside the yield surface: E, no change of the surfaces.
  const double width = m.yield_edge(1) - m.yield_edge(-1);
  EXPECT_GT(width, 0.0);
  const MaterialResponse unload = m.trial(-0.5 * width / E);
  EXPECT_EQ(unload.tangent, E);
  EXPECT_NEAR(unload.stress, before.stress - 0.5 * width, 1e-9 * width);
  // Fresh copy: virgin.
  auto copy = m.fresh_copy();
  EXPECT_NEAR(copy->trial(0.02).stress, monotonic_stress(m.curves().virgin, 0.02), 1e-6 * 450);
  EXPECT_EQ(copy->young_modulus(), E);
  EXPECT_EQ(copy->shear_modulus(), 81000.0);
}

TEST(MultisurfaceMaterial, MemoryStaysBounded) {
  // One term per plastic reversal, folded once its shift passes the curves' straight lines.
  MultisurfaceMaterial m = default_multisurface();
  strain_cycles(m, 0.0, 0.01, 50, 20);
  EXPECT_LE(m.memory_terms(), 8u);
  MultisurfaceMaterial s = default_multisurface();
  strain_cycles(s, 0.0, 0.003, 50, 20);
  EXPECT_LE(s.memory_terms(), 40u);
}

TEST(MultisurfaceMaterial, ThesisSingleCubicPerInterval) {
  // fit_tolerance large: one cubic per interval of the post-yield curve as in the thesis;
  // still exact at the interval ends, close elsewhere.
  MultisurfaceMaterial coarse = default_multisurface(1.0), fine = default_multisurface();
  for (const CurvePoint& p : chord::materials::default_virgin_curve()) {
    const double strain = p.x + p.y / E;
    EXPECT_NEAR(coarse.trial(strain).stress, p.y, 1e-9 * p.y);
  }
  for (double strain : {0.004, 0.011, 0.027, 0.05})
    EXPECT_NEAR(coarse.trial(strain).stress, fine.trial(strain).stress, 0.01 * 450.0) << strain;
}

TEST(MultisurfaceMaterial, FactoryParameters) {
  const auto schema = chord::materials::multisurface_material_schema();
  auto make = [&](std::vector<std::pair<std::string, chord::Value>> e) {
    return chord::materials::make_multisurface_material(params(schema, std::move(e)));
  };
  // Defaults: the curves of the thesis's section 4.3.1 example (N/mm^2).
  auto def = make({{"E", num("210000")}});
  EXPECT_DOUBLE_EQ(def->shear_modulus(), 210000.0 / 2.6);
  MultisurfaceMaterial ref = default_multisurface();
  EXPECT_EQ(def->trial(0.02).stress, ref.trial(0.02).stress);
  // The same curves given by total strain.
  std::vector<std::vector<double>> virgin_total, cyclic_total;
  for (const CurvePoint& p : chord::materials::default_virgin_curve())
    virgin_total.push_back({p.x + p.y / E, p.y});
  for (const CurvePoint& p : chord::materials::default_cyclic_curve())
    cyclic_total.push_back({p.x + p.y / E, p.y});
  auto total = make({{"E", num("210000")},
                     {"virgin", points(virgin_total)},
                     {"cyclic", points(cyclic_total)},
                     {"curve_strain", str("total")}});
  MultisurfaceMaterial ref2 = default_multisurface();
  StrainDriver dt(*total), dr(ref2);
  dt.go(0.015, 30);
  dr.go(0.015, 30);
  EXPECT_NEAR(dt.go(-0.01, 30).back(), dr.go(-0.01, 30).back(), 1e-9 * 450);
  // Other units: curves must be given (the defaults are in N/mm^2).
  EXPECT_THROW(make({{"E", num("2.1e8")}}), chord::InputError);
  auto kn = make({{"E", num("2.1e8")},
                  {"virgin", points({{0, 3.55e5}, {0.01, 3.6e5}, {0.1, 4e5}})},
                  {"cyclic", points({{0, 2.5e5}, {0.01, 3.7e5}, {0.1, 4.1e5}})},
                  {"weighting", points({{0, 0}, {0.01, 1}, {1, 1}})}});
  EXPECT_NEAR(kn->trial(0.001).stress, 2.1e5, 1e-6);
  // Bad curves are rejected with the key's place.
  const std::vector<std::pair<std::string, std::vector<std::vector<double>>>> bad = {
      {"virgin", {{0.001, 355}, {0.01, 400}}},           // first point not at ep = 0
      {"virgin", {{0, 355}, {0.01, 300}, {0.02, 310}}},  // decreasing
      {"virgin", {{0, 355}}},                            // one point
      {"cyclic", {{0, 0}, {0.01, 300}}},                 // zero yield stress
      {"weighting", {{0, 0}, {0.01, 1.5}, {1, 1}}},      // w outside [0, 1]
      {"weighting", {{0.01, 0}, {1, 1}}},                // not from 0
  };
  for (const auto& [key, pts] : bad)
    EXPECT_THROW(make({{"E", num("210000")}, {key, points(pts)}}), chord::InputError) << key;
  EXPECT_THROW(make({{"E", num("210000")}, {"virgin", num("3")}}), chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"virgin", points({{0, 355, 1, 2}, {1, 400}})}}),
               chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"curve_strain", str("elastic")}}), chord::InputError);
  EXPECT_THROW(make({{"E", num("210000")}, {"fit_tolerance", num("0")}}), chord::InputError);
}

}  // namespace
