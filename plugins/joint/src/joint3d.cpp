#include <chord_joint/joint3d.hpp>

namespace chord::joint {

JointField rotated(const Vector12d& g, int node, const Eigen::Vector3d& v0) {
  const int at = 6 * node + 3;
  const beam::RotatedVector r = beam::rotate_vector(g.segment<3>(at), v0, true);
  JointField f;
  f.v = r.value;
  f.j.block<3, 3>(0, at) = r.jacobian;
  for (int a = 0; a < 3; ++a)
    f.h[static_cast<std::size_t>(a)].block<3, 3>(at, at) = r.hessian[static_cast<std::size_t>(a)];
  return f;
}

JointScalar dot(const JointField& a, const JointField& b) {
  JointScalar s;
  s.v = a.v.dot(b.v);
  s.g = a.j.transpose() * b.v + b.j.transpose() * a.v;
  const Matrix12d cross = a.j.transpose() * b.j;
  s.h = cross + cross.transpose();
  for (std::size_t c = 0; c < 3; ++c)
    s.h += a.v[static_cast<Eigen::Index>(c)] * b.h[c] + b.v[static_cast<Eigen::Index>(c)] * a.h[c];
  return s;
}

Joint3dKinematics joint3d_kinematics(const Joint3dState& c, const Vector12d& g) {
  const JointField x = rotated(g, 0, c.x), y = rotated(g, 0, c.y), z = rotated(g, 0, c.z);
  const JointField y2 = rotated(g, 1, c.y2), z2 = rotated(g, 1, c.z2);
  const JointField y21 = rotated(g, 1, c.y);  // the fictitious vector ²¹y (5.6.c)
  JointField d;                               // d = d0 + Δu2 − Δu1 (5.6.b)
  d.v = c.d + g.segment<3>(6) - g.segment<3>(0);
  d.j.block<3, 3>(0, 0) = -Eigen::Matrix3d::Identity();
  d.j.block<3, 3>(0, 6) = Eigen::Matrix3d::Identity();
  std::array<JointScalar, 6> l{dot(x, d),   dot(y, d),  dot(z, d),
                               dot(y21, z), dot(z2, x), dot(y2, x)};
  l[5].v = -l[5].v;  // δθz = −y2·x
  l[5].g = -l[5].g;
  l[5].h = -l[5].h;
  Joint3dKinematics k;
  for (int i = 0; i < 6; ++i) {
    const auto& s = l[static_cast<std::size_t>(i)];
    // Translations are current values; rotations are committed + increment (5.7).
    k.local[i] = i < 3 ? s.v : c.local[i] + s.v;
    k.T.col(i) = s.g;
    k.G[static_cast<std::size_t>(i)] = s.h;
  }
  k.trial = c;
  k.trial.x = x.v;
  k.trial.y = y.v;
  k.trial.z = z.v;
  k.trial.y2 = y2.v;
  k.trial.z2 = z2.v;
  k.trial.d = d.v;
  k.trial.local = k.local;
  return k;
}

Joint3dState reset_vectors(Joint3dState s) {
  s.x.normalize();
  s.y = (s.y - s.y.dot(s.x) * s.x).normalized();
  s.z = s.x.cross(s.y);
  s.y2 = (s.y2 - s.y2.dot(s.x) * s.x).normalized();
  s.z2 = s.x.cross(s.y2);
  return s;
}

}  // namespace chord::joint
