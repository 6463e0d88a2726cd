#pragma once
/// \file fragility.hpp
/// Collapse fragility of an IDA: a lognormal distribution of the collapse intensity,
/// P(collapse | IM = x) = Phi(ln(x / median) / dispersion).

#include <vector>

namespace chord {

struct LognormalFit {
  double median = 0.0;
  double dispersion = 0.0;  ///< standard deviation of ln IM
  bool valid = false;       ///< false: fewer than two collapses (no dispersion to estimate)
};

/// Maximum-likelihood fit of collapse intensities `collapsed`, with the records that did not
/// collapse up to the top of their ladder (`survived`: the highest intensity each reached)
/// as right-censored observations: L = prod phi(z_i)/beta * prod (1 - Phi(z_j)). Without
/// survivors this is the closed form median = exp(mean ln x), dispersion = sqrt(mean of
/// (ln x - mean)^2); with them a deterministic grid search refined around the best point.
LognormalFit fit_lognormal(const std::vector<double>& collapsed,
                           const std::vector<double>& survived);

}  // namespace chord
