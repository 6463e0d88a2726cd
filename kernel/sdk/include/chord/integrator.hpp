#pragma once
/// \file integrator.hpp
/// Time integrator: maps the incremental displacements of a trial to velocities and
/// accelerations, and tells the kernel how to weight old and new forces and how to form
/// the effective stiffness. Newmark gives weights (1, 0) and factors
/// (1, γ/(βΔt), 1/(βΔt²)); HHT-α and generalized-α weight the old state too.

#include <chord/element.hpp>

namespace chord {

/// Effective tangent K_eff = stiffness·K + damping·C + mass·M (thesis eq. 6.4, 6.6).
struct EffectiveFactors {
  double stiffness = 1.0;
  double damping = 0.0;
  double mass = 0.0;
};

/// Weights on new (end of step) and old (start of step) forces in the dynamic residual
/// R = w_new·F(new) + w_old·F(old) for each force family, and the fraction of the step at
/// which loads are evaluated (1 = end of step).
struct ResidualWeights {
  double internal_new = 1.0, internal_old = 0.0;
  double damping_new = 1.0, damping_old = 0.0;
  double inertia_new = 1.0, inertia_old = 0.0;
  double load_time = 1.0;
};

class TimeIntegrator {
 public:
  virtual ~TimeIntegrator() = default;
  /// Begin a step of length dt from the committed displacements, velocities, accelerations.
  virtual void start_step(double dt, const Vector& displacement, const Vector& velocity,
                          const Vector& acceleration) = 0;
  /// Velocities and accelerations at a trial with displacement increment `du` from the
  /// start of the step.
  virtual void kinematics(const Vector& du, Vector& velocity, Vector& acceleration) const = 0;
  virtual EffectiveFactors factors() const = 0;
  virtual ResidualWeights weights() const = 0;
  /// Checkpoints: an integrator that keeps state from one step to the next (beyond what
  /// start_step() receives) writes and reads it here. The default: nothing to keep.
  virtual void save_state(StateWriter& /*out*/) const {}
  virtual void load_state(StateReader& /*in*/) {}
};

}  // namespace chord
