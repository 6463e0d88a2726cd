#include <chord_newmark/newmark.hpp>

namespace chord::dynamics {

const char* newmark_description() {
  return "Newmark's beta-gamma implicit scheme (thesis 6.2, eq. 6.1-6.6): equilibrium at the end "
         "of each step, residual weights 1 (new) and 0 (old) for internal, damping and inertia "
         "forces; effective stiffness K + gamma/(beta dt) C + 1/(beta dt^2) M. beta = 1/4, "
         "gamma = 1/2 (average acceleration, trapezoidal rule) is second order, unconditionally "
         "stable and conserves energy; gamma > 1/2 adds first-order numerical damping";
}

ParamSchema newmark_schema() {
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

std::unique_ptr<TimeIntegrator> make_newmark(const ParamSet& p) {
  const double beta = p.real("beta");
  const double gamma = p.real("gamma");
  check_beta_gamma(p, "beta", beta, "gamma", gamma);
  return std::make_unique<Newmark>(beta, gamma);
}

}  // namespace chord::dynamics
