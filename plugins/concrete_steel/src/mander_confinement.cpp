/// \file mander_confinement.cpp
/// Mander, Priestley & Park (1988) confined strength: the closed form for equal lateral
/// stresses (eq. 29) and the five-parameter surface for unequal ones (eq. 30-33).

#include <algorithm>
#include <chord_concrete_steel/mander_confinement.hpp>
#include <cmath>

namespace chord::concrete_steel {

double mander_confined_strength(double fco, double fl) {
  const double ratio = fl / fco;
  return fco * (-1.254 + 2.254 * std::sqrt(1.0 + 7.94 * ratio) - 2.0 * ratio);
}

namespace {

/// tau_oct/f'co of the five-parameter surface at the normalized octahedral stress s
/// (tension positive) and Lode angle cos(theta), and the triaxial state's own tau_oct/f'co.
/// Returns the state's tau minus the surface's (> 0: outside the surface).
double surface_excess(double fco, double sigma1, double sigma2, double sigma3) {
  const double oct = (sigma1 + sigma2 + sigma3) / (3.0 * fco);
  const double d12 = sigma1 - sigma2, d23 = sigma2 - sigma3, d31 = sigma3 - sigma1;
  const double tau = std::sqrt(d12 * d12 + d23 * d23 + d31 * d31) / (3.0 * fco);
  const double cos_theta = (sigma1 / fco - oct) / (std::sqrt(2.0) * tau);
  // Meridians (Elwi & Murray 1979, Mander et al. eq. 32-33): tensile T, compressive C.
  const double T = 0.069232 - 0.661091 * oct - 0.049350 * oct * oct;
  const double C = 0.122965 - 1.150502 * oct - 0.315545 * oct * oct;
  // William-Warnke elliptic interpolation (Mander et al. eq. 30-31).
  const double D = 4.0 * (C * C - T * T) * cos_theta * cos_theta;
  const double surface =
      C * (0.5 * D / cos_theta + (2.0 * T - C) * std::sqrt(D + 5.0 * T * T - 4.0 * T * C)) /
      (D + (2.0 * T - C) * (2.0 * T - C));
  return tau - surface;
}

}  // namespace

double mander_confined_strength(double fco, double fl1, double fl2) {
  const double high = std::max(fl1, fl2), low = std::min(fl1, fl2);
  // Principal stresses, tension positive, sigma1 >= sigma2 >= sigma3 = -f'cc.
  auto excess = [&](double fcc) { return surface_excess(fco, -low, -high, -fcc); };
  // Bracket f'cc: inside the surface just above the largest lateral stress, outside far up.
  double lo = high + 1e-9 * fco;
  double hi = fco + 10.0 * high;
  while (excess(hi) < 0.0) hi *= 2.0;
  for (int i = 0; i < 200 && hi - lo > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (excess(mid) < 0.0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace chord::concrete_steel
