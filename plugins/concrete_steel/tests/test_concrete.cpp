// Unit tests of `concrete`: the Kent-Scott-Park envelope (Kent & Park 1971; Scott, Park &
// Priestley 1982) and linear tension softening against their closed forms, and the cyclic
// rules of Yassin (1994) as documented in docs/materials.md: focal point R, unloading from
// the compression envelope, reloading onto it at the most compressive strain reached, crack
// opening and closing. Compression negative.

#include <gtest/gtest.h>

#include <chord_beam/section_shape.hpp>
#include <chord/errors.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <chord_concrete_steel/yassin_concrete.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "material_test_support.hpp"

namespace {

using chord::UniaxialMaterial;
using chord::concrete_steel::YassinConcrete;
using namespace concrete_steel_test;

// fc = -30, eps_c0 = -0.002 (Ec = 30000), fcu = -6 at eps_cu = -0.006, lambda = 0.1,
// ft = 3, Ets = 1500 (zero tension 0.002 past cracking).
constexpr double fc = -30.0, eps_c0 = -0.002, fcu = -6.0, eps_cu = -0.006, lambda = 0.1;
constexpr double ft = 3.0, Ets = 1500.0, Ec = 2.0 * fc / eps_c0;

std::unique_ptr<UniaxialMaterial> make(std::vector<std::pair<std::string, double>> extra = {}) {
  std::vector<std::pair<std::string, double>> v = {
      {"fc", fc},         {"eps_c0", eps_c0}, {"fcu", fcu}, {"eps_cu", eps_cu},
      {"lambda", lambda}, {"ft", ft},         {"Ets", Ets}};
  for (auto& e : extra) {
    bool replaced = false;
    for (auto& x : v)
      if (x.first == e.first) x.second = e.second, replaced = true;
    if (!replaced) v.push_back(e);
  }
  return chord::concrete_steel::make_concrete(params(chord::concrete_steel::concrete_schema(), v));
}

/// Kent-Scott-Park envelope, written out again from the papers.
double ksp(double e) {
  if (e >= eps_c0) return fc * (2.0 * e / eps_c0 - (e / eps_c0) * (e / eps_c0));
  if (e >= eps_cu) return fc + (fcu - fc) * (e - eps_c0) / (eps_cu - eps_c0);
  return fcu;
}
/// Tension envelope from the tension origin.
double tension(double x) { return x <= ft / Ec ? Ec * x : std::max(0.0, ft - Ets * (x - ft / Ec)); }

// Focal point R (Yassin 1994): s = Ec e meets the line of slope lambda Ec through (eps_cu, fcu).
const double eps_R = (fcu - lambda * Ec * eps_cu) / (Ec * (1.0 - lambda));
const double sig_R = Ec * eps_R;

TEST(Concrete, FocalPointOnTheInitialTangentAndTheCrushingLine) {
  auto m = make();
  auto& c = dynamic_cast<YassinConcrete&>(*m);
  EXPECT_NEAR(c.focal_strain(), eps_R, 1e-18);
  EXPECT_NEAR(eps_R, 12.0 / 27000.0, 1e-18);  // (-6 + 18)/(30000 * 0.9)
  // The reloading line from the crushing point has slope lambda Ec.
  EXPECT_NEAR(c.reloading_line(eps_cu).slope, lambda * Ec, 1e-9);
  EXPECT_EQ(m->young_modulus(), Ec);
  EXPECT_EQ(chord::yield_stress_of(*m), 0.0);
  EXPECT_NEAR(m->shear_modulus(), Ec / 2.4, 1e-9);  // nu = 0.2 by default
}

TEST(Concrete, MonotonicCompressionEqualsKentScottPark) {
  for (double target : {-0.0005, -0.002, -0.003, -0.006, -0.01}) {
    auto one = make();  // a single increment
    EXPECT_NEAR(one->trial(target).stress, ksp(target), 1e-10) << target;
    auto many = make();  // 500 committed steps
    StrainDriver d(*many);
    const std::vector<double> s = d.go(target, 500);
    for (std::size_t i = 0; i < s.size(); ++i) {
      const double e = target * static_cast<double>(i + 1) / 500.0;
      EXPECT_NEAR(s[i], ksp(e), 1e-10) << e;
    }
  }
}

TEST(Concrete, MonotonicTensionEqualsLinearSoftening) {
  auto m = make();
  StrainDriver d(*m);
  const std::vector<double> s = d.go(0.003, 600);
  double peak = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = 0.003 * static_cast<double>(i + 1) / 600.0;
    EXPECT_NEAR(s[i], tension(e), 1e-10) << e;
    peak = std::max(peak, s[i]);
  }
  EXPECT_NEAR(peak, ft, 1e-10);  // the path passes through the cracking point ft/Ec = 1e-4
  EXPECT_EQ(s.back(), 0.0);      // beyond 1e-4 + 0.002 the crack is open
}

