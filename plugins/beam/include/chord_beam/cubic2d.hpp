#pragma once
/// \file cubic2d.hpp
/// The 2D elastic cubic beam-column (Jennings 1968; the elastic case of thesis 3.3):
/// cubic transverse shape, constant axial strain, no imperfection, no internal freedom.
///
/// Derivation (chord system x ∈ [−L/2, L/2], v(±L/2) = 0, v'(−L/2) = θ1, v'(L/2) = θ2):
///   v   = L(θ1 − θ2)/8 − (θ1 + θ2)x/4 + (θ2 − θ1)x²/(2L) + (θ1 + θ2)x³/L²   (eq. 3.33)
///   ε   = Δ/L + (1/L)∫½v'² dx = Δ/L + (2θ1² + 2θ2² − θ1θ2)/30             (eq. 3.35.a)
///   ½EI∫v''² dx = (2EI/L)(θ1² + θ1θ2 + θ2²)
///   U   = ½EA·L·ε² + (2EI/L)(θ1² + θ1θ2 + θ2²),  F = EA·ε
///   M1  = ∂U/∂θ1 = (EI/L)(4θ1 + 2θ2) + F·L(4θ1 − θ2)/30
///   M2  = ∂U/∂θ2 = (EI/L)(2θ1 + 4θ2) + F·L(4θ2 − θ1)/30,   ∂U/∂Δ = F
///   k   = (EI/L)[[4, 2], [2, 4]] ⊕ 0 + (F·L/30)[[4, −1], [−1, 4]] ⊕ 0 + EA·L·e·eᵀ,
///         e = ∂ε/∂(θ1, θ2, Δ) = ((4θ1 − θ2)/30, (4θ2 − θ1)/30, 1/L).

#include <Eigen/Core>
#include <chord_beam/types.hpp>

namespace chord::beam {

/// Bending stiffness over (θ1, θ2) of a straight cubic element under axial force F
/// (tension positive): (EI/L)[[4, 2], [2, 4]] + (F·L/30)[[4, −1], [−1, 4]].
Eigen::Matrix2d cubic2d_bending_stiffness(double EI, double L, double F);

/// The cubic v(x), x ∈ [−L/2, L/2], with v(±L/2) = 0, v'(−L/2) = θ1, v'(L/2) = θ2
/// (eq. 3.33).
double cubic2d_shape(double L, double theta1, double theta2, double x);

/// The cubic element's chord law (stateless; commit/revert do nothing).
class Cubic2d {
 public:
  /// `L` is the initial chord length. Throws std::invalid_argument for EA, EI or L <= 0.
  Cubic2d(BeamSection2d section, double L);

  /// Chord forces (M1, M2, F) and tangent at q = (θ1, θ2, Δ).
  ChordResponse2d compute(const Eigen::Vector3d& q, bool want_tangent = true) const;
  void commit() {}
  void revert() {}
  /// Checkpoints: nothing changes during the analysis.
  template <class Archive, class Self>
  static void io(Archive&, Self&) {}

  double axial_strain(const Eigen::Vector3d& q) const;
  /// Transverse displacement v(x) from the chord at chord displacements q (eq. 3.33).
  double deflection(const Eigen::Vector3d& q, double x) const {
    return cubic2d_shape(length_, q(0), q(1), x);
  }
  const BeamSection2d& section() const { return section_; }
  double length() const { return length_; }

 private:
  BeamSection2d section_;
  double length_;
};

}  // namespace chord::beam
