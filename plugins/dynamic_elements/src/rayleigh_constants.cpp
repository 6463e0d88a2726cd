#include <chord_dynamic_elements/rayleigh_constants.hpp>

namespace chord::dynamics {

double rayleigh_damping_ratio(const RayleighConstants& c, double omega) {
  return c.a1 / (2.0 * omega) + c.a2 * omega / 2.0;
}

RayleighConstants rayleigh_constants(double xi, double omega, RayleighProportion kind) {
  if (!(omega > 0.0)) throw std::invalid_argument("the circular frequency must be > 0");
  if (!(xi >= 0.0)) throw std::invalid_argument("the damping ratio must be >= 0");
  if (kind == RayleighProportion::mass) return {2.0 * xi * omega, 0.0};
  return {0.0, 2.0 * xi / omega};
}

RayleighConstants rayleigh_constants(double xi1, double omega1, double xi2, double omega2) {
  if (!(omega1 > 0.0) || !(omega2 > 0.0))
    throw std::invalid_argument("the circular frequencies must be > 0");
  if (!(xi1 >= 0.0) || !(xi2 >= 0.0))
    throw std::invalid_argument("the damping ratios must be >= 0");
  const double d = omega2 * omega2 - omega1 * omega1;
  if (!(std::abs(d) > 1e-12 * omega2 * omega2))
    throw std::invalid_argument("two distinct frequencies are needed");
  return {2.0 * omega1 * omega2 * (xi1 * omega2 - xi2 * omega1) / d,
          2.0 * (xi2 * omega2 - xi1 * omega1) / d};
}

}  // namespace chord::dynamics
