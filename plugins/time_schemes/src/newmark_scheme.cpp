#include <chord_time_schemes/newmark_scheme.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace chord::dynamics {

void NewmarkFamily::start_step(double dt, const Vector& /*displacement*/, const Vector& velocity,
                               const Vector& acceleration) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw std::invalid_argument("time step must be > 0, found " + std::to_string(dt));
  if (velocity.size() != acceleration.size())
    throw std::invalid_argument("velocity and acceleration vectors differ in size");
  dt_ = dt;
  v0_ = velocity;
  a0_ = acceleration;
}

void NewmarkFamily::kinematics(const Vector& du, Vector& velocity, Vector& acceleration) const {
  check_started();
  if (du.size() != v0_.size())
    throw std::invalid_argument("displacement increment has size " + std::to_string(du.size()) +
                                ", the step started with " + std::to_string(v0_.size()));
  const double b = beta_, g = gamma_, h = dt_;
  acceleration = du / (b * h * h) - v0_ / (b * h) - (0.5 / b - 1.0) * a0_;
  velocity = v0_ + h * ((1.0 - g) * a0_ + g * acceleration);
}

EffectiveFactors NewmarkFamily::factors() const {
  check_started();
  EffectiveFactors f;
  f.stiffness = weights_.internal_new;
  f.damping = weights_.damping_new * gamma_ / (beta_ * dt_);
  f.mass = weights_.inertia_new / (beta_ * dt_ * dt_);
  return f;
}

void check_beta_gamma(const ParamSet& p, const std::string& beta_key, double beta,
                      const std::string& gamma_key, double gamma) {
  if (!(beta > 0.0) || !(beta <= 1.0)) p.fail(beta_key, "must be in (0, 1]");
  if (!(gamma >= 0.5) || !(gamma <= 1.0)) p.fail(gamma_key, "must be in [0.5, 1]");
}

ResidualWeights hht_weights(double alpha) {
  ResidualWeights w;
  w.internal_new = w.damping_new = 1.0 + alpha;
  w.internal_old = w.damping_old = -alpha;
  w.inertia_new = 1.0;
  w.inertia_old = 0.0;
  w.load_time = 1.0 + alpha;
  return w;
}

double hht_default_beta(double alpha) { return 0.25 * (1.0 - alpha) * (1.0 - alpha); }

double hht_default_gamma(double alpha) { return 0.5 - alpha; }

ResidualWeights generalized_alpha_weights(double alpha_m, double alpha_f) {
  ResidualWeights w;
  w.inertia_new = 1.0 - alpha_m;
  w.inertia_old = alpha_m;
  w.internal_new = w.damping_new = 1.0 - alpha_f;
  w.internal_old = w.damping_old = alpha_f;
  w.load_time = 1.0 - alpha_f;
  return w;
}

double chung_hulbert_alpha_m(double rho_inf) { return (2.0 * rho_inf - 1.0) / (rho_inf + 1.0); }

double chung_hulbert_alpha_f(double rho_inf) { return rho_inf / (rho_inf + 1.0); }

GeneralizedAlphaParameters generalized_alpha_parameters(double alpha_m, double alpha_f) {
  const double d = 1.0 - alpha_m + alpha_f;
  return {alpha_m, alpha_f, 0.25 * d * d, 0.5 - alpha_m + alpha_f};
}

GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf) {
  return generalized_alpha_parameters(chung_hulbert_alpha_m(rho_inf),
                                      chung_hulbert_alpha_f(rho_inf));
}

}  // namespace chord::dynamics
