#pragma once
/// \file chord3d.hpp
/// 3D Eulerian (chord) system with incremental large rotations, thesis 2.2.2
/// (eq. 2.4–2.14, Appendix A.1); derivation and sign conventions in
/// docs/derivations/chord3d.md.
///
/// Global freedoms u (12) are *increments* from the last committed state (thesis 7.24):
/// (ux1 uy1 uz1 rx1 ry1 rz1 ux2 uy2 uz2 rx2 ry2 rz2), the rotations r being the
/// components of an incremental rotation vector ω (rotation |ω| about ω/|ω|, applied with
/// the exact Rodrigues formula; eq. 2.4.b is its second-order expansion).
///
/// Chord displacements q (thesis eq. 2.10.a, 2.13.a order):
///   q = (θ1y, θ1z, θ2y, θ2z, Δ, φ)
///   θiy = slope dv/dx of end i in the local x–y plane (right-handed rotation about +z),
///   θiz = slope dw/dx of end i in the local x–z plane (right-handed rotation about −y),
///   Δ   = chord elongation L' − L,
///   φ   = twist: rotation of end 2 relative to end 1 about +x (right-handed).
/// Chord forces f are conjugate: (M1y, M1z, M2y, M2z, F, T).

#include <Eigen/Core>
#include <array>
#include <chord_beam/types.hpp>

namespace chord::beam {

using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x6d = Eigen::Matrix<double, 12, 6>;

/// Positions in the 6-vectors of chord displacements and forces (eq. 2.10.a, 2.13.a).
struct Chord3dIndex {
  static constexpr int theta1y = 0;  ///< θ1y / M1y
  static constexpr int theta1z = 1;  ///< θ1z / M1z
  static constexpr int theta2y = 2;  ///< θ2y / M2y
  static constexpr int theta2z = 3;  ///< θ2z / M2z
  static constexpr int delta = 4;    ///< Δ / F
  static constexpr int twist = 5;    ///< φ / T
};

/// Exact rotation matrix of the rotation vector ω (Rodrigues):
/// R = cos|ω| I + (sin|ω|/|ω|) S + ((1 − cos|ω|)/|ω|²) ωωᵀ, S = skew(ω) (cf. eq. 2.4.b).
Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& omega);

/// Tangent operator Γ(ω) of the rotation vector: δR·Rᵀ = skew(Γ(ω)·δω), i.e. the
/// infinitesimal rotation about fixed axes caused by δω (eq. 2.6–2.7, exact form):
/// Γ = I + ((1 − cos|ω|)/|ω|²) S + ((|ω| − sin|ω|)/|ω|³) S². Moments m conjugate to the
/// rotation-vector freedoms relate to fixed-axis moments m̄ by m = Γᵀ·m̄
/// (semi-tangential moments, eq. 2.8; see docs/derivations/chord3d.md).
Eigen::Matrix3d rotation_tangent(const Eigen::Vector3d& omega);

/// A vector v0 carried by the rotation vector ω, with exact derivatives.
struct RotatedVector {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();     ///< R(ω)·v0
  Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  ///< ∂value/∂ω
  /// hessian[a](j, k) = ∂²value_a/∂ω_j∂ω_k (left zero unless requested).
  std::array<Eigen::Matrix3d, 3> hessian{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(),
                                         Eigen::Matrix3d::Zero()};
};

/// R(ω)·v0 with its first (and, if `want_hessian`, second) derivatives in ω.
RotatedVector rotate_vector(const Eigen::Vector3d& omega, const Eigen::Vector3d& v0,
                            bool want_hessian = true);

