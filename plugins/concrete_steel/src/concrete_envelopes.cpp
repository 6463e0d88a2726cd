/// \file concrete_envelopes.cpp
/// Kent-Scott-Park and Mander compression envelopes, linear tension softening
/// (equations in concrete_envelopes.hpp).

#include <chord_concrete_steel/concrete_envelopes.hpp>
#include <cmath>

namespace chord::concrete_steel {

CurvePoint KentScottParkEnvelope::at(double strain) const {
  if (strain >= eps_c0_) {  // parabola (Hognestad form of Kent & Park's ascending branch)
    const double eta = strain / eps_c0_;
    return {fc_ * (2.0 * eta - eta * eta), 2.0 * fc_ * (1.0 - eta) / eps_c0_};
  }
  if (strain >= eps_cu_) {  // linear softening to fcu at eps_cu
    const double slope = (fcu_ - fc_) / (eps_cu_ - eps_c0_);
    return {fc_ + slope * (strain - eps_c0_), slope};
  }
  return {fcu_, 0.0};
}

CurvePoint ManderEnvelope::at(double strain) const {
  if (strain < eps_cu_) return {fcu_, 0.0};
  const double r = exponent();
  const double x = strain / eps_cc_;
  const double xr = std::pow(x, r);
  const double denominator = r - 1.0 + xr;
  // d/de [fcc x r/(r-1+x^r)] = (fcc/eps_cc) r (r-1)(1 - x^r)/(r-1+x^r)^2
  return {fcc_ * x * r / denominator,
          fcc_ / eps_cc_ * r * (r - 1.0) * (1.0 - xr) / (denominator * denominator)};
}

CurvePoint TensionEnvelope::at(double x) const {
  const double cracking = ft / Ec;
  if (x <= cracking) return {Ec * x, Ec};
  const double stress = ft - Ets * (x - cracking);
  if (stress > 0.0) return {stress, -Ets};
  return {0.0, 0.0};
}

}  // namespace chord::concrete_steel
