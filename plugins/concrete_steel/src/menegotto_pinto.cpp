/// \file menegotto_pinto.cpp
/// Giuffre-Menegotto-Pinto steel with Filippou et al. (1983) isotropic hardening
/// (equations in menegotto_pinto.hpp).

#include <algorithm>
#include <chord_concrete_steel/menegotto_pinto.hpp>
#include <cmath>

namespace chord::concrete_steel {

MenegottoPintoSteel::Branch MenegottoPintoSteel::new_branch(int direction, State& s) const {
  const double eps_y = p_.fy / p_.E;
  Branch b;
  b.direction = direction;
  if (s.branch.direction == 0) {  // virgin branch: asymptotes meet at the yield point
    b.asymptote_strain = direction * eps_y;
    b.asymptote_stress = direction * p_.fy;
    b.R = p_.R0;
    return b;
  }
  // A reversal at the committed point: it becomes the branch origin and an extreme strain.
  if (s.branch.direction > 0)
    s.max_strain = std::max(s.max_strain, s.strain);
  else
    s.min_strain = std::min(s.min_strain, s.strain);
  b.reversal_strain = s.strain;
  b.reversal_stress = s.stress;
  // Isotropic shift of the yield asymptote the branch heads to (Filippou et al. eq. 3.4).
  const double a = direction < 0 ? p_.a1 : p_.a3;
  const double a_strain = direction < 0 ? p_.a2 : p_.a4;
  const double half_range = 0.5 * (s.max_strain - s.min_strain);
  const double shift = a * p_.fy * std::max(0.0, half_range / (a_strain * eps_y) - 1.0);
  const double yield = p_.fy + shift;
  // Elastic line s_r + E (e - e_r) meets the yield line d yield + b E (e - d yield/E).
  b.asymptote_strain =
      (p_.E * b.reversal_strain - b.reversal_stress + direction * yield * (1.0 - p_.b)) /
      (p_.E * (1.0 - p_.b));
  b.asymptote_stress = b.reversal_stress + p_.E * (b.asymptote_strain - b.reversal_strain);
  // Curvature from the plastic excursion (Filippou et al. eq. 3.3).
  const double extreme = direction < 0 ? s.min_strain : s.max_strain;
  const double xi = std::abs(extreme - b.asymptote_strain) / eps_y;
  b.R = p_.R0 * (1.0 - p_.cR1 * xi / (p_.cR2 + xi));
  return b;
}

MaterialResponse MenegottoPintoSteel::evaluate(const Branch& branch, double strain) const {
  if (branch.direction == 0) return {p_.E * strain, p_.E};
  const double de0 = branch.asymptote_strain - branch.reversal_strain;
  const double ds0 = branch.asymptote_stress - branch.reversal_stress;
  const double x = std::max(0.0, (strain - branch.reversal_strain) / de0);  // e* >= 0
  const double R = branch.R;
  const double base = 1.0 + std::pow(x, R);
  const double s_star = p_.b * x + (1.0 - p_.b) * x / std::pow(base, 1.0 / R);
  // ds*/de* = b + (1 - b) / (1 + e*^R)^(1 + 1/R)
  const double slope = p_.b + (1.0 - p_.b) / std::pow(base, 1.0 + 1.0 / R);
  return {branch.reversal_stress + ds0 * s_star, ds0 / de0 * slope};
}

MaterialResponse MenegottoPintoSteel::trial(double strain_increment) {
  trial_ = committed_;  // a reversal starts its branch at the committed point
  if (strain_increment != 0.0) {
    const int direction = strain_increment > 0.0 ? 1 : -1;
    if (direction != committed_.branch.direction) trial_.branch = new_branch(direction, trial_);
  }
  trial_.strain = committed_.strain + strain_increment;
  const MaterialResponse r = evaluate(trial_.branch, trial_.strain);
  trial_.stress = r.stress;
  return r;
}

}  // namespace chord::concrete_steel
