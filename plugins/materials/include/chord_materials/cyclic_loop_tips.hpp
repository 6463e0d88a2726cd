#pragma once
/// \file cyclic_loop_tips.hpp
/// The cyclic curve of the multisurface model (thesis 4.2.2) as the curve through the tips of
/// stabilised loops (the definition of thesis 4.1, fig. 4.2), and the surface radii that
/// give it. Derivation in docs/derivations/multisurface.md, "Tips of stabilised loops".
///
/// In the stabilised state (w = 1) the radii are kappa_b(e) = c + H e + r(e), with c + H e
/// the final straight line and r = 0 beyond its start. Strain cycling at plastic strain
/// amplitude x (range D = 2x) stabilises, by eq. 4.4, on the leading edge F with
/// F(e) + F(e + D) = 2 kappa_b(e + D) (the loop is symmetric), whose value at e = 0 is
///   tip(x) = c + H x + 2 sum_{k >= 1} (-1)^(k+1) r(2 k x),
/// not kappa_b(x): the radius of surface e is not the stress of the tip reached with plastic
/// strain amplitude e (the branch after a reversal is F(e) - 2 kappa(e), not Masing's).
/// radii_from_loop_tips() finds the radii whose tips lie on a given curve.

#include <algorithm>
#include <chord_materials/piecewise_cubic_curve.hpp>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace chord::materials {

/// Stress at the tips of the stabilised loop of plastic strain amplitude x >= 0 for the
/// radius function `radii` (eq. 4.4 with w = 1; exact, a finite sum since r = 0 on the line).
double stabilised_tip(const PiecewiseCubicCurve& radii, double x);

/// The radius function kappa_b (eq. 4.6) whose stabilised-loop tips pass through the points
/// of `tips` (a curve of stress against plastic strain amplitude with n >= 2 points, ending
/// on the line of the bounding surface). The radii have n points: at 0 the tips' value, at
/// twice the tips' abscissae (the tip at amplitude x depends on the radii at 2x, 4x, ...)
/// values solved by Newton's method so that stabilised_tip(x_i) = tips(x_i) at the interior
/// points, and the last two on the tips' straight line (so the bounding surface is the same).
/// Throws std::invalid_argument if no non-decreasing solution is found.
PiecewiseCubicCurve radii_from_loop_tips(const std::vector<CurvePoint>& tip_points);

}  // namespace chord::materials
