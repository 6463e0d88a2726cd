#pragma once
/// \file quartic3d_subdivision.hpp
/// Geometry shared by the 3D quartic elements that subdivide themselves (thesis 3.4; the 3D
/// counterpart of quartic2d_subdivision.hpp): a 3D quartic parent at the last equilibrium,
/// from which new nodes and children take their state (3.4.1.2, 3.4.2.2): points on the
/// initial (imperfect) and deflected shape with the nonlinear axial displacement of eq. 2.19
/// in both local planes, the global displacements of a new node, the end triads (the parent's
/// at its old nodes, the deflected shape's tangent and the interpolated twist at a new node),
/// and a child's initial chord, imperfection and committed chord state, each end's y vector
/// reset onto the child's chord as in eq. 2.12.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <chord/element.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_beam/quartic3d.hpp>
#include <cmath>
#include <utility>

namespace chord::beam {

/// An end triad of the deflected shape in θ-space (the chord system's t, y, z of eq. 2.9.a).
using Triad3d = std::array<Eigen::Vector3d, 3>;

/// Initial chord, start point and imperfection of a child over [xa, xb] of a 3D parent.
struct QuarticChild3d {
  Eigen::Vector3d start;               ///< initial position of the child's end 1
  Chord3d chord;                       ///< initial chord, oriented by the parent's initial y
  QuarticImperfection3d imperfection;  ///< the parent's initial shape, from that chord
};

/// A child's committed chord (Chord3d::set_committed): current chord vector, the end y
/// vectors reset onto it, and the chord displacements q = (θ1y, θ1z, θ2y, θ2z, Δ, φ).
struct ChildChordState3d {
  Eigen::Vector3d chord;
  std::array<Eigen::Vector3d, 2> y;
  Vector6d q;
};

/// The smallest rotation taking unit vector a onto unit vector b (as eq. 2.12).
inline Eigen::Matrix3d smallest_rotation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d k = a.cross(b);
  const double c = a.dot(b);
  Eigen::Matrix3d sk;
  sk << 0, -k.z(), k.y(), k.z(), 0, -k.x(), -k.y(), k.x(), 0;
  return Eigen::Matrix3d::Identity() + sk + sk * sk / (1.0 + c);
}

/// θ of an end triad against a chord direction x (eq. 2.10.a, exact in one plane); returns
/// the triad's y carried onto the chord by the smallest rotation (eq. 2.12).
inline Eigen::Vector3d chord_end_state(const Triad3d& tri, const Eigen::Vector3d& x, double& th_y,
                                       double& th_z) {
  const double xt = x.dot(tri[0]);
  th_y = std::atan2(-x.dot(tri[1]), xt);
  th_z = std::atan2(-x.dot(tri[2]), xt);
  return smallest_rotation(tri[0], x) * tri[1];
}

/// A 3D quartic parent at the last equilibrium, seen along its chord x ∈ [−L/2, L/2].
class Quartic3dSubdivision {
 public:
  /// `x1`, `x2` initial end positions, `y_initial` the initial local y (orientation);
  /// `chord`, `quartic` the parent's (committed); `qe` its elastic chord displacements and
  /// `t` its mid-side displacements at the last equilibrium; `d1`, `d2` the end nodes'
  /// displacements there; `elongation` a plastic elongation spread uniformly (hinges; else 0).
  Quartic3dSubdivision(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                       const Eigen::Vector3d& y_initial, const Chord3d& chord,
                       const Quartic3d& quartic, const Vector6d& qe, const Eigen::Vector2d& t,
                       const Vector& d1, const Vector& d2, double elongation = 0.0)
      : x1_(x1),
        L_(quartic.length()),
        e0_((x2 - x1).normalized()),
        v_{QuarticShape2d{qe(0), qe(2), t(0)}, QuarticShape2d{qe(1), qe(3), t(1)}},
        v0_(quartic.imperfection()),
        q_(chord.committed_q()),
        xc_(chord.committed_x()),
        y1_(chord.committed_y(0)),
        z1_(chord.committed_z(0)),
        end_y_{chord.committed_y(0), chord.committed_y(1)},
        end_z_{chord.committed_z(0), chord.committed_z(1)},
        end_position_{x1 + d1.head<3>(), x2 + d2.head<3>()},
        r1_(d1.tail<3>()),
        r2_(d2.tail<3>()),
        elongation_(elongation) {
    ya_ = (y_initial - y_initial.dot(e0_) * e0_).normalized();
    za_ = e0_.cross(ya_);
    Quartic3d::Vector8d q8;
    q8 << qe, t;
    eps_ = quartic.axial_strain(q8);
  }

