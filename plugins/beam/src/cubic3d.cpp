// The 3D elastic cubic beam-column: the 2D cubic (cubic2d.hpp) in each local plane, one
// axial strain with both planes' bowing, St Venant torsion (see cubic3d.hpp).

#include <chord_beam/cubic2d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/cubic3d.hpp>

#include <cmath>
#include <stdexcept>

namespace chord::beam {

namespace {

// Positions of (θ1, θ2) of each plane in q: x–y plane (E·Iz), x–z plane (E·Iy).
constexpr int kCubicPlane[2][2] = {{0, 2}, {1, 3}};

double bowing(double t1, double t2) { return (2.0 * t1 * t1 + 2.0 * t2 * t2 - t1 * t2) / 30.0; }

}  // namespace

Cubic3d::Cubic3d(BeamSection3d section, double L) : section_(section), length_(L) {
  if (!(section.EA > 0.0) || !(section.EIy > 0.0) || !(section.EIz > 0.0) || !(section.GJ > 0.0) ||
      !(L > 0.0) || !std::isfinite(section.EA + section.EIy + section.EIz + section.GJ + L))
    throw std::invalid_argument("3D cubic element: EA, EIy, EIz, GJ and L must be > 0");
}

double Cubic3d::axial_strain(const Vector6d& q) const {
  // eq. 3.35.a with the bowing of both planes (cf. eq. 2.20)
  return q(Chord3dIndex::delta) / length_ + bowing(q(0), q(2)) + bowing(q(1), q(3));
}

Vector6d Cubic3d::strain_gradient(const Vector6d& q) const {
  Vector6d e = Vector6d::Zero();
  for (const auto& p : kCubicPlane) {
    e(p[0]) = (4.0 * q(p[0]) - q(p[1])) / 30.0;
    e(p[1]) = (4.0 * q(p[1]) - q(p[0])) / 30.0;
  }
  e(Chord3dIndex::delta) = 1.0 / length_;
  return e;
}

ChordResponse3d Cubic3d::compute(const Vector6d& q, bool want_tangent) const {
  const double L = length_, EA = section_.EA;
  const double F = EA * axial_strain(q);
  const Vector6d e = strain_gradient(q);
  const double EI[2] = {section_.EIz, section_.EIy};  // x–y plane bends with E·Iz
  ChordResponse3d out;
  out.force = (F * L) * e;  // F·L·∂ε/∂q; its Δ entry is F
  for (int p = 0; p < 2; ++p) {
    const double t1 = q(kCubicPlane[p][0]), t2 = q(kCubicPlane[p][1]);
    out.force(kCubicPlane[p][0]) += (EI[p] / L) * (4.0 * t1 + 2.0 * t2);
    out.force(kCubicPlane[p][1]) += (EI[p] / L) * (2.0 * t1 + 4.0 * t2);
  }
  out.force(Chord3dIndex::twist) = section_.GJ / L * q(Chord3dIndex::twist);
  if (want_tangent) {
    out.tangent.setZero();
    for (int p = 0; p < 2; ++p) {
      const Eigen::Matrix2d kb = cubic2d_bending_stiffness(EI[p], L, F);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) out.tangent(kCubicPlane[p][i], kCubicPlane[p][j]) = kb(i, j);
    }
    out.tangent(Chord3dIndex::twist, Chord3dIndex::twist) = section_.GJ / L;
    out.tangent += (EA * L) * e * e.transpose();
  }
  return out;
}

}  // namespace chord::beam
