#pragma once
/// \file newmark_scheme.hpp
/// The Newmark family of implicit one-step schemes: Newmark's β–γ method (thesis 6.2,
/// eq. 6.1–6.6), HHT-α (Hilber, Hughes & Taylor 1977) and generalized-α (Chung & Hulbert
/// 1993). All three share Newmark's update of velocities and accelerations (eq. 6.1/6.2) and
/// differ only in where equilibrium is enforced, i.e. in the weights given to the new (end of
/// step) and old (start of step) forces of each family:
///
///     R = P(t_n + load_time·Δt)
///         − Σ_family [w_new·F(n+1) + w_old·F(n)],   family ∈ {internal, damping, inertia}
///
/// The effective tangent is ∂(−R)/∂Δu = stiffness·K + damping·C + mass·M with
///     stiffness = w_internal_new,  damping = w_damping_new·γ/(βΔt),
///     mass = w_inertia_new/(βΔt²)                                         (eq. 6.4, 6.6).
///
/// Header-only (used by the newmark, hht and generalized_alpha plugins and by unit tests).

#include <chord/integrator.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace chord::dynamics {

/// Newmark's update with residual weights `w` (eq. 6.1, 6.2).
class NewmarkFamily : public TimeIntegrator {
 public:
  NewmarkFamily(double beta, double gamma, const ResidualWeights& w)
      : beta_(beta), gamma_(gamma), weights_(w) {
    if (!(beta > 0.0)) throw std::invalid_argument("Newmark beta must be > 0");
  }

  void start_step(double dt, const Vector& /*displacement*/, const Vector& velocity,
                  const Vector& acceleration) override {
    if (!(dt > 0.0) || !std::isfinite(dt))
      throw std::invalid_argument("time step must be > 0, found " + std::to_string(dt));
    if (velocity.size() != acceleration.size())
      throw std::invalid_argument("velocity and acceleration vectors differ in size");
    dt_ = dt;
    v0_ = velocity;
    a0_ = acceleration;
  }

  /// Eq. 6.2: a = Δu/(βΔt²) − v_n/(βΔt) − (1/(2β) − 1)·a_n;
  ///          v = v_n + Δt·[(1 − γ)·a_n + γ·a]   (= γΔu/(βΔt) + (1 − γ/β)v_n + Δt(1 − γ/(2β))a_n).
  void kinematics(const Vector& du, Vector& velocity, Vector& acceleration) const override {
    check_started();
    if (du.size() != v0_.size())
      throw std::invalid_argument("displacement increment has size " + std::to_string(du.size()) +
                                  ", the step started with " + std::to_string(v0_.size()));
    const double b = beta_, g = gamma_, h = dt_;
    acceleration = du / (b * h * h) - v0_ / (b * h) - (0.5 / b - 1.0) * a0_;
    velocity = v0_ + h * ((1.0 - g) * a0_ + g * acceleration);
  }

  EffectiveFactors factors() const override {
    check_started();
    EffectiveFactors f;
    f.stiffness = weights_.internal_new;
    f.damping = weights_.damping_new * gamma_ / (beta_ * dt_);
    f.mass = weights_.inertia_new / (beta_ * dt_ * dt_);
    return f;
  }

  ResidualWeights weights() const override { return weights_; }

  double beta() const { return beta_; }
  double gamma() const { return gamma_; }
  double time_step() const { return dt_; }

 private:
  void check_started() const {
    if (!(dt_ > 0.0)) throw std::logic_error("time integrator used before start_step()");
  }

  double beta_;
  double gamma_;
  ResidualWeights weights_;
  double dt_ = 0.0;
  Vector v0_;
  Vector a0_;
};

/// Newmark's β–γ method: equilibrium at the end of the step, weights (1, 0).
class Newmark final : public NewmarkFamily {
 public:
  Newmark(double beta, double gamma) : NewmarkFamily(beta, gamma, ResidualWeights{}) {}
};

/// HHT-α weights (Hilber, Hughes & Taylor 1977), α ∈ [−1/3, 0]:
///   M a(n+1) + (1+α)[C v + F_int](n+1) − α[C v + F_int](n) = P(t_n + (1+α)Δt).
inline ResidualWeights hht_weights(double alpha) {
  ResidualWeights w;
  w.internal_new = w.damping_new = 1.0 + alpha;
  w.internal_old = w.damping_old = -alpha;
  w.inertia_new = 1.0;
  w.inertia_old = 0.0;
  w.load_time = 1.0 + alpha;
  return w;
}

/// HHT-α's default Newmark parameters: β = (1 − α)²/4, γ = (1 − 2α)/2 (second order,
/// unconditionally stable, maximal high-frequency dissipation for the given α).
inline double hht_default_beta(double alpha) { return 0.25 * (1.0 - alpha) * (1.0 - alpha); }
inline double hht_default_gamma(double alpha) { return 0.5 - alpha; }

class HilberHughesTaylor final : public NewmarkFamily {
 public:
  HilberHughesTaylor(double alpha, double beta, double gamma)
      : NewmarkFamily(beta, gamma, hht_weights(alpha)), alpha_(alpha) {}
  explicit HilberHughesTaylor(double alpha)
      : HilberHughesTaylor(alpha, hht_default_beta(alpha), hht_default_gamma(alpha)) {}
  double alpha() const { return alpha_; }

 private:
  double alpha_;
};

/// Generalized-α weights (Chung & Hulbert 1993, their sign convention):
///   M[(1−αm) a(n+1) + αm a(n)] + (1−αf)[C v + F_int](n+1) + αf[C v + F_int](n)
///     = P(t_n + (1−αf)Δt).
inline ResidualWeights generalized_alpha_weights(double alpha_m, double alpha_f) {
  ResidualWeights w;
  w.inertia_new = 1.0 - alpha_m;
  w.inertia_old = alpha_m;
  w.internal_new = w.damping_new = 1.0 - alpha_f;
  w.internal_old = w.damping_old = alpha_f;
  w.load_time = 1.0 - alpha_f;
  return w;
}

/// Chung–Hulbert parameters for a high-frequency spectral radius ρ∞ ∈ [0, 1].
struct GeneralizedAlphaParameters {
  double alpha_m, alpha_f, beta, gamma;
};
inline double chung_hulbert_alpha_m(double rho_inf) {
  return (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
}
inline double chung_hulbert_alpha_f(double rho_inf) { return rho_inf / (rho_inf + 1.0); }
/// γ = ½ − αm + αf (second order), β = ¼(1 − αm + αf)² (unconditional stability and
/// maximal high-frequency dissipation).
inline GeneralizedAlphaParameters generalized_alpha_parameters(double alpha_m, double alpha_f) {
  const double d = 1.0 - alpha_m + alpha_f;
  return {alpha_m, alpha_f, 0.25 * d * d, 0.5 - alpha_m + alpha_f};
}
inline GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf) {
  return generalized_alpha_parameters(chung_hulbert_alpha_m(rho_inf),
                                      chung_hulbert_alpha_f(rho_inf));
}

class GeneralizedAlpha final : public NewmarkFamily {
 public:
  explicit GeneralizedAlpha(const GeneralizedAlphaParameters& p)
      : NewmarkFamily(p.beta, p.gamma, generalized_alpha_weights(p.alpha_m, p.alpha_f)),
        alpha_m_(p.alpha_m),
        alpha_f_(p.alpha_f) {}
  double alpha_m() const { return alpha_m_; }
  double alpha_f() const { return alpha_f_; }

 private:
  double alpha_m_;
  double alpha_f_;
};

}  // namespace chord::dynamics
