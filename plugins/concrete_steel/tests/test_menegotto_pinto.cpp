// Unit tests of `menegotto_pinto`: the virgin curve against the closed-form
// Giuffre-Menegotto-Pinto equation with R = R0, the reversal rules of Filippou, Popov &
// Bertero (1983): asymptote intersection, curvature degradation with the plastic excursion
// (Bauschinger effect), isotropic shift of the yield asymptote; tangent, revert, checkpoint.

#include <gtest/gtest.h>

#include <chord_beam/section_shape.hpp>
#include <chord/errors.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <chord_concrete_steel/menegotto_pinto.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "material_test_support.hpp"

namespace {

using chord::UniaxialMaterial;
using chord::concrete_steel::MenegottoPintoSteel;
using namespace concrete_steel_test;

constexpr double fy = 400.0, E = 200000.0, b = 0.02, ey = fy / E;
constexpr double R0 = 20.0, cR1 = 0.925, cR2 = 0.15;

std::unique_ptr<UniaxialMaterial> make(std::vector<std::pair<std::string, double>> extra = {}) {
  std::vector<std::pair<std::string, double>> v = {{"fy", fy}, {"E", E}, {"b", b}};
  v.insert(v.end(), extra.begin(), extra.end());
  return chord::concrete_steel::make_menegotto_pinto(
      params(chord::concrete_steel::menegotto_pinto_schema(), v));
}

/// The GMP equation s* = b e* + (1 - b) e*/(1 + e*^R)^(1/R) between a reversal (er, sr) and
/// the asymptote intersection (e0, s0), written out again from Menegotto & Pinto (1973).
double gmp(double e, double er, double sr, double e0, double s0, double R) {
  const double x = (e - er) / (e0 - er);
  const double s = b * x + (1.0 - b) * x / std::pow(1.0 + std::pow(x, R), 1.0 / R);
  return sr + s * (s0 - sr);
}

/// Filippou et al. (1983): R after a plastic excursion xi (in yield strains).
double curvature(double xi) { return R0 * (1.0 - cR1 * xi / (cR2 + xi)); }

TEST(MenegottoPinto, VirginCurveEqualsTheClosedFormWithR0) {
  for (double sign : {1.0, -1.0}) {
    for (double target : {0.5 * ey, ey, 1.2 * ey, 3.0 * ey, 0.02, 0.1}) {
      auto one = make();
      EXPECT_NEAR(one->trial(sign * target).stress,
                  gmp(sign * target, 0, 0, sign * ey, sign * fy, R0), 1e-10)
          << sign * target;
      auto many = make();
      StrainDriver d(*many);
      const std::vector<double> s = d.go(sign * target, 400);
      for (std::size_t i = 0; i < s.size(); ++i) {
        const double e = sign * target * static_cast<double>(i + 1) / 400.0;
        EXPECT_NEAR(s[i], gmp(e, 0, 0, sign * ey, sign * fy, R0), 1e-10) << e;
      }
    }
  }
  // At the yield strain: s = fy (b + (1 - b) 2^(-1/R0)).
  auto m = make();
  EXPECT_NEAR(m->trial(ey).stress, fy * (b + (1.0 - b) * std::pow(2.0, -1.0 / R0)), 1e-10);
  EXPECT_EQ(chord::yield_stress_of(*m), fy);
  EXPECT_EQ(m->young_modulus(), E);
  EXPECT_NEAR(m->shear_modulus(), E / 2.6, 1e-9);  // nu = 0.3 by default
}

TEST(MenegottoPinto, ReversalBranchFollowsTheAsymptoteIntersectionAndDegradedCurvature) {
  auto m = make();
  auto& steel = dynamic_cast<MenegottoPintoSteel&>(*m);
  StrainDriver d(*m);
  const double er = 5.0 * ey;
  d.go(er, 50);
  const double sr = d.last().stress;
  // Reverse towards compression: the elastic line through (er, sr) meets the yield asymptote
  // s = -fy + b E (e + ey) at e0 = (E er - sr - fy (1 - b)) / (E (1 - b)).
  const double e0 = (E * er - sr - fy * (1.0 - b)) / (E * (1.0 - b));
  const double s0 = sr + E * (e0 - er);
  EXPECT_NEAR(s0, -fy + b * E * (e0 + ey), 1e-9);       // on the yield asymptote
  const double R = curvature(std::abs(0.0 - e0) / ey);  // eps_m = 0: no compression before
  const std::vector<double> s = d.go(-5.0 * ey, 500);
  const auto& branch = steel.committed_branch();
  EXPECT_EQ(branch.direction, -1);
  EXPECT_EQ(branch.reversal_strain, er);
  EXPECT_EQ(branch.reversal_stress, sr);
  EXPECT_NEAR(branch.asymptote_strain, e0, 1e-15);
  EXPECT_NEAR(branch.asymptote_stress, s0, 1e-9);
  EXPECT_NEAR(branch.R, R, 1e-12);
  EXPECT_LT(R, 0.2 * R0);  // a marked Bauschinger effect after 4 yield strains of excursion
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = er + (-5.0 * ey - er) * static_cast<double>(i + 1) / 500.0;
    EXPECT_NEAR(s[i], gmp(e, er, sr, e0, s0, R), 1e-10) << e;
  }
  // The curve passes at e0 through s_r + (s0 - s_r)(b + (1 - b) 2^(-1/R)).
  auto copy = m->fresh_copy();
  StrainDriver c(*copy);
  c.go(er, 50);
  c.go(e0, 1);
  EXPECT_NEAR(c.last().stress, sr + (s0 - sr) * (b + (1.0 - b) * std::pow(2.0, -1.0 / R)), 1e-10);
  // Second reversal, back to tension: eps_m is now the previous maximum er.
  const double er2 = -5.0 * ey, sr2 = s.back();
  const double e02 = (E * er2 - sr2 + fy * (1.0 - b)) / (E * (1.0 - b));
  const double R2 = curvature(std::abs(er - e02) / ey);
  d.go(0.0, 100);
  EXPECT_NEAR(steel.committed_branch().asymptote_strain, e02, 1e-15);
  EXPECT_NEAR(steel.committed_branch().R, R2, 1e-12);
  EXPECT_NEAR(d.last().stress, gmp(0.0, er2, sr2, e02, sr2 + E * (e02 - er2), R2), 1e-10);
}