TEST(Concrete, UnloadingFromTheCompressionEnvelope) {
  auto m = make();
  StrainDriver d(*m);
  const double eps_m = -0.003;  // on the softening branch
  d.go(eps_m, 30);
  const double sig_m = ksp(eps_m);
  EXPECT_NEAR(sig_m, -24.0, 1e-12);
  // Reloading line through R and (eps_m, s_m); it crosses zero stress at eps_0.
  const double Er = (sig_m - sig_R) / (eps_m - eps_R);
  const double eps_0 = eps_m - sig_m / Er;
  // Unloading starts with the initial modulus ...
  EXPECT_EQ(m->trial(1e-6).tangent, Ec);
  m->revert();
  const double knee = -0.5 * sig_m / (Ec - 0.5 * Er);  // meets Er/2 (e - eps_0) there
  const std::vector<double> s = d.go(eps_0, 400);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = eps_m + (eps_0 - eps_m) * static_cast<double>(i + 1) / 400.0;
    const double expected = e - eps_m < knee ? sig_m + Ec * (e - eps_m) : 0.5 * Er * (e - eps_0);
    EXPECT_NEAR(s[i], expected, 1e-10) << e;
  }
  // ... and reaches zero stress at eps_0, the tension origin.
  EXPECT_NEAR(s.back(), 0.0, 1e-12);
  EXPECT_NEAR(m->trial(1e-6).tangent, Ec, 1e-9);  // uncracked tension from eps_0
  EXPECT_NEAR(m->trial(1e-5).stress, Ec * 1e-5, 1e-10);
  m->revert();
}

TEST(Concrete, ReloadingReturnsToTheEnvelopeAtTheMostCompressiveStrain) {
  auto m = make();
  StrainDriver d(*m);
  const double eps_m = -0.0015;  // on the parabola
  d.go(eps_m, 15);
  const double sig_m = ksp(eps_m);
  const double Er = (sig_m - sig_R) / (eps_m - eps_R);
  const double eps_0 = eps_m - sig_m / Er;
  d.go(eps_0, 200);  // unload to zero stress
  // Reload: the predictor Ec (e - eps_0) falls below the reloading line at once, since that
  // line passes through (eps_0, 0) itself: s = Er (e - eps_0) all the way to (eps_m, s_m).
  const std::vector<double> s = d.go(eps_m, 300);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = eps_0 + (eps_m - eps_0) * static_cast<double>(i + 1) / 300.0;
    EXPECT_NEAR(s[i], Er * (e - eps_0), 1e-10) << e;
  }
  EXPECT_NEAR(s.back(), sig_m, 1e-10);  // back on the envelope at eps_m
  // Further compression follows the envelope again, and eps_m moves with it.
  const std::vector<double> t = d.go(-0.004, 100);
  for (std::size_t i = 0; i < t.size(); ++i) {
    const double e = eps_m + (-0.004 - eps_m) * static_cast<double>(i + 1) / 100.0;
    EXPECT_NEAR(t[i], ksp(e), 1e-10) << e;
  }
  EXPECT_EQ(dynamic_cast<YassinConcrete&>(*m).committed_min_strain(), -0.004);
}

