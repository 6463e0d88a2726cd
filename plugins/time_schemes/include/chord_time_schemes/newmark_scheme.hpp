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
/// The time_schemes library (plugins/time_schemes), linked by the newmark, hht and
/// generalized_alpha plugins.

#include <chord/integrator.hpp>
#include <chord/params.hpp>
#include <cmath>
#include <stdexcept>
#include <string>

namespace chord::dynamics {

/// Accepted Newmark parameters: β ∈ (0, 1] (β = 0 would be explicit, which this displacement
/// formulation cannot express), γ ∈ [½, 1] (γ < ½ amplifies). Unconditionally stable for
/// linear systems when 2β ≥ γ ≥ ½; smaller β (e.g. 1/6, linear acceleration) is accepted
/// but only conditionally stable.
void check_beta_gamma(const ParamSet& p, const std::string& beta_key, double beta,
                      const std::string& gamma_key, double gamma);

/// Newmark's update with residual weights `w` (eq. 6.1, 6.2).
class NewmarkFamily : public TimeIntegrator {
 public:
  NewmarkFamily(double beta, double gamma, const ResidualWeights& w)
      : beta_(beta), gamma_(gamma), weights_(w) {
    if (!(beta > 0.0)) throw std::invalid_argument("Newmark beta must be > 0");
  }

  void start_step(double dt, const Vector& displacement, const Vector& velocity,
                  const Vector& acceleration) override;

  /// Eq. 6.2: a = Δu/(βΔt²) − v_n/(βΔt) − (1/(2β) − 1)·a_n;
  ///          v = v_n + Δt·[(1 − γ)·a_n + γ·a]   (= γΔu/(βΔt) + (1 − γ/β)v_n + Δt(1 − γ/(2β))a_n).
  void kinematics(const Vector& du, Vector& velocity, Vector& acceleration) const override;

  EffectiveFactors factors() const override;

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
ResidualWeights hht_weights(double alpha);

/// HHT-α's default Newmark parameters: β = (1 − α)²/4, γ = (1 − 2α)/2 (second order,
/// unconditionally stable, maximal high-frequency dissipation for the given α).
double hht_default_beta(double alpha);
double hht_default_gamma(double alpha);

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
ResidualWeights generalized_alpha_weights(double alpha_m, double alpha_f);

/// Chung–Hulbert parameters for a high-frequency spectral radius ρ∞ ∈ [0, 1].
struct GeneralizedAlphaParameters {
  double alpha_m, alpha_f, beta, gamma;
};
double chung_hulbert_alpha_m(double rho_inf);
double chung_hulbert_alpha_f(double rho_inf);
/// γ = ½ − αm + αf (second order), β = ¼(1 − αm + αf)² (unconditional stability and
/// maximal high-frequency dissipation).
GeneralizedAlphaParameters generalized_alpha_parameters(double alpha_m, double alpha_f);
GeneralizedAlphaParameters generalized_alpha_parameters(double rho_inf);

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
