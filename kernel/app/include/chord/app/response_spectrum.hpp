#pragma once
/// \file response_spectrum.hpp
/// Intensity measures of a ground-motion record for batch plans (IDA): the peak ground
/// acceleration and the elastic pseudo-spectral acceleration Sa(T, xi) of a linear
/// single-degree-of-freedom oscillator, integrated by a registered time integrator (the
/// default one: Newmark's average acceleration) — the same scheme the analyses use.

#include <chord/core/curve.hpp>
#include <chord/integrator.hpp>
#include <chord/registry.hpp>
#include <memory>

namespace chord {

/// Sa = omega^2 max|u| of u'' + 2 xi omega u' + omega^2 u = -a_g(t), at rest at the curve's
/// start, over the curve's times up to `until` (the record's end when until <= 0), with
/// steps of at most T/100 and the record's own spacing, a_g interpolated linearly. Each step
/// is solved exactly (the oscillator is linear and the integrator's kinematics affine in
/// the displacement increment). With Newmark's average acceleration the period error is
/// below (omega h)^2/12 = 0.03 %. In the record's units.
double spectral_acceleration(const Curve& ground, double period, double damping,
                             TimeIntegrator& integrator, double until = 0.0);

/// The integrator its plugin declared the default, with its default parameters; throws
/// InputError (at `mark`, naming `entity`) when no plugin declares one.
std::unique_ptr<TimeIntegrator> default_integrator(const Registry& registry, const SourceMark& mark,
                                                   const std::string& entity);

/// max |a_g| over the curve's times up to `until` (the whole record when until <= 0).
double peak_ground_acceleration(const Curve& ground, double until = 0.0);

}  // namespace chord
