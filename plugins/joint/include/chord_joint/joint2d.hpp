#pragma once
/// \file joint2d.hpp
/// The 2D joint element (thesis 5.1): two coincident nodes, a local system that follows
/// node 1's rotation, decoupled curves on the local axial (ux), shear (uy) and rotational
/// (rz) freedoms. Total formulation with large displacements: local displacements from
/// eq. 5.2, global forces f = T·f_local (5.3), tangent k = T·k_local·Tᵀ + Σ G_k f_k (5.4).
/// Header-only so unit tests can build it without a plugin.

#include <Eigen/Core>
#include <array>
#include <chord/element.hpp>
#include <chord_joint_curve/joint_curve.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace chord::joint {

/// Curves of the local freedoms (ux, uy, rz).
using JointCurves2d = std::array<std::unique_ptr<JointCurve>, 3>;

class Joint2d final : public Element {
 public:
  /// `angle`: initial orientation ρ of the local x axis, radians anticlockwise from global X.
  Joint2d(std::vector<int> nodes, double angle, JointCurves2d curves)
      : nodes_(std::move(nodes)), angle_(angle), curves_(std::move(curves)) {}

  const std::vector<int>& nodes() const override { return nodes_; }

  /// Local displacements (u, v, θ) of eq. 5.2 for total global displacements
  /// (u1, v1, α1, u2, v2, α2).
  Eigen::Vector3d local_displacements(const Eigen::Ref<const Vector>& g) const {
    const double rho = angle_ + g[2];  // (5.2.b) ρ' = ρ + α1
    const double c = std::cos(rho), s = std::sin(rho);
    const double du = g[3] - g[0], dv = g[4] - g[1];
    return {du * c + dv * s, -du * s + dv * c, g[5] - g[2]};
  }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    const Eigen::Ref<const Vector>& g = trial.total;
    const double rho = angle_ + g[2];
    const double c = std::cos(rho), s = std::sin(rho);
    trial_local_ = local_displacements(g);
    Eigen::Vector3d f, k;
    for (int i = 0; i < 3; ++i) {
      const JointCurveResponse r =
          curves_[static_cast<std::size_t>(i)]->trial(trial_local_[i] - committed_local_[i]);
      f[i] = r.force;
      k[i] = r.tangent;
    }
    trial_force_ = f;
    const double u = trial_local_[0], v = trial_local_[1];
    // (5.3.b) T = ∂(u, v, θ)/∂(u1, v1, α1, u2, v2, α2), 6x3.
    Eigen::Matrix<double, 6, 3> T;
    T << -c, s, 0.0,  //
        -s, -c, 0.0,  //
        v, -u, -1.0,  //
        c, -s, 0.0,   //
        s, c, 0.0,    //
        0.0, 0.0, 1.0;
    response.force = T * f;
    if (!trial.want_tangent) return;
    // In the response's own storage (ElementResponse); noalias(): evaluated as when a new
    // matrix is built from the product (the same bits).
    Matrix& K = response.stiffness;
    K.noalias() = T * k.asDiagonal() * T.transpose();
    // (5.4.b, c) geometric terms Σ_k G_k f_k: only the α1 row and column are non-zero.
    const Eigen::Matrix<double, 6, 1> gu =
        (Eigen::Matrix<double, 6, 1>() << s, -c, -u, -s, c, 0.0).finished();
    const Eigen::Matrix<double, 6, 1> gv =
        (Eigen::Matrix<double, 6, 1>() << c, s, -v, -c, -s, 0.0).finished();
    const Eigen::Matrix<double, 6, 1> geo = f[0] * gu + f[1] * gv;
    for (int i = 0; i < 6; ++i) {
      if (i == 2) continue;
      K(i, 2) += geo[i];
      K(2, i) += geo[i];
    }
    K(2, 2) += geo[2];
  }

  void commit() override {
    committed_local_ = trial_local_;
    committed_force_ = trial_force_;
    for (auto& curve : curves_) curve->commit();
  }
  void revert() override {
    trial_local_ = committed_local_;
    trial_force_ = committed_force_;
    for (auto& curve : curves_) curve->revert();
  }

  /// Checkpoints: the curves' states and the local deformations and forces.
  bool save_state(StateWriter& out) const override {
    for (const auto& curve : curves_) nested_state(out, *curve, "joint curve");
    out(committed_local_, trial_local_, committed_force_, trial_force_);
    return true;
  }
  void load_state(StateReader& in) override {
    for (auto& curve : curves_) nested_state(in, *curve, "joint curve");
    in(committed_local_, trial_local_, committed_force_, trial_force_);
  }

  /// Local deformations and forces of the committed state.
  ElementReport report() const override {
    return {{"d_ux", committed_local_[0]}, {"d_uy", committed_local_[1]},
            {"d_rz", committed_local_[2]}, {"f_ux", committed_force_[0]},
            {"f_uy", committed_force_[1]}, {"f_rz", committed_force_[2]}};
  }

 private:
  std::vector<int> nodes_;
  double angle_;
  JointCurves2d curves_;
  Eigen::Vector3d committed_local_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d trial_local_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d committed_force_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d trial_force_ = Eigen::Vector3d::Zero();
};

}  // namespace chord::joint
