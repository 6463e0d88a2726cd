#pragma once
/// \file cubic3d.hpp
/// The 3D elastic cubic beam-column (Jennings 1968; the elastic case of thesis 3.3) in the
/// chord system of chord3d.hpp: per local plane the 2D cubic of cubic2d.hpp, a common
/// constant axial strain with the bowing of both planes (eq. 3.35.a, 2.20), and uncoupled
/// St Venant torsion T = GJ/L·φ (eq. 2.22.a). Straight, no internal freedom.
///
/// Over q = (θ1y, θ1z, θ2y, θ2z, Δ, φ) (chord3d.hpp order):
///   ε = Δ/L + b(θ1y, θ2y) + b(θ1z, θ2z),   b(θ1, θ2) = (2θ1² + 2θ2² − θ1θ2)/30
///   U = ½EA·L·ε² + (2EIz/L)(θ1y² + θ1yθ2y + θ2y²) + (2EIy/L)(θ1z² + θ1zθ2z + θ2z²)
///       + ½(GJ/L)φ²,   F = EA·ε
///   f = ∂U/∂q,  k = Kb(F) ⊕ GJ/L + EA·L·e·eᵀ,  e = ∂ε/∂q
/// with Kb(F) per plane the 2×2 cubic2d_bending_stiffness (EIz for θ·y, EIy for θ·z).

#include <chord_beam/cubic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_beam/types.hpp>

namespace chord::beam {

/// The 3D cubic element's chord law (stateless; commit/revert do nothing).
class Cubic3d {
 public:
  /// `L` is the initial chord length. Throws std::invalid_argument unless EA, EIy, EIz,
  /// GJ and L are > 0.
  Cubic3d(BeamSection3d section, double L);

  /// Chord forces (M1y, M1z, M2y, M2z, F, T) and tangent at q (midside stays zero).
  ChordResponse3d compute(const Vector6d& q, bool want_tangent = true) const;
  void commit() {}
  void revert() {}
  /// Checkpoints: nothing changes during the analysis.
  template <class Archive, class Self>
  static void io(Archive&, Self&) {}

  /// ε = Δ/L + bowing of both planes.
  double axial_strain(const Vector6d& q) const;
  /// ∂ε/∂q.
  Vector6d strain_gradient(const Vector6d& q) const;
  /// Transverse displacements (v along local y, w along local z) from the chord at chord
  /// displacements q, per plane the cubic of eq. 3.33.
  Eigen::Vector2d deflection(const Vector6d& q, double x) const {
    return {cubic2d_shape(length_, q(0), q(2), x), cubic2d_shape(length_, q(1), q(3), x)};
  }
  const BeamSection3d& section() const { return section_; }
  double length() const { return length_; }

 private:
  BeamSection3d section_;
  double length_;
};

}  // namespace chord::beam
