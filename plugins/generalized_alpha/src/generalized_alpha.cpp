#include <chord_generalized_alpha/generalized_alpha.hpp>

namespace chord::dynamics {

const char* generalized_alpha_description() {
  return "generalized-alpha implicit scheme (Chung & Hulbert 1993) with Newmark's update "
         "(eq. 6.1): M[(1-alpha_m) a(n+1) + alpha_m a(n)] + (1-alpha_f)(C v + F)(n+1) + "
         "alpha_f (C v + F)(n) = P(t(n) + (1-alpha_f) dt), i.e. residual weights new "
         "1-alpha_m / old alpha_m on inertia, new 1-alpha_f / old alpha_f on internal and "
         "damping forces, loads at 1-alpha_f of the step; gamma = 1/2 - alpha_m + alpha_f, "
         "beta = (1 - alpha_m + alpha_f)^2/4; effective stiffness (1-alpha_f)(K + gamma/(beta "
         "dt) C) + (1-alpha_m)/(beta dt^2) M. Sign convention (Chung-Hulbert): alpha_m = "
         "(2 rho_inf - 1)/(rho_inf + 1), alpha_f = rho_inf/(rho_inf + 1); rho_inf = 1 "
         "(alpha_m = alpha_f = 1/2) is the trapezoidal rule; HHT-alpha is alpha_m = 0, "
         "alpha_f = -alpha(HHT)";
}

ParamSchema generalized_alpha_schema() {
  ParamSchema s;
  s.optional("rho_inf", ParamType::real, "0.8",
             "spectral radius at infinite frequency in [0, 1]: 1 = no numerical dissipation "
             "(trapezoidal rule), 0 = high frequencies annihilated in one step; gives alpha_m "
             "and alpha_f unless both are given")
      .range(0.0, 1.0)
      .optional_no_default("alpha_m", ParamType::real,
                           "inertia weight alpha_m in [-1, 1/2] (Chung-Hulbert sign), "
                           "overriding (2 rho_inf - 1)/(rho_inf + 1); needs alpha_m <= alpha_f")
      .range(-1.0, 0.5)
      .optional_no_default("alpha_f", ParamType::real,
                           "internal/damping force weight alpha_f in [0, 1/2], overriding "
                           "rho_inf/(rho_inf + 1); needs alpha_m <= alpha_f")
      .range(0.0, 0.5);
  return s;
}

std::unique_ptr<TimeIntegrator> make_generalized_alpha(const ParamSet& p) {
  const double rho = p.real("rho_inf");
  const double am = p.has("alpha_m") ? p.real("alpha_m") : chung_hulbert_alpha_m(rho);
  const double af = p.has("alpha_f") ? p.real("alpha_f") : chung_hulbert_alpha_f(rho);
  // Unconditional stability (Chung & Hulbert 1993): alpha_m <= alpha_f <= 1/2.
  if (!(am <= af + 1e-12))
    p.fail(p.has("alpha_m") ? "alpha_m" : "alpha_f",
           "alpha_m (" + std::to_string(am) + ") must not exceed alpha_f (" +
               std::to_string(af) + ") for unconditional stability");
  return std::make_unique<GeneralizedAlpha>(generalized_alpha_parameters(am, af));
}

}  // namespace chord::dynamics