TEST(MenegottoPinto, CurvatureDecreasesWithThePlasticExcursion) {
  double previous = R0;
  for (double amplitude : {1.5, 3.0, 6.0, 12.0}) {
    auto m = make();
    StrainDriver d(*m);
    d.go(amplitude * ey, 20);
    d.go(amplitude * ey - 1e-4, 1);  // reverse
    const double R = dynamic_cast<MenegottoPintoSteel&>(*m).committed_branch().R;
    EXPECT_LT(R, previous) << amplitude;
    previous = R;
  }
  EXPECT_GT(previous, R0 * (1.0 - cR1));  // the lower bound as xi grows
}

TEST(MenegottoPinto, IsotropicHardeningShiftsTheYieldAsymptote) {
  // a1 = 0.05, a2 = 1: after a half strain range of 3 ey the compression asymptote passes
  // through -(fy + 0.05 fy (3 - 1)) = -1.1 fy; a3 = 0.04, a4 = 2: the tension one through
  // fy + 0.04 fy (half range / (2 ey) - 1).
  auto m = make({{"a1", 0.05}, {"a2", 1.0}, {"a3", 0.04}, {"a4", 2.0}});
  auto& steel = dynamic_cast<MenegottoPintoSteel&>(*m);
  StrainDriver d(*m);
  d.go(6.0 * ey, 60);
  const double er = d.strain(), sr = d.last().stress;
  d.go(-8.0 * ey, 140);
  const double shifted = 1.1 * fy;
  const double e0 = (E * er - sr - shifted * (1.0 - b)) / (E * (1.0 - b));
  EXPECT_NEAR(steel.committed_branch().asymptote_strain, e0, 1e-15);
  EXPECT_NEAR(steel.committed_branch().asymptote_stress, -shifted + b * E * (e0 + shifted / E),
              1e-9);
  // Without isotropic hardening the same path stays closer to zero in compression.
  auto plain = make();
  StrainDriver p(*plain);
  p.go(6.0 * ey, 60);
  p.go(-8.0 * ey, 140);
  EXPECT_LT(d.last().stress, p.last().stress - 0.05 * fy);
  // Back to tension: half range (6 + 8)/2 = 7 ey, a4 = 2: shift 0.04 fy (7/2 - 1) = 0.1 fy.
  const double er2 = d.strain(), sr2 = d.last().stress;
  d.go(0.0, 10);
  const double up = fy * (1.0 + 0.04 * (3.5 - 1.0));
  const double e02 = (E * er2 - sr2 + up * (1.0 - b)) / (E * (1.0 - b));
  EXPECT_NEAR(steel.committed_branch().asymptote_strain, e02, 1e-15);
  EXPECT_EQ(steel.committed_max_strain(), 6.0 * ey);
  EXPECT_EQ(steel.committed_min_strain(), -8.0 * ey);
}

