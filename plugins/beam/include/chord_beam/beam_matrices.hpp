#pragma once
/// \file beam_matrices.hpp
/// Linear (small-displacement) Euler–Bernoulli frame element: local stiffness matrices, local
/// axes and transformations (used by elastic_beam and the dynamic elements).
///
/// Freedoms per node: 2D (ux, uy, rz); 3D (ux, uy, uz, rx, ry, rz). Local matrices use the
/// same order in local axes. Global K = Tᵀ k T with T = diag(R, …, R), R's rows the local axes.
///
/// 3D local axes: x from node 1 to node 2; the orientation vector v lies in the local x–y
/// plane: z = (x × v)/|x × v|, y = z × x. The default v is the rule of orientation.hpp
/// (global Z, or global X for a member parallel to Z). A v (nearly) parallel to the member
/// is rejected.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chord_beam/orientation.hpp>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace chord::linear {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Matrix12d = Eigen::Matrix<double, 12, 12>;

/// Bending block over (transverse displacement 1, rotation 1, displacement 2, rotation 2).
/// sign = +1 for the x–y plane (rz = dv/dx), −1 for the x–z plane (ry = −dw/dx).
inline Eigen::Matrix4d bending_block(double EI, double L, double sign) {
  const double a = 12.0 * EI / (L * L * L);
  const double b = sign * 6.0 * EI / (L * L);
  const double c = 4.0 * EI / L;
  const double d = 2.0 * EI / L;
  Eigen::Matrix4d k;
  k << a, b, -a, b,   //
      b, c, -b, d,    //
      -a, -b, a, -b,  //
      b, d, -b, c;
  return k;
}

/// 2D local stiffness over (u1, v1, θ1, u2, v2, θ2).
inline Matrix6d local_stiffness_2d(double E, double A, double I, double L) {
  Matrix6d k = Matrix6d::Zero();
  const double axial = E * A / L;
  k(0, 0) = k(3, 3) = axial;
  k(0, 3) = k(3, 0) = -axial;
  const Eigen::Matrix4d kb = bending_block(E * I, L, 1.0);
  const int idx[4] = {1, 2, 4, 5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) k(idx[i], idx[j]) = kb(i, j);
  return k;
}

/// 3D local stiffness over (u1, v1, w1, θx1, θy1, θz1, u2, …, θz2).
inline Matrix12d local_stiffness_3d(double E, double G, double A, double Iy, double Iz, double J,
                                    double L) {
  Matrix12d k = Matrix12d::Zero();
  const double axial = E * A / L;
  k(0, 0) = k(6, 6) = axial;
  k(0, 6) = k(6, 0) = -axial;
  const double torsion = G * J / L;
  k(3, 3) = k(9, 9) = torsion;
  k(3, 9) = k(9, 3) = -torsion;
  const Eigen::Matrix4d kz = bending_block(E * Iz, L, 1.0);   // v, θz
  const Eigen::Matrix4d ky = bending_block(E * Iy, L, -1.0);  // w, θy
  const int iz[4] = {1, 5, 7, 11};
  const int iy[4] = {2, 4, 8, 10};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      k(iz[i], iz[j]) = kz(i, j);
      k(iy[i], iy[j]) = ky(i, j);
    }
  return k;
}

/// 2D rotation: rows are local x, y, z (z = global Z) for a member along (dx, dy).
inline Eigen::Matrix3d rotation_2d(double dx, double dy) {
  const double L = std::hypot(dx, dy);
  const double c = dx / L;
  const double s = dy / L;
  Eigen::Matrix3d R;
  R << c, s, 0.0,  //
      -s, c, 0.0,  //
      0.0, 0.0, 1.0;
  return R;
}

/// 3D local axes as the rows of R, for a member from x1 to x2 and an orientation vector v in
/// the local x–y plane (default when absent). Throws std::invalid_argument when v is zero or
/// parallel to the member, or the member has no length.
inline Eigen::Matrix3d local_axes_3d(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                                     const std::optional<Eigen::Vector3d>& orientation = {}) {
  const Eigen::Vector3d d = x2 - x1;
  const double L = d.norm();
  if (!(L > 0.0)) throw std::invalid_argument("the element has zero length");
  const Eigen::Vector3d ex = d / L;
  const Eigen::Vector3d v = orientation ? *orientation : beam::default_orientation(ex);
  const double vn = v.norm();
  if (!(vn > 0.0)) throw std::invalid_argument("the orientation vector is zero");
  const Eigen::Vector3d n = ex.cross(v / vn);
  if (n.norm() < beam::orientation_parallel_tolerance)
    throw std::invalid_argument("the orientation vector is parallel to the element axis");
  const Eigen::Vector3d ez = n.normalized();
  const Eigen::Vector3d ey = ez.cross(ex);
  Eigen::Matrix3d R;
  R.row(0) = ex.transpose();
  R.row(1) = ey.transpose();
  R.row(2) = ez.transpose();
  return R;
}

/// Block-diagonal transformation diag(R, R, …) of size (3·blocks) from global to local.
inline Eigen::MatrixXd block_transformation(const Eigen::Matrix3d& R, int blocks) {
  Eigen::MatrixXd T = Eigen::MatrixXd::Zero(3 * blocks, 3 * blocks);
  for (int b = 0; b < blocks; ++b) T.block<3, 3>(3 * b, 3 * b) = R;
  return T;
}

}  // namespace chord::linear
