// Unit tests of `confined_concrete`: Mander, Priestley & Park (1988) confined strength (eq. 29
// for equal lateral stresses; the five-parameter surface for unequal ones), the Popovics curve
// of the envelope, Priestley's ultimate strain, and the Yassin cyclic rules over it.

#include <gtest/gtest.h>

#include <chord/errors.hpp>
#include <chord_concrete_steel/mander_confinement.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <chord_concrete_steel/yassin_concrete.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "material_test_support.hpp"

namespace {

using chord::UniaxialMaterial;
using chord::concrete_steel::mander_confined_strength;
using chord::concrete_steel::YassinConcrete;
using namespace concrete_steel_test;

constexpr double fc = -30.0, eps_c0 = -0.002, Ec = 27386.0, fl = 3.0, eps_cu = -0.02;
constexpr double ft = 2.0, Ets = 1000.0, lambda = 0.1;

std::unique_ptr<UniaxialMaterial> make(std::vector<std::pair<std::string, double>> v) {
  return chord::concrete_steel::make_confined_concrete(
      params(chord::concrete_steel::confined_concrete_schema(), v));
}
std::unique_ptr<UniaxialMaterial> make_default() {
  return make({{"fc", fc},
               {"eps_c0", eps_c0},
               {"Ec", Ec},
               {"fl", fl},
               {"eps_cu", eps_cu},
               {"ft", ft},
               {"Ets", Ets},
               {"lambda", lambda}});
}

// Mander et al. (1988) eq. 29 and 5, written out again.
const double fcc = fc * (-1.254 + 2.254 * std::sqrt(1.0 + 7.94 * fl / -fc) - 2.0 * fl / -fc);
const double eps_cc = eps_c0 * (1.0 + 5.0 * (fcc / fc - 1.0));
const double r = Ec / (Ec - fcc / eps_cc);
double popovics(double e) {
  if (e < eps_cu) return 0.0;  // fcu = 0 by default: crushed
  const double x = e / eps_cc;
  return fcc * x * r / (r - 1.0 + std::pow(x, r));
}

TEST(ConfinedConcrete, EqualConfinementStrengthIsManderEquation29) {
  EXPECT_NEAR(mander_confined_strength(30.0, 3.0), 30.0 * 1.5650140,
              1e-5);  // by hand: sqrt(1.794) = 1.339403
  EXPECT_NEAR(fcc, -30.0 * 1.5650140, 1e-5);
  auto m = make_default();
  auto& c = dynamic_cast<YassinConcrete&>(*m);
  EXPECT_NEAR(c.envelope().at(eps_cc).stress, fcc, 1e-10);  // the peak at eps_cc
  EXPECT_NEAR(c.envelope().at(eps_cc).tangent, 0.0, 1e-9);
  EXPECT_EQ(m->young_modulus(), Ec);
}

TEST(ConfinedConcrete, FiveParameterSurfaceAgreesWithTheClosedForms) {
  // Unconfined: the surface passes through uniaxial compression f'co (Elwi-Murray meridian
  // fitted there; the coefficients are given to 6 digits, so 1e-5).
  EXPECT_NEAR(mander_confined_strength(30.0, 0.0, 0.0), 30.0, 30.0 * 1e-5);
  // Equal lateral stresses: eq. 29 is Mander's closed form of the surface's compressive
  // meridian (1.254, 2.254, 7.94 are 3-4 digit fits): measured agreement 3.6e-5, so 1e-4.
  for (double ratio : {0.02, 0.05, 0.1, 0.2, 0.3}) {
    const double surface = mander_confined_strength(30.0, ratio * 30.0, ratio * 30.0);
    const double closed = mander_confined_strength(30.0, ratio * 30.0);
    EXPECT_NEAR(surface / closed, 1.0, 1e-4) << ratio;
  }
  // Unequal: between the equal cases of the smaller and of the larger stress.
  const double mixed = mander_confined_strength(30.0, 3.0, 1.5);
  EXPECT_GT(mixed, mander_confined_strength(30.0, 1.5, 1.5));
  EXPECT_LT(mixed, mander_confined_strength(30.0, 3.0, 3.0));
  EXPECT_EQ(mixed, mander_confined_strength(30.0, 1.5, 3.0));  // order does not matter
}

TEST(ConfinedConcrete, MonotonicEnvelopeIsThePopovicsCurve) {
  for (double target : {-0.001, eps_cc, -0.012, eps_cu, -0.025}) {
    auto one = make_default();
    EXPECT_NEAR(one->trial(target).stress, popovics(target), 1e-10) << target;
    auto many = make_default();
    StrainDriver d(*many);
    const std::vector<double> s = d.go(target, 500);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double e = target * static_cast<double>(i + 1) / 500.0;
      EXPECT_NEAR(s[i], popovics(e), 1e-10) << e;
    }
  }
}

TEST(ConfinedConcrete, MonotonicTensionIsLinearThenSoftening) {
  auto m = make_default();
  StrainDriver d(*m);
  const std::vector<double> s = d.go(0.003, 300);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = 0.003 * static_cast<double>(i + 1) / 300.0;
    const double expected = x <= ft / Ec ? Ec * x : std::max(0.0, ft - Ets * (x - ft / Ec));
    EXPECT_NEAR(s[i], expected, 1e-10) << x;
  }
}