TEST(MenegottoPinto, TangentIsTheDerivativeOfStressAlongACyclicPath) {
  auto m = make({{"a1", 0.03}, {"a3", 0.03}});
  StrainDriver d(*m);
  const std::vector<double> targets = {3.1 * ey,  -2.2 * ey, 6.3 * ey,  4.0 * ey,
                                       -7.7 * ey, 0.4 * ey,  -0.3 * ey, 10.5 * ey};
  const double h = 1e-10;
  int checked = 0;
  for (double target : targets) {
    const double start = d.strain();
    for (int i = 1; i <= 29; ++i) {
      const double next = start + (target - start) * i / 29.0;
      const double step = next - d.strain();
      auto [fd, tangent] = fd_and_tangent(*m, 0.41 * step, h);
      EXPECT_NEAR(fd, tangent, 1e-5 * E) << "at strain " << d.strain() + 0.41 * step;
      ++checked;
      d.go(next, 1);
    }
  }
  EXPECT_EQ(checked, 8 * 29);
}

TEST(MenegottoPinto, RevertLeavesTheCommittedState) {
  auto m = make({{"a1", 0.02}});
  StrainDriver d(*m);
  d.go(4.0 * ey, 10);
  expect_revert_restores(*m, -10.0 * ey, 1e-4);  // a reversal in the reverted trial
  d.go(-3.0 * ey, 10);
  expect_revert_restores(*m, 8.0 * ey, -1e-4);
}

TEST(MenegottoPinto, CheckpointRoundTripIsBitIdentical) {
  auto m = make({{"a1", 0.02}, {"a3", 0.01}});
  StrainDriver d(*m);
  d.go(4.0 * ey, 9);
  d.go(-6.0 * ey, 13);
  d.go(1.0 * ey, 4);
  m->trial(3e-5);
  expect_checkpoint_round_trip(*m, {-1e-4, 2e-3, -5e-3, 1e-4, 7e-3});
}

TEST(MenegottoPinto, InputErrorsNameTheParameter) {
  auto message = [](std::vector<std::pair<std::string, double>> extra) {
    try {
      make(std::move(extra));
    } catch (const chord::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"cR1", 1.0}}).find("cR1"), std::string::npos);
  EXPECT_NE(message({{"R0", -1.0}}).find("R0"), std::string::npos);
  EXPECT_NE(message({{"a2", 0.0}}).find("a2"), std::string::npos);
  EXPECT_NE(message({{"a1", -0.1}}).find("a1"), std::string::npos);
  EXPECT_THROW(
      chord::concrete_steel::make_menegotto_pinto(params(
          chord::concrete_steel::menegotto_pinto_schema(), {{"fy", fy}, {"E", E}, {"b", 1.0}})),
      chord::InputError);
  EXPECT_EQ(message({}), "no error");
}

}  // namespace