/// The chord at one trial configuration; derivatives are with respect to the 12 global
/// increments u from the committed state, at the trial u.
struct Chord3dState {
  Vector6d q = Vector6d::Zero();   ///< total chord displacements q0 + δq (eq. 2.11)
  Vector6d dq = Vector6d::Zero();  ///< increments δq from the committed state (eq. 2.10)
  double length = 0.0;             ///< current chord length L'
  Eigen::Vector3d chord = Eigen::Vector3d::Zero();  ///< current chord vector c (eq. 2.9.b)
  Eigen::Vector3d x = Eigen::Vector3d::Zero();      ///< c / L'
  /// End vectors carried by the end rotation increments (eq. 2.9.a): end i's tangent t,
  /// y and z (the committed x0, y_i0, z_i0 rotated by R(ω_i)).
  std::array<Eigen::Vector3d, 2> t{}, y{}, z{};
  Matrix12x6d T = Matrix12x6d::Zero();  ///< ∂q/∂u (eq. 2.13.c, A.2)
  /// Second derivatives (eq. 2.14, A.6), only filled when `has_second_derivatives`, in the
  /// few variables each q_k depends on (the chord c = c0 + u2 − u1 and the end rotation
  /// increments ω1, ω2): θ1y, θ1z over (c, ω1), θ2y, θ2z over (c, ω2) (6 × 6 each), φ over
  /// (ω1, ω2), Δ over c. second_derivative(k) gives the full G_k = ∂²q_k/∂u∂u.
  std::array<Matrix6d, 4> theta_hessian{};
  Matrix6d twist_hessian = Matrix6d::Zero();
  Eigen::Matrix3d delta_hessian = Eigen::Matrix3d::Zero();
  bool has_second_derivatives = false;

  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.q, self.dq, self.length, self.chord, self.x, self.t, self.y, self.z, self.T,
       self.has_second_derivatives);
    if (self.has_second_derivatives) ar(self.theta_hessian, self.twist_hessian, self.delta_hessian);
  }

  /// G_k = ∂²q_k/∂u∂u over the 12 increments (eq. 2.14, A.6). Needs the second derivatives.
  Matrix12d second_derivative(int k) const;
  /// Global forces T·f of chord forces f = (M1y, M1z, M2y, M2z, F, T) (eq. 2.13.c).
  Vector12d global_force(const Vector6d& f) const;
  /// Geometric stiffness Σ_k f_k·G_k (eq. 2.14, second term). Needs G.
  Matrix12d geometric_stiffness(const Vector6d& f) const;
  /// Global tangent T·k·Tᵀ + Σ_k f_k·G_k (eq. 2.14). Needs G.
  Matrix12d global_tangent(const Vector6d& f, const Matrix6d& k) const;
};

/// A 3D element chord: committed end vectors and chord, trial update from increments,
/// commit with reset of the end vectors normal to the chord (eq. 2.12), revert.
class Chord3d {
 public:
  /// Initial end coordinates and a vector in the local x–y plane (not parallel to the
  /// chord): local y = its part normal to the chord, z = x × y. Throws
  /// std::invalid_argument for coincident nodes or an orientation along the chord.
  Chord3d(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2, const Eigen::Vector3d& orientation);

  /// The chord at increments u from the committed state (eq. 2.9–2.11); G is computed
  /// only when `want_second_derivatives`. Does not change the object. Throws
  /// SolutionError for non-finite u or a collapsed chord.
  Chord3dState evaluate(const Vector12d& u, bool want_second_derivatives = true) const;
  /// evaluate() into `st` (no copy of the state).
  void evaluate(const Vector12d& u, bool want_second_derivatives, Chord3dState& st) const;
  /// evaluate() and keep the result as the trial that commit() accepts.
  const Chord3dState& trial(const Vector12d& u, bool want_second_derivatives = true);
  /// True when a trial is held (since the last commit()/revert()).
  bool has_trial() const { return has_trial_; }

  /// Accept the last trial: q0 ← q, chord ← c, and each end's vectors rotated by the
  /// smallest rotation taking its tangent onto the new chord (eq. 2.12). No-op without
  /// a trial; never throws.
  void commit();
  /// Discard the trial.
  void revert() { has_trial_ = false; }
  /// Take a committed state directly (an element created by subdivision, thesis 3.4): the
  /// current chord vector, each end's y vector (made normal to the chord here) and the
  /// total chord displacements q.
  void set_committed(const Eigen::Vector3d& chord, const std::array<Eigen::Vector3d, 2>& y,
                     const Vector6d& q);

  /// Checkpoints: committed end vectors and chord, and the trial when one is held.
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.c0_, self.l0_, self.x0_, self.y0_, self.z0_, self.q0_, self.has_trial_);
    if (self.has_trial_) ar(self.trial_);
  }

  double initial_length() const { return initial_length_; }  ///< L
  const Vector6d& committed_q() const { return q0_; }        ///< committed q
  const Eigen::Vector3d& committed_chord() const { return c0_; }
  /// Committed unit vectors: chord direction and end i's local y and z (normal to it).
  const Eigen::Vector3d& committed_x() const { return x0_; }
  const Eigen::Vector3d& committed_y(int end) const { return y0_[end]; }
  const Eigen::Vector3d& committed_z(int end) const { return z0_[end]; }

 private:
  double initial_length_ = 0.0;
  // Committed state (eq. 2.12 after reset).
  Eigen::Vector3d c0_ = Eigen::Vector3d::Zero();
  double l0_ = 0.0;  ///< |c0|
  Eigen::Vector3d x0_ = Eigen::Vector3d::Zero();
  std::array<Eigen::Vector3d, 2> y0_{}, z0_{};
  Vector6d q0_ = Vector6d::Zero();
  // Trial.
  Chord3dState trial_;
  bool has_trial_ = false;
};

}  // namespace chord::beam
