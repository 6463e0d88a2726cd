#pragma once
/// \file joint3d.hpp
/// The 3D joint element (thesis 5.2, eq. 5.5–5.10, Appendix A.2): incremental formulation.
/// Global freedoms are increments from the last committed state (ux1 uy1 uz1 rx1 ry1 rz1
/// ux2 … rz2; rotations are incremental rotation vectors, as for the 3D chord elements,
/// chord3d.hpp). Element vectors (fig. 5.4): node 1's triad (x, y, z) orients the joint and
/// turns with node 1's rotation; node 2's bending vectors (y2, z2) turn with node 2's (5.5).
/// Local displacements (5.6): translations u, v, w are the cumulative relative translation d
/// projected on node 1's current axes; rotation increments are δθx = ²¹y·z (²¹y: node 1's
/// y turned by node 2's rotation increment), δθy = z2·x, δθz = −y2·x, added to the committed
/// rotations (5.7). After equilibrium node 2's vectors are reset normal to x (5.8).
/// T = ∂l/∂g and G_k = ∂²l_k/∂g² are exact derivatives of these expressions (A.2), built
/// from dot products of vectors with their own derivatives. Header-only.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <chord/element.hpp>
#include <chord/errors.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_joint_curve/joint_curve.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord::joint {

using Vector12d = Eigen::Matrix<double, 12, 1>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;
using Matrix12x6d = Eigen::Matrix<double, 12, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Curves of the local freedoms (ux, uy, uz, rx, ry, rz).
using JointCurves3d = std::array<std::unique_ptr<JointCurve>, 6>;

/// A vector function of the 12 increments with first and second derivatives.
struct JointField {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 12> j = Eigen::Matrix<double, 3, 12>::Zero();
  std::array<Matrix12d, 3> h{Matrix12d::Zero(), Matrix12d::Zero(), Matrix12d::Zero()};
};

/// A scalar function of the increments with gradient and Hessian.
struct JointScalar {
  double v = 0.0;
  Vector12d g = Vector12d::Zero();
  Matrix12d h = Matrix12d::Zero();
};

/// v0 turned by the rotation increment of node `node` (0 or 1): R(ω)·v0 (eq. 5.5).
JointField rotated(const Vector12d& g, int node, const Eigen::Vector3d& v0);

JointScalar dot(const JointField& a, const JointField& b);

/// Committed element vectors and local displacements of a 3D joint.
struct Joint3dState {
  Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                  z = Eigen::Vector3d::UnitZ();                                  ///< node 1's triad
  Eigen::Vector3d y2 = Eigen::Vector3d::UnitY(), z2 = Eigen::Vector3d::UnitZ();  ///< node 2's
  Eigen::Vector3d d = Eigen::Vector3d::Zero();  ///< cumulative relative translation (5.6.b)
  Vector6d local = Vector6d::Zero();            ///< (u, v, w, θx, θy, θz)
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.x, self.y, self.z, self.y2, self.z2, self.d, self.local);
  }
};

/// The local displacements at increments g from a committed state, with T and G.
struct Joint3dKinematics {
  Vector6d local = Vector6d::Zero();
  Matrix12x6d T = Matrix12x6d::Zero();
  std::array<Matrix12d, 6> G{};
  Joint3dState trial;  ///< element vectors at the trial (before the reset of eq. 5.8)
};

Joint3dKinematics joint3d_kinematics(const Joint3dState& c, const Vector12d& g);

/// Eq. 5.8: node 1's triad re-orthonormalised, node 2's bending vectors reset normal to x.
Joint3dState reset_vectors(Joint3dState s);

class Joint3d final : public Element {
 public:
  /// `x_axis`, `y_axis`: the initial local axes (orthonormal).
  Joint3d(std::vector<int> nodes, const Eigen::Vector3d& x_axis, const Eigen::Vector3d& y_axis,
          JointCurves3d curves)
      : nodes_(std::move(nodes)), curves_(std::move(curves)) {
    committed_.x = x_axis;
    committed_.y = y_axis;
    committed_.z = x_axis.cross(y_axis);
    committed_.y2 = committed_.y;
    committed_.z2 = committed_.z;
    trial_ = committed_;
  }

  const std::vector<int>& nodes() const override { return nodes_; }
  const Joint3dState& committed_state() const { return committed_; }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const Vector12d g = trial.increment;
    if (!g.allFinite()) throw SolutionError("non-finite displacement increment");
    const Joint3dKinematics k = joint3d_kinematics(committed_, g);
    Vector6d f, kt;
    for (int i = 0; i < 6; ++i) {
      const JointCurveResponse r =
          curves_[static_cast<std::size_t>(i)]->trial(k.local[i] - committed_.local[i]);
      f[i] = r.force;
      kt[i] = r.tangent;
    }
    trial_ = k.trial;
    trial_force_ = f;
    response.force = k.T * f;  // (5.9.c)
    if (!trial.want_tangent) return;
    Matrix12d K = k.T * kt.asDiagonal() * k.T.transpose();  // (5.10)
    for (std::size_t i = 0; i < 6; ++i) K += f[static_cast<Eigen::Index>(i)] * k.G[i];
    response.stiffness = K;
  }

  void commit() override {
    committed_ = reset_vectors(trial_);
    committed_force_ = trial_force_;
    for (auto& c : curves_) c->commit();
  }
  void revert() override {
    trial_ = committed_;
    trial_force_ = committed_force_;
    for (auto& c : curves_) c->revert();
  }

  ElementReport report() const override {
    static constexpr const char* d[6] = {"d_ux", "d_uy", "d_uz", "d_rx", "d_ry", "d_rz"};
    static constexpr const char* f[6] = {"f_ux", "f_uy", "f_uz", "f_rx", "f_ry", "f_rz"};
    ElementReport r;
    r.reserve(12);
    for (int i = 0; i < 6; ++i) r.emplace_back(d[i], committed_.local[i]);
    for (int i = 0; i < 6; ++i) r.emplace_back(f[i], committed_force_[i]);
    return r;
  }

  /// Checkpoints: the curves' states, the element vectors and the local forces.
  bool save_state(StateWriter& out) const override {
    for (const auto& curve : curves_) nested_state(out, *curve, "joint curve");
    out(committed_, trial_, committed_force_, trial_force_);
    return true;
  }
  void load_state(StateReader& in) override {
    for (auto& curve : curves_) nested_state(in, *curve, "joint curve");
    in(committed_, trial_, committed_force_, trial_force_);
  }

 private:
  std::vector<int> nodes_;
  JointCurves3d curves_;
  Joint3dState committed_;
  Joint3dState trial_;
  Vector6d committed_force_ = Vector6d::Zero();
  Vector6d trial_force_ = Vector6d::Zero();
};

}  // namespace chord::joint