  double length() const { return L_; }
  /// The elastic shapes from the chord: v (x–y plane), w (x–z plane).
  const std::array<QuarticShape2d, 2>& shapes() const { return v_; }
  const Eigen::Vector3d& initial_y() const { return ya_; }
  /// Deflected position of end e (0, 1) at the last equilibrium.
  const Eigen::Vector3d& end_position(int e) const { return end_position_[e]; }

  /// Point of the initial (imperfect) shape at x.
  Eigen::Vector3d initial_point(double x) const {
    return x1_ + (x + 0.5 * L_) * e0_ + quartic2d_shape(L_, v0_.y, x) * ya_ +
           quartic2d_shape(L_, v0_.z, x) * za_;
  }

  /// Current local y, z at fraction fr of the length: end 1's y turned about the chord by
  /// the twist's share (φ spread linearly, eq. 2.22).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> axes_at(double fr) const {
    const double a = q_(5) * fr;
    const Eigen::Vector3d y = std::cos(a) * y1_ + std::sin(a) * z1_;
    return {y, xc_.cross(y)};
  }

  /// Axial displacement along the chord from end 1 (eq. 2.19, both planes):
  /// u' = ε − ½(v'² + w'²) − (v'v0' + w'w0'), plus the plastic elongation spread uniformly.
  double axial_displacement(double x) const {
    const QuarticSlope2d v(L_, v_[0]), v0(L_, v0_.y), w(L_, v_[1]), w0(L_, v0_.z);
    const double strain =
        simpson_integral(-0.5 * L_, x, [&](double a, double h, double* values, int points) {
          axial_integrand_3d(a, h, L_, eps_, v, v0, w, w0, values, points);
        });
    return strain + elongation_ * (x + 0.5 * L_) / L_;
  }

  /// Point of the deflected shape at the last equilibrium at x.
  Eigen::Vector3d current_point(double x) const {
    const auto [y, z] = axes_at(fraction(x));
    const double v = quartic2d_shape(L_, v_[0], x) + quartic2d_shape(L_, v0_.y, x);
    const double w = quartic2d_shape(L_, v_[1], x) + quartic2d_shape(L_, v0_.z, x);
    return end_position_[0] + (x + 0.5 * L_ + axial_displacement(x)) * xc_ + v * y + w * z;
  }

  /// Global displacements of a new node at x: the deflected point minus the initial one; the
  /// rotations interpolated between the ends (output only: the 3D elements work with
  /// rotation increments and end triads, eq. 2.9).
  Vector node_displacement(double x) const {
    const double f = fraction(x);
    Vector d(6);
    d << current_point(x) - initial_point(x), (1 - f) * r1_ + f * r2_;
    return d;
  }

  /// Parent's end triad e: its committed end vectors turned by its bending rotations.
  Triad3d end_triad(int e) const {
    const Eigen::Vector3d& y = end_y_[e];
    const Eigen::Vector3d& z = end_z_[e];
    const Eigen::Matrix3d R = rotation_matrix(q_(2 * e) * z - q_(2 * e + 1) * y);
    return {R * xc_, R * y, R * z};
  }

  /// Triad of the deflected shape at x: its tangent, and the twisted y made normal to it.
  Triad3d triad_at(double x) const {
    const auto [y, z] = axes_at(fraction(x));
    const Eigen::Vector3d t =
        (xc_ + quartic2d_slope(L_, v_[0], x) * y + quartic2d_slope(L_, v_[1], x) * z).normalized();
    const Eigen::Vector3d yt = (y - y.dot(t) * t).normalized();
    return {t, yt, t.cross(yt)};
  }

  /// A child over [xa, xb]: its initial chord between the points of the parent's initial
  /// shape (local y from the parent's initial y) and the parent's initial shape as its
  /// imperfection (offsets at its quarter points).
  QuarticChild3d child(double xa, double xb) const {
    const Eigen::Vector3d pa = initial_point(xa), pb = initial_point(xb);
    const Chord3d chord(pa, pb, ya_);
    const double lc = chord.initial_length();
    const Eigen::Vector3d ec = (pb - pa) / lc;
    const Eigen::Vector3d yc = (ya_ - ya_.dot(ec) * ec).normalized(), zc = ec.cross(yc);
    std::array<double, 3> oy{}, oz{};
    for (int k = 0; k < 3; ++k) {
      const double f = 0.25 * (k + 1);
      const Eigen::Vector3d off = initial_point(xa + f * (xb - xa)) - (pa + f * (pb - pa));
      oy[static_cast<std::size_t>(k)] = off.dot(yc);
      oz[static_cast<std::size_t>(k)] = off.dot(zc);
    }
    return {pa, chord, quartic3d_imperfection(lc, oy, oz)};
  }

  /// The committed chord state of the child over [xa, xb] (initial length `lc`) between
  /// deflected points ca, cb with end triads tri_a, tri_b (the parent's θ-space) and the twist
  /// over its span. The θ of a quartic are measured from its imperfect shape, so the
  /// triads are first carried into the child's θ-space: turned, in the current configuration,
  /// by the child's initial chord's tilt from the parent's (the mean imperfection slopes
  /// (v0(xb) − v0(xa))/(xb − xa) in both planes); the child's θ are then the parent's elastic
  /// slopes less the mean elastic slopes over the child, as the 2D transfer gives.
  ChildChordState3d child_state(const Triad3d& tri_a, const Triad3d& tri_b,
                                const Eigen::Vector3d& ca, const Eigen::Vector3d& cb, double xa,
                                double xb, double lc, double twist) const {
    const double dy = (quartic2d_shape(L_, v0_.y, xb) - quartic2d_shape(L_, v0_.y, xa)) / (xb - xa);
    const double dz = (quartic2d_shape(L_, v0_.z, xb) - quartic2d_shape(L_, v0_.z, xa)) / (xb - xa);
    const auto [y, z] = axes_at(fraction(0.5 * (xa + xb)));
    const Eigen::Matrix3d tilt = smallest_rotation(xc_, (xc_ + dy * y + dz * z).normalized());
    auto turned = [&](const Triad3d& t) { return Triad3d{tilt * t[0], tilt * t[1], tilt * t[2]}; };
    ChildChordState3d s;
    s.chord = cb - ca;
    const Eigen::Vector3d x = s.chord.normalized();
    s.y[0] = chord_end_state(turned(tri_a), x, s.q(0), s.q(1));
    s.y[1] = chord_end_state(turned(tri_b), x, s.q(2), s.q(3));
    s.q(4) = s.chord.norm() - lc;
    s.q(5) = twist;
    return s;
  }

  /// The first (ty, tz) of a child over [xa, xb] (geometry `part`, from child(xa, xb)): the
  /// offset of the parent's deflected shape at the child's middle from the straight line
  /// between its ends, in the parent's chord planes, less the child's imperfection there (the
  /// child's own solution for (ty, tz) starts from it, Quartic3d::start_from).
  Eigen::Vector2d part_midside(const QuarticChild3d& part, double xa, double xb) const {
    const QuarticShape2d* v0[2] = {&v0_.y, &v0_.z};
    auto shape = [&](int p, double x) {
      return quartic2d_shape(L_, v_[static_cast<std::size_t>(p)], x) +
             quartic2d_shape(L_, *v0[p], x);
    };
    const double xm = 0.5 * (xa + xb);
    return {shape(0, xm) - 0.5 * (shape(0, xa) + shape(0, xb)) - part.imperfection.y.t,
            shape(1, xm) - 0.5 * (shape(1, xa) + shape(1, xb)) - part.imperfection.z.t};
  }

  /// The parent's twist φ (committed).
  double twist() const { return q_(5); }
  double fraction(double x) const { return (x + 0.5 * L_) / L_; }

 private:
  Eigen::Vector3d x1_;
  double L_;
  Eigen::Vector3d e0_, ya_, za_;
  std::array<QuarticShape2d, 2> v_;
  QuarticImperfection3d v0_;
  Vector6d q_;
  Eigen::Vector3d xc_, y1_, z1_;
  std::array<Eigen::Vector3d, 2> end_y_, end_z_, end_position_;
  Eigen::Vector3d r1_, r2_;
  double elongation_;
  double eps_ = 0.0;
};

}  // namespace chord::beam
