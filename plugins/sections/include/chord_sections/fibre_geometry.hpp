#pragma once
/// \file fibre_geometry.hpp
/// Meshing of a fibre section's patches and layers into fibres (the generic `fibre` section,
/// fibre_section.hpp). Each fibre keeps, besides its area and centroid, the exact second
/// moments of the area it stands for, so that the section's elastic resultants are exact
/// integrals over the patches whatever the subdivision; bars are points (their own inertia
/// π d⁴/64 is neglected, as in OpenSees's layers). Positions are in the user's (y, z) frame;
/// the section shifts them to its E-weighted centroid.
///
///  - quadrilateral patch: corners P1..P4 in order (either sense), divided by the bilinear
///    map (ξ, η) ∈ [0, 1]² → P into n12 × n23 cells (n12 along P1→P2, n23 along P2→P3);
///    each cell is the straight-sided quadrilateral of its four mapped corners, integrated
///    exactly (polygon formulas), so the cells tile the patch.
///  - circular patch (annular sector): centre (yc, zc), radii ri ≤ r ≤ ro, angles θ0 ≤ θ ≤ θ1
///    measured from local +y towards +z (point = centre + r(cos θ, sin θ)), divided into
///    nr × nθ cells of equal Δr and Δθ, each integrated exactly in polar coordinates.
///  - straight layer: n bars equally spaced from `start` to `end` (both ends; one bar: the
///    midpoint).
///  - circular layer: n bars on a circle of radius r about `centre`, from θ0 to θ1 (default a
///    full circle: θ1 = θ0 + 360°(1 − 1/n)), equally spaced.

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace chord::sections {

/// One fibre: centroid, area, exact area integrals about the frame's origin, material index
/// and the size of the cell (for the outline; 0 for bars).
struct Fibre {
  double y = 0.0, z = 0.0, area = 0.0;
  double yy = 0.0, zz = 0.0, yz = 0.0;  ///< ∫y² dA, ∫z² dA, ∫yz dA about the frame's origin
  int material = 0;
};

/// At most this many fibres per patch (and per section, fibre_section.hpp).
inline constexpr long max_fibres = 1000000;

namespace fibre_detail {

inline void check_divisions(int n1, int n2) {
  if (n1 < 1 || n2 < 1) throw std::invalid_argument("divisions must be at least 1");
  if (static_cast<long>(n1) * n2 > max_fibres)
    throw std::invalid_argument("too many fibres in one patch (at most 1000000)");
}

using Point = std::array<double, 2>;  // (y, z)

/// Exact area, centroid and second moments of a simple polygon (any orientation).
inline Fibre polygon(const std::vector<Point>& p, int material) {
  double a2 = 0.0, sy = 0.0, sz = 0.0, syy = 0.0, szz = 0.0, syz = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Point& u = p[i];
    const Point& v = p[(i + 1) % p.size()];
    const double c = u[0] * v[1] - v[0] * u[1];
    a2 += c;
    sy += (u[0] + v[0]) * c;
    sz += (u[1] + v[1]) * c;
    syy += (u[0] * u[0] + u[0] * v[0] + v[0] * v[0]) * c;
    szz += (u[1] * u[1] + u[1] * v[1] + v[1] * v[1]) * c;
    syz += (u[0] * v[1] + 2.0 * u[0] * u[1] + 2.0 * v[0] * v[1] + v[0] * u[1]) * c;
  }
  const double sign = a2 < 0.0 ? -1.0 : 1.0;
  Fibre f;
  f.area = sign * a2 / 2.0;
  f.y = sy / (3.0 * a2);
  f.z = sz / (3.0 * a2);
  f.yy = sign * syy / 12.0;
  f.zz = sign * szz / 12.0;
  f.yz = sign * syz / 24.0;
  f.material = material;
  return f;
}

inline Point bilinear(const std::array<Point, 4>& c, double s, double t) {
  Point p{};
  for (int k = 0; k < 2; ++k)
    p[k] = (1 - s) * (1 - t) * c[0][k] + s * (1 - t) * c[1][k] + s * t * c[2][k] +
           (1 - s) * t * c[3][k];
  return p;
}

}  // namespace fibre_detail

