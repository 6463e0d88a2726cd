#include <algorithm>
#include <chord/app/fragility.hpp>
#include <cmath>
#include <limits>

namespace chord {

LognormalFit fit_lognormal(const std::vector<double>& collapsed,
                           const std::vector<double>& survived) {
  LognormalFit fit;
  if (collapsed.size() < 2) return fit;
  std::vector<double> x, c;
  for (double v : collapsed) x.push_back(std::log(v));
  for (double v : survived) c.push_back(std::log(v));
  double mean = 0.0;
  for (double v : x) mean += v;
  mean /= static_cast<double>(x.size());
  double ss = 0.0;
  for (double v : x) ss += (v - mean) * (v - mean);
  double mu = mean, beta = std::sqrt(ss / static_cast<double>(x.size()));
  if (beta <= 0.0) return fit;
  if (!c.empty()) {
    const auto log_likelihood = [&](double m, double b) {
      double l = 0.0;
      for (double v : x) l += -std::log(b) - 0.5 * ((v - m) / b) * ((v - m) / b);
      for (double v : c) l += std::log(0.5 * std::erfc((v - m) / (b * std::sqrt(2.0))) + 1e-300);
      return l;
    };
    // Grid search in (mu, ln beta), 41 x 41 points, refined five times around the best.
    double best = log_likelihood(mu, beta);
    double half_mu = 3.0, half_lb = 2.0, centre_lb = std::log(beta);
    for (int round = 0; round < 6; ++round) {
      const double m0 = mu, lb0 = centre_lb;
      for (int i = -20; i <= 20; ++i)
        for (int j = -20; j <= 20; ++j) {
          const double m = m0 + half_mu * i / 20.0, lb = lb0 + half_lb * j / 20.0;
          const double l = log_likelihood(m, std::exp(lb));
          if (l > best) {
            best = l;
            mu = m;
            centre_lb = lb;
          }
        }
      half_mu /= 8.0;
      half_lb /= 8.0;
    }
    beta = std::exp(centre_lb);
  }
  fit.median = std::exp(mu);
  fit.dispersion = beta;
  fit.valid = true;
  return fit;
}

}  // namespace chord
