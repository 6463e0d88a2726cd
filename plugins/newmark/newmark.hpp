#pragma once
/// \file newmark.hpp
/// The `newmark` integrator: schema and factory (thesis 6.2, eq. 6.1–6.6). The β/γ checks
/// are shared with `hht`. Header-only so unit tests build it directly.

#include <chord/integrator.hpp>
#include <chord/params.hpp>

#include <memory>
#include <string>

#include "newmark_scheme.hpp"

namespace chord::dynamics {

/// Accepted Newmark parameters: β ∈ (0, 1] (β = 0 would be explicit, which this displacement
/// formulation cannot express), γ ∈ [½, 1] (γ < ½ amplifies). Unconditionally stable for
/// linear systems when 2β ≥ γ ≥ ½; smaller β (e.g. 1/6, linear acceleration) is accepted
/// but only conditionally stable.
inline void check_beta_gamma(const ParamSet& p, const std::string& beta_key, double beta,
                             const std::string& gamma_key, double gamma) {
  if (!(beta > 0.0) || !(beta <= 1.0)) p.fail(beta_key, "must be in (0, 1]");
  if (!(gamma >= 0.5) || !(gamma <= 1.0)) p.fail(gamma_key, "must be in [0.5, 1]");
}

inline const char* newmark_description() {
  return "Newmark's beta-gamma implicit scheme (thesis 6.2, eq. 6.1-6.6): equilibrium at the end "
         "of each step, residual weights 1 (new) and 0 (old) for internal, damping and inertia "
         "forces; effective stiffness K + gamma/(beta dt) C + 1/(beta dt^2) M. beta = 1/4, "
         "gamma = 1/2 (average acceleration, trapezoidal rule) is second order, unconditionally "
         "stable and conserves energy; gamma > 1/2 adds first-order numerical damping";
}

inline ParamSchema newmark_schema() {
  ParamSchema s;
  s.optional("beta", ParamType::real, "0.25",
             "Newmark beta (eq. 6.1): weight of the end-of-step acceleration in the displacement "
             "update; in (0, 1]; unconditionally stable when beta >= gamma/2")
      .range(0.0, 1.0)
      .positive()  // (0, 1]
      .optional("gamma", ParamType::real, "0.5",
                "Newmark gamma (eq. 6.1): weight of the end-of-step acceleration in the velocity "
                "update; in [0.5, 1]; 0.5 = no numerical damping, second order")
      .range(0.5, 1.0);
  return s;
}

inline std::unique_ptr<TimeIntegrator> make_newmark(const ParamSet& p) {
  const double beta = p.real("beta");
  const double gamma = p.real("gamma");
  check_beta_gamma(p, "beta", beta, "gamma", gamma);
  return std::make_unique<Newmark>(beta, gamma);
}

}  // namespace chord::dynamics