TEST(ConfinedConcrete, YassinUnloadingAndReloadingOverTheManderEnvelope) {
  auto m = make_default();
  StrainDriver d(*m);
  const double s_cu = popovics(eps_cu);
  const double eps_R = (s_cu - lambda * Ec * eps_cu) / (Ec * (1.0 - lambda));
  const double eps_m = -0.01;
  d.go(eps_m, 100);
  const double sig_m = popovics(eps_m);
  const double Er = (sig_m - Ec * eps_R) / (eps_m - eps_R);
  const double eps_0 = eps_m - sig_m / Er;
  d.go(eps_0, 300);
  EXPECT_NEAR(d.last().stress, 0.0, 1e-10);
  const std::vector<double> s = d.go(eps_m, 300);  // reloading line back to (eps_m, s_m)
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = eps_0 + (eps_m - eps_0) * static_cast<double>(i + 1) / 300.0;
    EXPECT_NEAR(s[i], Er * (e - eps_0), 1e-10) << e;
  }
  d.go(-0.015, 50);
  EXPECT_NEAR(d.last().stress, popovics(-0.015), 1e-10);
}

TEST(ConfinedConcrete, CircularHoopsAndPriestleyUltimateStrain) {
  // rho_s = 0.01, fyh = 400, ke = 0.95 (default): f'l = 0.5 * 0.95 * 0.01 * 400 = 1.9.
  auto m = make({{"fc", fc}, {"Ec", Ec}, {"rho_s", 0.01}, {"fyh", 400.0}});
  auto& c = dynamic_cast<YassinConcrete&>(*m);
  const double fcc_h = -mander_confined_strength(30.0, 1.9);
  const double eps_cc_h = -0.002 * (1.0 + 5.0 * (fcc_h / fc - 1.0));
  EXPECT_NEAR(c.envelope().at(eps_cc_h).stress, fcc_h, 1e-10);
  // eps_su = 0.1 (default): eps_cu = -(0.004 + 1.4 * 0.01 * 400 * 0.1 / |fcc|).
  EXPECT_NEAR(c.envelope().crushing_strain(), -(0.004 + 0.56 / -fcc_h), 1e-15);
}

TEST(ConfinedConcrete, RectangularCoreFromTheFiveParameterSurface) {
  auto m = make({{"fc", fc}, {"Ec", Ec}, {"fl_x", 3.0}, {"fl_y", 1.5}, {"eps_cu", eps_cu}});
  auto& c = dynamic_cast<YassinConcrete&>(*m);
  const double fcc_r = -mander_confined_strength(30.0, 3.0, 1.5);
  const double eps_cc_r = -0.002 * (1.0 + 5.0 * (fcc_r / fc - 1.0));
  EXPECT_NEAR(c.envelope().at(eps_cc_r).stress, fcc_r, 1e-10);
}

TEST(ConfinedConcrete, TangentIsTheDerivativeOfStressAlongACyclicPath) {
  auto m = make_default();
  StrainDriver d(*m);
  const std::vector<double> targets = {-0.004, 0.0002, -0.009, -0.003, -0.013, 0.0011, -0.0171};
  const double h = 1e-9;
  for (double target : targets) {
    const double start = d.strain();
    for (int i = 1; i <= 31; ++i) {
      const double next = start + (target - start) * i / 31.0;
      const double step = next - d.strain();
      auto [fd, tangent] = fd_and_tangent(*m, 0.43 * step, h);
      EXPECT_NEAR(fd, tangent, 1e-6 * Ec) << "at strain " << d.strain() + 0.43 * step;
      d.go(next, 1);
    }
  }
}

TEST(ConfinedConcrete, RevertAndCheckpoint) {
  auto m = make_default();
  StrainDriver d(*m);
  d.go(-0.011, 20);
  expect_revert_restores(*m, -0.05, 1e-3);  // a wild trial past crushing
  d.go(-0.004, 7);
  m->trial(2e-4);
  expect_checkpoint_round_trip(*m, {-0.004, 0.003, -0.012, 0.001});
}

TEST(ConfinedConcrete, InputErrorsNameTheParameter) {
  auto message = [](std::vector<std::pair<std::string, double>> v) {
    try {
      make(std::move(v));
    } catch (const chord::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"eps_cu", eps_cu}}).find("give fcc, or fl"),
            std::string::npos);
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"fcc", -40.0}, {"fl", 2.0}, {"eps_cu", eps_cu}})
                .find("one way only"),
            std::string::npos);
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"fcc", -20.0}, {"eps_cu", eps_cu}}).find("fcc"),
            std::string::npos);
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"fl", 3.0}}).find("eps_cu"), std::string::npos);
  EXPECT_NE(
      message({{"fc", fc}, {"Ec", 3000.0}, {"fl", 3.0}, {"eps_cu", eps_cu}}).find("secant modulus"),
      std::string::npos);
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"fl", 3.0}, {"eps_cu", -0.005}}).find("eps_cu"),
            std::string::npos);
  EXPECT_NE(message({{"fc", 30.0}, {"Ec", Ec}, {"fl", 3.0}, {"eps_cu", eps_cu}}).find("negative"),
            std::string::npos);
  EXPECT_NE(message({{"fc", fc}, {"Ec", Ec}, {"fl_x", 3.0}, {"eps_cu", eps_cu}}).find("fl_y"),
            std::string::npos);
}

}  // namespace
