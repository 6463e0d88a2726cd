#pragma once
/// \file quartic2d_subdivision.hpp
/// Geometry shared by the 2D quartic elements that subdivide themselves (thesis 3.4): the
/// bending moment along the span with the axial force acting on the deflected and imperfect
/// shape (eq. 3.49), and the parent's shapes at the last equilibrium from which new nodes
/// and children take their state (3.4.1.2, 3.4.2.2): points on the initial (imperfect) and
/// current shape, the nonlinear axial displacement along the chord (eq. 2.19), the global
/// displacements of a new node, and a child's initial chord and imperfection.

#include <Eigen/Core>
#include <array>
#include <chord/element.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/quartic2d.hpp>
#include <cmath>

namespace chord::beam {

/// The slope v'(x) of the quartic of eq. 2.16.b as a cubic in ξ = x/L, its coefficients
/// computed once for a shape (a Simpson sum asks for 401 slopes of the same one). at(ξ)
/// does the operations of the formula in its order: the same bits.
struct QuarticSlope2d {
  double c0, c1, c2, c3;
  QuarticSlope2d(double L, const QuarticShape2d& s) {
    const double sum = s.theta1 + s.theta2, diff = s.theta1 - s.theta2;
    c0 = -0.25 * sum;
    c1 = 2.0 * (0.5 * diff - 8.0 * s.t / L);
    c2 = 3.0 * sum;
    c3 = 4.0 * (-2.0 * diff + 16.0 * s.t / L);
  }
  double at(double xi) const { return c0 + c1 * xi + c2 * xi * xi + c3 * xi * xi * xi; }
};

/// Slope v'(x) of the quartic of eq. 2.16.b (x ∈ [−L/2, L/2]):
/// −(θ1+θ2)/4 + 2((θ1−θ2)/2 − 8t/L)ξ + 3(θ1+θ2)ξ² + 4(16t/L − 2(θ1−θ2))ξ³.
inline double quartic2d_slope(double L, const QuarticShape2d& s, double x) {
  return QuarticSlope2d(L, s).at(x / L);
}

/// The axial displacement of eq. 2.19 along a quartic is ∫ ε − ½v'² − v'v0' from end 1, a
/// polynomial of degree 6 integrated by Simpson's rule on 400 intervals (within Simpson's
/// (b − a)h⁴·max|g⁗|/180, about 1e-11 of it): the integrand's values at a + h·k, k = 0..400,
/// then their sum in order (quartic_axial_integral.cpp: the values in a vectorized loop, the
/// same bits as one loop taking and weighting each value).
inline constexpr int kSimpsonIntervals = 400;

/// ε − ½v'² − v'v0' at a + h·k, k = 0..points − 1 (Simpson's 401 by default), into
/// `values` (slopes at ξ = x/L).
void axial_integrand_2d(double a, double h, double L, double eps, const QuarticSlope2d& v,
                        const QuarticSlope2d& v0, double* values,
                        int points = kSimpsonIntervals + 1);
/// ε − ½(v'² + w'²) − (v'v0' + w'w0') likewise (both planes of a 3D quartic).
void axial_integrand_3d(double a, double h, double L, double eps, const QuarticSlope2d& v,
                        const QuarticSlope2d& v0, const QuarticSlope2d& w, const QuarticSlope2d& w0,
                        double* values, int points = kSimpsonIntervals + 1);
/// Simpson's sum h/3·(g0 + 4g1 + 2g2 + … + 4g399 + g400) of the 401 values, in that order.
double simpson_sum(const double* values, double h);

/// ∫ over [a, b] of the integrand whose values `fill(a, h, values, points)` gives at a + h·k,
/// k < points (as axial_integrand_2d). Over an empty interval (b = a) it is 0 from the value
/// at a alone, without the 401: the zero of h = 0 times the sum but for its sign, which no
/// caller's next addition keeps (a NaN or infinite value at a still gives NaN).
template <class Fill>
double simpson_integral(double a, double b, const Fill& fill) {
  if (b == a) {
    double at_a = 0.0;
    fill(a, 0.0, &at_a, 1);
    return at_a * 0.0;
  }
  const double h = (b - a) / kSimpsonIntervals;
  std::array<double, kSimpsonIntervals + 1> values;
  fill(a, h, values.data(), kSimpsonIntervals + 1);
  return simpson_sum(values.data(), h);
}

/// Bending moment of eq. 3.49 at x for chord forces f = (M1, M2, F), the elastic shape v
/// (measured from the imperfect shape) and the imperfection v0:
/// M(x) = (M2 − M1)/2 + (M1 + M2)·x/L + F·(v + v0)(x).
inline double quartic2d_moment(double L, const Eigen::Vector3d& f, const QuarticShape2d& v,
                               const QuarticShape2d& v0, double x) {
  return 0.5 * (f(1) - f(0)) + (f(0) + f(1)) * x / L +
         f(2) * (quartic2d_shape(L, v, x) + quartic2d_shape(L, v0, x));
}

/// Initial chord, start point and imperfection of a child over [xa, xb] of a parent.
struct QuarticChild2d {
  Eigen::Vector2d start;          ///< initial position of the child's end 1
  Chord2d chord;                  ///< initial chord between the points of the initial shape
  std::array<double, 3> offsets;  ///< initial shape's offsets from that chord (0.25, 0.5, 0.75)
  QuarticShape2d imperfection;    ///< the quartic through them
};

/// A 2D quartic parent at the last equilibrium, seen along its chord x ∈ [−L/2, L/2].
class Quartic2dSubdivision {
 public:
  /// `x1` initial position of end 1; `chord`, `quartic` the parent's; `q` its elastic chord
  /// displacements (θ1, θ2, Δ) and `t` its mid-side displacement at the last equilibrium;
  /// `current` its chord there (Chord2d::state) and `d1` the displacements of end 1;
  /// `elongation` a plastic elongation spread uniformly along the length (hinges; else 0).
  Quartic2dSubdivision(const Eigen::Vector2d& x1, const Chord2d& chord, const Quartic2d& quartic,
                       const Eigen::Vector3d& q, double t, const Chord2dState& current,
                       const Eigen::Vector2d& d1, double elongation = 0.0)
      : x1_(x1),
        L_(quartic.length()),
        v_{q(0), q(1), t},
        v0_(quartic.imperfection()),
        rotation_(current.rotation),
        e0_(std::cos(chord.angle()), std::sin(chord.angle())),
        n0_(-e0_.y(), e0_.x()),
        x1c_(x1 + d1),
        ec_(current.c, current.s),
        nc_(-current.s, current.c),
        eps_(quartic.axial_strain(Quartic2d::Vector4d(q(0), q(1), q(2), t))),
        elongation_(elongation) {}

