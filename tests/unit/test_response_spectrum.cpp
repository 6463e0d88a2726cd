// Intensity measures of batch plans: Sa of a linear oscillator against closed forms.
#include <gtest/gtest.h>

#include <chord/app/plugin_loader.hpp>
#include <chord/app/response_spectrum.hpp>
#include <cmath>
#include <numbers>

using namespace chord;

namespace {

Curve harmonic_record(double amplitude, double omega, double duration, double dt) {
  std::vector<double> t, a;
  for (double x = 0.0; x <= duration + 1e-12; x += dt) {
    t.push_back(x);
    a.push_back(amplitude * std::sin(omega * x));
  }
  return Curve(t, a);
}

/// Sa with the registered default integrator (Newmark's average acceleration), as batch
/// plans compute it: the built-in plugins loaded for each call.
double spectral_acceleration(const Curve& ground, double period, double damping,
                             double until = 0.0) {
  PluginLibraries libraries;
  Registry registry;
  libraries.load_standard(registry);
  const auto integrator = default_integrator(registry, SourceMark{}, "test");
  return chord::spectral_acceleration(ground, period, damping, *integrator, until);
}

}  // namespace

// At resonance the steady amplitude of u'' + 2 xi w u' + w^2 u = -A sin(w t) is
// A / (2 xi w^2), so Sa = A / (2 xi); the transient decays as exp(-xi w t), after 100 periods
// exp(-0.05 * 2 pi * 100) ~ 1e-14. The record is sampled at T/200, so its linear
// interpolation loses (w dt)^2 / 8 = 0.012 % of the amplitude; 0.2 % covers that and the
// period error of the integration.
TEST(ResponseSpectrum, ResonantHarmonicGivesAOverTwoXi) {
  const double period = 0.8, omega = 2.0 * std::numbers::pi / period;
  const Curve record = harmonic_record(0.3, omega, 100 * period, period / 200);
  EXPECT_NEAR(spectral_acceleration(record, period, 0.05), 0.3 / 0.1, 0.002 * 3.0);
}

// A very stiff oscillator follows the ground: Sa -> PGA as T -> 0. For a harmonic ground
// motion of frequency wg the static-like amplification is 1 / (1 - (wg / w)^2) = 1.0004 for
// T = 0.01 s against a 0.5 s record period (plus the transient's share, of the same order).
TEST(ResponseSpectrum, StiffOscillatorGivesThePga) {
  const Curve record = harmonic_record(0.25, 2.0 * std::numbers::pi / 0.5, 20.0, 0.005);
  EXPECT_NEAR(spectral_acceleration(record, 0.01, 0.05), peak_ground_acceleration(record),
              0.25 * 0.005);
}

// Only the first `until` seconds count.
TEST(ResponseSpectrum, UntilLimitsTheRecord) {
  Curve record({0.0, 1.0, 2.0, 3.0}, {0.0, 0.1, 0.0, -0.5});
  EXPECT_DOUBLE_EQ(peak_ground_acceleration(record), 0.5);
  EXPECT_DOUBLE_EQ(peak_ground_acceleration(record, 2.5), 0.1);
  EXPECT_LT(spectral_acceleration(record, 1.0, 0.05, 2.0),
            spectral_acceleration(record, 1.0, 0.05));
}