TEST(Concrete, PartialUnloadingReloadsWithTheInitialModulusThenAlongTheReloadingLine) {
  auto m = make();
  StrainDriver d(*m);
  const double eps_m = -0.0025;
  d.go(eps_m, 25);
  const double sig_m = ksp(eps_m);
  const double Er = (sig_m - sig_R) / (eps_m - eps_R);
  const double eps_0 = eps_m - sig_m / Er;
  // Unload part way, onto the Er/2 line.
  const double e1 = 0.5 * (eps_m + eps_0);
  d.go(e1, 50);
  const double s1 = 0.5 * Er * (e1 - eps_0);
  EXPECT_NEAR(d.last().stress, s1, 1e-10);
  // Reload: first Ec, then the reloading line, meeting it where s1 + Ec (e - e1) = s_m + Er (e -
  // eps_m).
  const double meet = (sig_m - Er * eps_m - s1 + Ec * e1) / (Ec - Er);
  const std::vector<double> s = d.go(eps_m, 200);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double e = e1 + (eps_m - e1) * static_cast<double>(i + 1) / 200.0;
    const double expected = e > meet ? s1 + Ec * (e - e1) : sig_m + Er * (e - eps_m);
    EXPECT_NEAR(s[i], expected, 1e-10) << e;
  }
  EXPECT_NEAR(s.back(), sig_m, 1e-10);
}

TEST(Concrete, TensionCrackingSoftensThenTheCapacityIsGone) {
  auto m = make();
  StrainDriver d(*m);
  // Crack and soften part way: x = 5e-4, s = 3 - 1500 * 4e-4 = 2.4.
  d.go(5e-4, 50);
  EXPECT_NEAR(d.last().stress, 2.4, 1e-10);
  // Unloading and reloading in tension follow the secant to the tension origin.
  d.go(2.5e-4, 25);
  EXPECT_NEAR(d.last().stress, 1.2, 1e-10);
  EXPECT_NEAR(d.last().tangent, 2.4 / 5e-4, 1e-6);
  d.go(5e-4, 25);
  EXPECT_NEAR(d.last().stress, 2.4, 1e-10);
  d.go(7e-4, 20);  // past the largest crack strain: the softening branch again
  EXPECT_NEAR(d.last().stress, 3.0 - 1500.0 * 6e-4, 1e-10);
  // Open the crack fully, close it: compression from the tension origin on the envelope.
  d.go(0.003, 100);
  EXPECT_EQ(d.last().stress, 0.0);
  d.go(-0.001, 100);
  EXPECT_NEAR(d.last().stress, ksp(-0.001), 1e-10);
  // Back to tension: no capacity left (the secant of a fully open crack is zero).
  const double eps_0 = dynamic_cast<YassinConcrete&>(*m).reloading_line(-0.001).zero_stress_strain;
  d.go(eps_0, 100);
  EXPECT_NEAR(d.last().stress, 0.0, 1e-12);
  const std::vector<double> s = d.go(0.004, 100);
  for (double x : s) EXPECT_EQ(x, 0.0);
}

TEST(Concrete, TensionEnvelopeStartsAtTheZeroStressStrainAfterCompression) {
  auto m = make();
  StrainDriver d(*m);
  d.go(-0.003, 30);
  const double eps_0 = dynamic_cast<YassinConcrete&>(*m).reloading_line(-0.003).zero_stress_strain;
  d.go(eps_0, 100);
  const std::vector<double> s = d.go(eps_0 + 3e-4, 300);
  for (std::size_t i = 0; i < s.size(); ++i) {
    const double x = 3e-4 * static_cast<double>(i + 1) / 300.0;
    EXPECT_NEAR(s[i], tension(x), 1e-9) << x;
  }
}

TEST(Concrete, OneIncrementAcrossBranchesEqualsManySmallSteps) {
  // A monotonic increment may cross several branches (unloading at Ec, the Er/2 line, crack
  // opening; or the secant, crack closure, the reloading line, the envelope): its result must
  // be that of the incremental path, whatever the iterations of a step try.
  const std::vector<std::pair<double, double>> paths = {
      {-0.003, 0.0005}, {0.0008, -0.004}, {-0.0015, -0.0007}, {-0.0052, 0.002}};
  for (const auto& [first, second] : paths) {
    auto one = make();
    auto many = make();
    StrainDriver a(*one), b(*many);
    a.go(first, 40);
    b.go(first, 40);
    a.go(second, 1);
    b.go(second, 2000);
    EXPECT_NEAR(a.last().stress, b.last().stress, 1e-10) << first << " -> " << second;
  }
}