  double length() const { return L_; }
  const QuarticShape2d& shape() const { return v_; }
  const QuarticShape2d& imperfection() const { return v0_; }

  /// Point of the initial (imperfect) shape at x.
  Eigen::Vector2d initial_point(double x) const {
    return x1_ + (x + 0.5 * L_) * e0_ + quartic2d_shape(L_, v0_, x) * n0_;
  }

  /// Axial displacement along the chord from end 1 (eq. 2.19): u' = ε − ½v'² − v'v0',
  /// integrated by Simpson's rule, plus the plastic elongation spread uniformly. The last
  /// few points asked for are kept: a split and the indicator ask for the same points of
  /// one parent several times (the new node's, each half's ends and middle).
  double axial_displacement(double x) const {
    for (const AxialAt& m : axial_memo_)
      if (m.valid && m.x == x) return m.u;
    const QuarticSlope2d slope(L_, v_), slope0(L_, v0_);
    const double strain =
        simpson_integral(-0.5 * L_, x, [&](double a, double h, double* values, int points) {
          axial_integrand_2d(a, h, L_, eps_, slope, slope0, values, points);
        });
    const double u = strain + elongation_ * (x + 0.5 * L_) / L_;
    axial_memo_[next_memo_] = {x, u, true};
    next_memo_ = (next_memo_ + 1) % axial_memo_.size();
    return u;
  }

