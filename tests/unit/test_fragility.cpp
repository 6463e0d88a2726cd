// The lognormal collapse fragility of an IDA (kernel/src/fragility.cpp).
#include <gtest/gtest.h>

#include <chord/app/fragility.hpp>
#include <cmath>
#include <numbers>

using namespace chord;

// Without censored records the maximum-likelihood fit is the closed form: median =
// exp(mean ln x), dispersion = the (population) standard deviation of ln x. For x = e^-1,
// 1, e^1: median 1, dispersion sqrt(2/3).
TEST(Fragility, UncensoredIsTheClosedForm) {
  const LognormalFit fit = fit_lognormal({std::exp(-1.0), 1.0, std::exp(1.0)}, {});
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.median, 1.0, 1e-12);
  EXPECT_NEAR(fit.dispersion, std::sqrt(2.0 / 3.0), 1e-12);
}

// Records that survived the whole ladder say the collapse intensity is above their top: the
// fit moves up. For the censored likelihood the stationarity conditions can be checked
// directly: d lnL / d mu = sum z_i / beta + sum h(z_j) / beta = 0 with the hazard
// h(z) = phi(z) / (1 - Phi(z)); the grid is refined to 6 / 8^5 ~ 1e-4 in mu, so the
// gradient is zero to about 1e-3 relative to its terms.
TEST(Fragility, CensoredRecordsRaiseTheMedian) {
  const std::vector<double> collapsed = {0.6, 0.8, 1.0, 1.25, 1.5};
  const LognormalFit plain = fit_lognormal(collapsed, {});
  const LognormalFit fit = fit_lognormal(collapsed, {2.0, 2.0});
  ASSERT_TRUE(fit.valid);
  EXPECT_GT(fit.median, plain.median);
  const double mu = std::log(fit.median), beta = fit.dispersion;
  double gradient = 0.0, scale = 0.0;
  for (double x : collapsed) {
    gradient += (std::log(x) - mu) / beta;
    scale += std::abs(std::log(x) - mu) / beta;
  }
  const double z = (std::log(2.0) - mu) / beta;
  const double hazard = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi) /
                        (0.5 * std::erfc(z / std::sqrt(2.0)));
  gradient += 2.0 * hazard;
  EXPECT_NEAR(gradient / scale, 0.0, 1e-3);
}

TEST(Fragility, OneCollapseIsNotEnough) { EXPECT_FALSE(fit_lognormal({0.6}, {1.2}).valid); }