/// Fibres of a quadrilateral patch (see the file comment). Throws for a degenerate cell.
inline void add_quadrilateral(std::vector<Fibre>& out,
                              const std::array<std::array<double, 2>, 4>& c, int n12, int n23,
                              int material) {
  fibre_detail::check_divisions(n12, n23);  // before any fibre is made
  for (int i = 0; i < n12; ++i)
    for (int j = 0; j < n23; ++j) {
      const double s0 = double(i) / n12, s1 = double(i + 1) / n12;
      const double t0 = double(j) / n23, t1 = double(j + 1) / n23;
      const Fibre f = fibre_detail::polygon(
          {fibre_detail::bilinear(c, s0, t0), fibre_detail::bilinear(c, s1, t0),
           fibre_detail::bilinear(c, s1, t1), fibre_detail::bilinear(c, s0, t1)},
          material);
      if (!(f.area > 0.0))
        throw std::invalid_argument(
            "the quadrilateral has a cell of zero area (corners in a "
            "line, or not in order round the patch)");
      out.push_back(f);
    }
}

/// Fibres of an annular-sector patch (angles in radians; see the file comment).
inline void add_annular_sector(std::vector<Fibre>& out, double yc, double zc, double ri, double ro,
                               double t0, double t1, int nr, int nt, int material) {
  fibre_detail::check_divisions(nr, nt);
  if (!(ri >= 0.0 && ro > ri)) throw std::invalid_argument("radii must satisfy 0 <= inner < outer");
  if (!(t1 > t0) || t1 - t0 > 2.0 * std::numbers::pi * (1.0 + 1e-12))
    throw std::invalid_argument("angles must rise by more than 0 and at most 360 degrees");
  for (int i = 0; i < nr; ++i)
    for (int j = 0; j < nt; ++j) {
      const double r0 = ri + (ro - ri) * i / nr, r1 = ri + (ro - ri) * (i + 1) / nr;
      const double a0 = t0 + (t1 - t0) * j / nt, a1 = t0 + (t1 - t0) * (j + 1) / nt;
      const double dr2 = (r1 * r1 - r0 * r0) / 2.0, dr3 = (r1 * r1 * r1 - r0 * r0 * r0) / 3.0;
      const double dr4 = (std::pow(r1, 4) - std::pow(r0, 4)) / 4.0, da = a1 - a0;
      // Integrals about the centre: ∫ r cos θ · r dr dθ, etc.
      const double A = dr2 * da;
      const double Sy = dr3 * (std::sin(a1) - std::sin(a0));
      const double Sz = dr3 * (std::cos(a0) - std::cos(a1));
      const double s2 = (std::sin(2 * a1) - std::sin(2 * a0)) / 4.0;
      const double Iyy = dr4 * (da / 2.0 + s2);  // ∫ y² about the centre
      const double Izz = dr4 * (da / 2.0 - s2);
      const double Iyz = dr4 * (std::sin(a1) * std::sin(a1) - std::sin(a0) * std::sin(a0)) / 2.0;
      Fibre f;
      f.area = A;
      f.y = yc + Sy / A;
      f.z = zc + Sz / A;
      f.yy = Iyy + 2.0 * yc * Sy + yc * yc * A;
      f.zz = Izz + 2.0 * zc * Sz + zc * zc * A;
      f.yz = Iyz + yc * Sz + zc * Sy + yc * zc * A;
      f.material = material;
      out.push_back(f);
    }
}

/// A bar (point fibre) of area a at (y, z).
inline void add_bar(std::vector<Fibre>& out, double y, double z, double a, int material) {
  if (!(a > 0.0)) throw std::invalid_argument("a bar needs an area > 0");
  out.push_back({y, z, a, a * y * y, a * z * z, a * y * z, material});
}

/// n bars from (y0, z0) to (y1, z1), both ends included (n = 1: the midpoint).
inline void add_straight_layer(std::vector<Fibre>& out, double y0, double z0, double y1, double z1,
                               int n, double a, int material) {
  if (n < 1 || n > 100000) throw std::invalid_argument("a layer has 1 to 100000 bars");
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 ? 0.5 : double(k) / (n - 1);
    add_bar(out, y0 + t * (y1 - y0), z0 + t * (z1 - z0), a, material);
  }
}

/// n bars on a circle (angles in radians, from +y towards +z), t0 to t1 inclusive.
inline void add_circular_layer(std::vector<Fibre>& out, double yc, double zc, double r, double t0,
                               double t1, int n, double a, int material) {
  if (n < 1 || n > 100000) throw std::invalid_argument("a layer has 1 to 100000 bars");
  for (int k = 0; k < n; ++k) {
    const double t = n == 1 ? t0 : t0 + (t1 - t0) * k / (n - 1);
    add_bar(out, yc + r * std::cos(t), zc + r * std::sin(t), a, material);
  }
}

}  // namespace chord::sections
