#include <chord_hht/hht.hpp>

namespace chord::dynamics {

const char* hht_description() {
  return "HHT-alpha implicit scheme (Hilber, Hughes & Taylor 1977) with Newmark's update "
         "(eq. 6.1): M a(n+1) + (1+alpha)(C v + F)(n+1) - alpha (C v + F)(n) = "
         "P(t(n) + (1+alpha) dt), i.e. residual weights new 1+alpha / old -alpha on internal and "
         "damping forces, 1 / 0 on inertia, loads at 1+alpha of the step; effective stiffness "
         "(1+alpha)(K + gamma/(beta dt) C) + 1/(beta dt^2) M. Sign convention: alpha in "
         "[-1/3, 0], alpha = 0 is Newmark's trapezoidal rule, more negative alpha dissipates "
         "high frequencies more (Chung-Hulbert notation: alpha_m = 0, alpha_f = -alpha)";
}

ParamSchema hht_schema() {
  ParamSchema s;
  s.optional("alpha", ParamType::real, "-0.05",
             "HHT alpha in [-1/3, 0] (Hilber's sign: <= 0); 0 = trapezoidal rule, -1/3 = most "
             "high-frequency dissipation")
      .range(-1.0 / 3.0, 0.0)
      .optional_no_default("beta", ParamType::real,
                           "Newmark beta in (0, 1]; default (1 - alpha)^2/4 (second order, "
                           "unconditionally stable)")
      .range(0.0, 1.0)
      .positive()  // (0, 1]
      .optional_no_default("gamma", ParamType::real,
                           "Newmark gamma in [0.5, 1]; default (1 - 2 alpha)/2 = 1/2 - alpha "
                           "(second order only with this value)")
      .range(0.5, 1.0);
  return s;
}

std::unique_ptr<TimeIntegrator> make_hht(const ParamSet& p) {
  const double alpha = p.real("alpha");
  const double beta = p.has("beta") ? p.real("beta") : hht_default_beta(alpha);
  const double gamma = p.has("gamma") ? p.real("gamma") : hht_default_gamma(alpha);
  check_beta_gamma(p, "beta", beta, "gamma", gamma);
  return std::make_unique<HilberHughesTaylor>(alpha, beta, gamma);
}

}  // namespace chord::dynamics
