#include <chord_dynamic_elements/mass_matrices.hpp>

namespace chord::dynamics {

Eigen::Matrix4d cubic_transverse_mass(double M, double L, double sign) {
  const double a = M / 420.0;
  const double b = sign * 22.0 * L, c = sign * 13.0 * L;
  Eigen::Matrix4d m;
  m << 156.0, b, 54.0, -c,              //
      b, 4.0 * L * L, c, -3.0 * L * L,  //
      54.0, c, 156.0, -b,               //
      -c, -3.0 * L * L, -b, 4.0 * L * L;
  return a * m;
}

Matrix6d cubic_mass_local_2d(double M, double L) {
  Matrix6d m = Matrix6d::Zero();
  m(0, 0) = m(3, 3) = M / 3.0;
  m(0, 3) = m(3, 0) = M / 6.0;
  const Eigen::Matrix4d t = cubic_transverse_mass(M, L, 1.0);
  const int idx[4] = {1, 2, 4, 5};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) m(idx[i], idx[j]) = t(i, j);
  return m;
}

Matrix12d cubic_mass_local_3d(double M, double L) {
  Matrix12d m = Matrix12d::Zero();
  m(0, 0) = m(6, 6) = M / 3.0;
  m(0, 6) = m(6, 0) = M / 6.0;
  const Eigen::Matrix4d tz = cubic_transverse_mass(M, L, 1.0);   // v, θz
  const Eigen::Matrix4d ty = cubic_transverse_mass(M, L, -1.0);  // w, θy
  const int iz[4] = {1, 5, 7, 11};
  const int iy[4] = {2, 4, 8, 10};
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) {
      m(iz[i], iz[j]) = tz(i, j);
      m(iy[i], iy[j]) = ty(i, j);
    }
  return m;
}

Eigen::Matrix3d triad_with_x(const Eigen::Vector3d& ex) {
  const Eigen::Vector3d v = beam::default_orientation(ex);
  const Eigen::Vector3d ez = ex.cross(v).normalized();
  Eigen::Matrix3d R;
  R.row(0) = ex.transpose();
  R.row(1) = ez.cross(ex).transpose();
  R.row(2) = ez.transpose();
  return R;
}

Matrix6d cubic_mass_global_2d(double M, double L, double dx, double dy) {
  const Matrix6d T = linear::block_transformation(linear::rotation_2d(dx, dy), 2);
  return T.transpose() * cubic_mass_local_2d(M, L) * T;
}

Matrix12d cubic_mass_global_3d(double M, double L, const Eigen::Vector3d& ex) {
  const Matrix12d T = linear::block_transformation(triad_with_x(ex), 4);
  return T.transpose() * cubic_mass_local_3d(M, L) * T;
}

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& rotation) {
  const double angle = rotation.norm();
  if (!(angle > 0.0)) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, rotation / angle).toRotationMatrix();
}

Eigen::Matrix3d minimal_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Eigen::Quaterniond::FromTwoVectors(a, b).toRotationMatrix();
}

Eigen::Matrix3d follow_chord(const Eigen::Matrix3d& R, const Eigen::Vector3d& ex,
                             const Eigen::Vector3d& rotation) {
  Eigen::Vector3d ey = rotation_matrix(rotation) * R.row(1).transpose();
  ey -= ey.dot(ex) * ex;
  if (!(ey.norm() > 1e-8)) {
    // The turned y axis lies along the new chord: fall back on the minimal rotation.
    ey = minimal_rotation(R.row(0).transpose(), ex) * R.row(1).transpose();
    ey -= ey.dot(ex) * ex;
  }
  ey.normalize();
  Eigen::Matrix3d out;
  out.row(0) = ex.transpose();
  out.row(1) = ey.transpose();
  out.row(2) = ex.cross(ey).transpose();
  return out;
}

}  // namespace chord::dynamics