TEST(Concrete, TangentIsTheDerivativeOfStressAlongACyclicPath) {
  auto m = make();
  StrainDriver d(*m);
  // Strain targets crossing every branch: envelope, unloading (Ec and Er/2), tension, cracked
  // secant, crack closure, reloading line, softening envelope.
  const std::vector<double> targets = {-0.0013, 0.00003, -0.0024, 0.0006,  -0.0031, -0.0012,
                                       -0.0045, 0.0013,  -0.0052, -0.0007, -0.0075, 0.001};
  const double h = 1e-9;
  int checked = 0;
  for (double target : targets) {
    const double start = d.strain();
    for (int i = 1; i <= 37; ++i) {
      const double next = start + (target - start) * i / 37.0;
      const double step = next - d.strain();
      // Probe a little ahead in the direction of travel, between the committed points.
      auto [fd, tangent] = fd_and_tangent(*m, 0.37 * step, h);
      EXPECT_NEAR(fd, tangent, 1e-6 * Ec) << "at strain " << d.strain() + 0.37 * step;
      ++checked;
      d.go(next, 1);
    }
  }
  EXPECT_EQ(checked, 12 * 37);
}

TEST(Concrete, RevertLeavesTheCommittedState) {
  auto m = make();
  StrainDriver d(*m);
  d.go(-0.0025, 10);
  expect_revert_restores(*m, -0.01, 1e-4);  // a wild trial onto the residual branch
  d.go(0.0004, 10);
  expect_revert_restores(*m, 0.01, -1e-4);
}

TEST(Concrete, CheckpointRoundTripIsBitIdentical) {
  auto m = make();
  StrainDriver d(*m);
  d.go(-0.0031, 17);
  d.go(0.0007, 9);
  d.go(-0.0011, 5);
  m->trial(-3e-5);  // a pending trial is saved too
  expect_checkpoint_round_trip(*m, {-2e-4, 3e-4, -0.002, 0.001, 1e-4});
}

TEST(Concrete, InputErrorsNameTheParameter) {
  auto message = [](std::vector<std::pair<std::string, double>> extra) {
    try {
      make(std::move(extra));
    } catch (const chord::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({{"fc", 30.0}}).find("must be negative"), std::string::npos);
  EXPECT_NE(message({{"fc", 30.0}}).find("test.yaml:7:3"), std::string::npos);
  EXPECT_NE(message({{"eps_c0", 0.002}}).find("eps_c0"), std::string::npos);
  EXPECT_NE(message({{"eps_cu", -0.001}}).find("beyond eps_c0"), std::string::npos);
  EXPECT_NE(message({{"fcu", -40.0}}).find("fcu"), std::string::npos);
  EXPECT_NE(message({{"fcu", 1.0}}).find("fcu"), std::string::npos);
  EXPECT_NE(message({{"lambda", 0.0}}).find("lambda"), std::string::npos);
  // lambda Ec |eps_cu| = 0.02 * 30000 * 0.006 = 3.6 < |fcu| = 6: R would be in compression.
  EXPECT_NE(message({{"lambda", 0.02}}).find("too small"), std::string::npos);
  EXPECT_NE(message({{"ft", -1.0}}).find("ft"), std::string::npos);
  EXPECT_EQ(message({}), "no error");
}

TEST(Concrete, DefaultsFollowTheSchema) {
  auto m = chord::concrete_steel::make_concrete(
      params(chord::concrete_steel::concrete_schema(), {{"fc", -40.0}}));
  auto& c = dynamic_cast<YassinConcrete&>(*m);
  EXPECT_EQ(m->young_modulus(), 40000.0);  // 2 fc / eps_c0, eps_c0 = -0.002
  EXPECT_EQ(c.envelope().crushing_strain(), -0.0035);
  EXPECT_NEAR(c.envelope().at(-0.0035).stress, -8.0, 1e-12);  // fcu = 0.2 fc
  EXPECT_EQ(c.tension().ft, 4.0);                             // 0.1 |fc|
  EXPECT_EQ(c.tension().Ets, 2000.0);                         // ft / 0.002
}

}  // namespace
