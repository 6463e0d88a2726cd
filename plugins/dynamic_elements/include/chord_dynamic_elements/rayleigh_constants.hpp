#pragma once
/// \file rayleigh_constants.hpp
/// Rayleigh damping constants from target critical damping ratios (thesis 6.3.4.1,
/// eq. 6.19): ξ(ω) = a1/(2ω) + a2·ω/2, with C = a1·M + a2·K (eq. 6.16). Header-only.
///
///   one frequency, mass-proportional:       a1 = 2ξω,  a2 = 0
///   one frequency, stiffness-proportional:  a1 = 0,    a2 = 2ξ/ω
///   two frequencies (ξ1 at ω1, ξ2 at ω2):   a1 = 2ω1ω2(ξ1ω2 − ξ2ω1)/(ω2² − ω1²),
///                                           a2 = 2(ξ2ω2 − ξ1ω1)/(ω2² − ω1²)
/// Thesis 6.5.3: 5 % at ω1 = 15.47 rad/s gives a1 = 1.547 or a2 = 0.006464.

#include <cmath>
#include <stdexcept>

namespace chord::dynamics {

struct RayleighConstants {
  double a1 = 0.0;  ///< mass-proportional constant (1/time)
  double a2 = 0.0;  ///< stiffness-proportional constant (time)
};

enum class RayleighProportion { mass, stiffness };

/// Eq. 6.19: the critical damping ratio the constants give at circular frequency ω.
double rayleigh_damping_ratio(const RayleighConstants& c, double omega);

/// One target ratio ξ at one circular frequency ω, all mass- or all stiffness-proportional.
RayleighConstants rayleigh_constants(double xi, double omega, RayleighProportion kind);

/// Ratios ξ1 at ω1 and ξ2 at ω2 met exactly (eq. 6.19 written at both frequencies).
RayleighConstants rayleigh_constants(double xi1, double omega1, double xi2, double omega2);

}  // namespace chord::dynamics
