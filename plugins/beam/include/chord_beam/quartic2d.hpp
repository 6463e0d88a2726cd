#pragma once
/// \file quartic2d.hpp
/// The 2D elastic quartic beam-column of thesis 2.3 (derivation re-checked in
/// docs theory-notes): chord freedoms (θ1, θ2, Δ) plus the mid-side transverse
/// displacement t, all measured from the imperfect shape; constant axial strain
/// (eq. 2.18/2.20); t solved internally from T = 0 (eq. 2.26) and statically condensed
/// (eq. 2.29). Chord system x ∈ [−L/2, L/2], L the initial length.

#include <Eigen/Core>
#include <array>
#include <chord/element.hpp>
#include <chord_beam/types.hpp>
#include <string>
#include <utility>
#include <vector>

namespace chord::beam {

/// Newton iteration limits of the quartic's solution for its internal freedoms
/// (T = 0 in 2D, Ty = Tz = 0 in 3D: eq. 2.26), with step halvings on a rising residual.
struct QuarticIteration {
  static constexpr int max_iterations = 60;
  static constexpr int max_halvings = 30;
};

/// Quartic-form freedoms (θ1, θ2, t) of a transverse shape; used for imperfections.
struct QuarticShape2d {
  double theta1 = 0.0;
  double theta2 = 0.0;
  double t = 0.0;
};

/// The quartic v(x), x ∈ [−L/2, L/2], with v(±L/2) = 0, v'(−L/2) = θ1, v'(L/2) = θ2,
/// v(0) = t (eq. 2.16.b).
double quartic2d_shape(double L, const QuarticShape2d& shape, double x);

/// The quartic through transverse offsets at 0.25L, 0.5L and 0.75L from end 1.
QuarticShape2d quartic2d_imperfection(double L, const std::array<double, 3>& offsets);

/// Condensed 2x2 bending stiffness (over θ1, θ2) of a perfect straight quartic element
/// under axial force F (tension positive): the quartic's version of the stability
/// functions, k11 = s·EI/L, k12 = s·c·EI/L (thesis 2.4.1, fig. 2.15.a).
Eigen::Matrix2d quartic2d_bending_stiffness(double EI, double L, double F);

/// The quartic element's chord law, with the trial and committed mid-side displacement.
class Quartic2d {
 public:
  /// Freedoms q4 = (θ1, θ2, Δ, t); forces (M1, M2, F, T).
  using Vector4d = Eigen::Matrix<double, 4, 1>;
  using Matrix4d = Eigen::Matrix<double, 4, 4>;

  /// `L` is the initial chord length. Throws std::invalid_argument for EA, EI or L <= 0.
  Quartic2d(BeamSection2d section, double L, QuarticShape2d imperfection = {});

  /// Chord forces and condensed tangent at q = (θ1, θ2, Δ): t is found by Newton
  /// iteration on T = 0 (eq. 2.26) from the committed t, then condensed (eq. 2.29).
  /// Sets the trial t; throws SolutionError when the iteration fails.
  /// With span loads set (set_span_load), T = pt and the forces are less (g1, g2, 0); `span`,
  /// when given, receives the sensitivities (with want_tangent).
  ChordResponse2d compute(const Eigen::Vector3d& q, bool want_tangent = true,
                          SpanResponse2d* span = nullptr);
  /// As compute() without keeping t (the response's `midside`); the object is unchanged.
  ChordResponse2d evaluate(const Eigen::Vector3d& q, bool want_tangent = true,
                           SpanResponse2d* span = nullptr) const;

  /// Member loads (member_loads2d.hpp): the span loads g = (g1, g2, pt) of the trial, on θ1,
  /// θ2 and t; the quartic's span weights ∂V/∂(θ1, θ2, t) of a load (distributed:
  /// ∫v dx = L²(θ1 − θ2)/60 + 8Lt/15; point: v(x_a), eq. 2.16.b) and the V of the
  /// imperfection.
  void set_span_load(const Eigen::Vector3d& g) {
    span_load_ = g;
    loaded_ = true;
  }
  Eigen::Vector3d span_weights(const MemberLoad& load) const;
  double span_imperfection(const Eigen::Vector3d& weights) const {
    return weights.dot(
        Eigen::Vector3d(imperfection_.theta1, imperfection_.theta2, imperfection_.t));
  }
  void commit() { committed_t_ = trial_t_; }
  /// Checkpoints: the axial parameter t, trial and committed.
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.trial_t_, self.committed_t_);
  }
  /// Take the state at chord displacements q as the committed one (an element created by
  /// subdivision, thesis 3.4.2.2): t solved from T = 0 as in compute(), then committed.
  ChordResponse2d adopt(const Eigen::Vector3d& q) {
    const ChordResponse2d r = compute(q, true);
    commit();
    return r;
  }
  void revert() { trial_t_ = committed_t_; }
  /// Start the next solution for t (and the committed t) from `t`: a part of a subdivided
  /// member starts from its part of the parent's shape, for T = 0 has several roots in a
  /// slender member (eq. 2.26: cubic in t) and t = 0 may lead to a buckled one.
  void start_from(double t) { trial_t_ = committed_t_ = t; }
  double trial_t() const { return trial_t_; }
  double committed_t() const { return committed_t_; }
  /// Committed mid-side displacement "t" for element output.
  void append_report(std::vector<std::pair<std::string, double>>& out) const {
    out.emplace_back("t", committed_t_);
  }

  /// Transverse position v(x) from the chord of the committed element at chord
  /// displacements q: the quartic of (θ1, θ2, t) plus the imperfection (eq. 2.16.b; both
  /// measured from the chord, so they add).
  double deflection(const Eigen::Vector3d& q, double x) const {
    return quartic2d_shape(length_, {q(0), q(1), committed_t_}, x) +
           quartic2d_shape(length_, imperfection_, x);
  }

  /// Axial strain ε (eq. 2.18, 2.20).
  double axial_strain(const Vector4d& q4) const;
  /// (M1, M2, F, T) of eq. 2.25 at given t (T ≠ 0 unless t is the solution).
  Vector4d forces(const Vector4d& q4) const;
  /// Uncondensed 4x4 tangent of forces() (eq. 2.28).
  Matrix4d tangent(const Vector4d& q4) const;

  const BeamSection2d& section() const { return section_; }
  double length() const { return length_; }
  const QuarticShape2d& imperfection() const { return imperfection_; }

  /// ∂ε/∂q4 (eq. 2.28.c up to the factor L).
  Vector4d strain_gradient(const Vector4d& q4) const;
  /// Hessian of ½EI∫v''² over q4 (zero Δ row/column; eq. 2.28.b, EI part).
  const Matrix4d& bending_stiffness() const { return bending_stiffness_; }
  /// Constant ∂²ε/∂q4² (eq. 2.28.b, F part divided by F·L).
  const Matrix4d& strain_hessian() const { return strain_hessian_; }

 private:
  double solve_t(const Eigen::Vector3d& q) const;
  Eigen::Vector3d span_load_ = Eigen::Vector3d::Zero();
  bool loaded_ = false;

  BeamSection2d section_;
  double length_;
  QuarticShape2d imperfection_;
  // Constant for the element: computed once (the same numbers as at every call).
  Matrix4d bending_stiffness_;
  Matrix4d strain_hessian_;
  Matrix4d make_bending_stiffness() const;
  Matrix4d make_strain_hessian() const;
  double trial_t_ = 0.0;
  double committed_t_ = 0.0;
};

}  // namespace chord::beam