  /// Point of the deflected shape at the last equilibrium at x.
  Eigen::Vector2d current_point(double x) const {
    return x1c_ + (x + 0.5 * L_ + axial_displacement(x)) * ec_ +
           (quartic2d_shape(L_, v_, x) + quartic2d_shape(L_, v0_, x)) * nc_;
  }

  /// Global displacements (ux, uy, rz) of a new node at x: the deflected point minus the
  /// initial one, and the chord rotation plus the elastic slope.
  Vector node_displacement(double x) const {
    Vector d(3);
    d << current_point(x) - initial_point(x), rotation_ + quartic2d_slope(L_, v_, x);
    return d;
  }

  /// A child over [xa, xb]: its initial chord between the points of the parent's initial
  /// shape and the parent's initial shape as its imperfection (offsets at its quarter points).
  QuarticChild2d child(double xa, double xb) const {
    const Eigen::Vector2d pa = initial_point(xa), pb = initial_point(xb);
    const Chord2d chord(pa, pb);
    const Eigen::Vector2d e = (pb - pa) / chord.length(), n(-e.y(), e.x());
    std::array<double, 3> offsets{};
    for (int k = 0; k < 3; ++k) {
      const double f = 0.25 * (k + 1);
      offsets[static_cast<std::size_t>(k)] =
          (initial_point(xa + f * (xb - xa)) - (pa + f * (pb - pa))).dot(n);
    }
    return {pa, chord, offsets, quartic2d_imperfection(chord.length(), offsets)};
  }

 private:
  Eigen::Vector2d x1_;
  double L_;
  QuarticShape2d v_, v0_;
  double rotation_;
  Eigen::Vector2d e0_, n0_, x1c_, ec_, nc_;
  double eps_;
  double elongation_;
  /// axial_displacement(x) of the last points asked for (a cache of this state's values).
  struct AxialAt {
    double x = 0.0, u = 0.0;
    bool valid = false;
  };
  mutable std::array<AxialAt, 6> axial_memo_{};
  mutable std::size_t next_memo_ = 0;
};

/// The chord of a 2D two-node element (`element`: nodes(), chord(), committed_rotation()) at
/// the last equilibrium, from its end nodes' displacements there.
template <class Beam>
Chord2dState committed_chord_state(RefinementContext& ctx, const Beam& element) {
  const Vector d1 = ctx.displacements(element.nodes()[0]);
  const Vector d2 = ctx.displacements(element.nodes()[1]);
  Vector6d u;
  u << d1.template head<3>(), d2.template head<3>();
  return element.chord().state(u, element.committed_rotation());
}

/// The element at the last equilibrium as subdivision sees it (thesis 3.4.1.2, 3.4.2.2), what
/// every 2D quartic split starts from: `st` its chord there (committed_chord_state), `x1` the
/// initial position of end 1, `quartic` its elastic quartic with chord displacements `q` and
/// mid-side `t` there, `elongation` a plastic elongation (hinges; else 0).
template <class Beam>
Quartic2dSubdivision committed_parent(RefinementContext& ctx, const Beam& element,
                                      const Chord2dState& st, const Eigen::Vector2d& x1,
                                      const Quartic2d& quartic, const Eigen::Vector3d& q, double t,
                                      double elongation = 0.0) {
  const Vector d1 = ctx.displacements(element.nodes()[0]);
  return Quartic2dSubdivision(x1, element.chord(), quartic, q, t, st, d1.template head<2>(),
                              elongation);
}

}  // namespace chord::beam
