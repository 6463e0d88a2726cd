#pragma once
/// \file section_geometry.hpp
/// Cross-section geometry: exact elastic properties and monitoring-point patterns (thesis
/// fig. 3.11) of the steel sections. Header-only, so unit tests compile it directly.
///
/// Local axes: y across the depth (2D bending, Iz = ∫y² dA), z across the width (Iy = ∫z² dA).
///
/// Monitoring patterns. Each point sits at the centroid of the area it represents (midpoint
/// rule), so the areas always sum to A exactly and ∫y² dA is under-estimated by the points'
/// own inertia, which vanishes as the density grows. The circular hollow section puts its
/// points on the ring radius r = √((Ro² + Ri²)/2), which makes Σ a·y² = Iz and Σ a·z² = Iy
/// exact. `count` is the number of points asked for; the pattern uses about that many:
///  - rectangular, 2D: `count` layers across the depth (count ≥ 2);
///    Σ a·y² = Iz (1 − 1/n²).
///  - rectangular, 3D: an ny × nz grid, ny = max(2, round(√(count·d/b))),
///    nz = max(2, round(count/ny)) (count ≥ 4); Σ a·y² = Iz (1 − 1/ny²), Σ a·z² = Iy (1 − 1/nz²).
///  - circular_hollow: `count` points equally spaced on the ring, the first at half a spacing
///    from local z (count ≥ 4); in 2D the points of equal y are merged into layers.
///  - i_section, 2D: layers of about equal thickness s = (hw + 2tf)/count: nf = max(1,
///    round(tf/s)) per flange, nw = max(1, count − 2nf) in the web (count ≥ 3).
///  - i_section, 3D (thin-walled): points on the flange and web mid-lines, spacing
///    s = (2bf + hw)/count: nf = max(2, round(bf/s)) across each flange, nw = max(1, count − 2nf)
///    along the web (count ≥ 5).

#include <algorithm>
#include <chord/section.hpp>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

namespace chord::sections {

/// Geometric properties of a cross-section about its centroidal principal axes.
struct SectionProperties {
  double A = 0.0;
  double Iy = 0.0;  ///< ∫ z² dA
  double Iz = 0.0;  ///< ∫ y² dA
  double J = 0.0;   ///< torsion constant
};

/// Saint-Venant torsion constant of a solid a × t rectangle (a ≥ t taken internally), from
/// Timoshenko & Goodier's series:
///   J = (a t³/3) [1 − (192/π⁵)(t/a) Σ_{n odd} tanh(nπa/(2t))/n⁵].
/// Written as Σ 1/n⁵ − Σ (1 − tanh)/n⁵ with Σ_{n odd} 1/n⁵ = (31/32) ζ(5); the second sum
/// decays like e^{−nπ}, so the result is exact to rounding.
inline double rectangle_torsion_constant(double b, double d) {
  const double a = std::max(b, d);
  const double t = std::min(b, d);
  constexpr double zeta5 = 1.0369277551433699263;
  constexpr double odd_inverse_fifth = 31.0 / 32.0 * zeta5;
  double tail = 0.0;
  for (int n = 1; n <= 41; n += 2) {
    const double x = n * std::numbers::pi * a / (2.0 * t);
    const double one_minus_tanh = 2.0 / (std::exp(2.0 * x) + 1.0);  // 1 − tanh x
    tail += one_minus_tanh / std::pow(static_cast<double>(n), 5);
  }
  const double series = odd_inverse_fifth - tail;
  const double pi5 = std::pow(std::numbers::pi, 5);
  return a * t * t * t / 3.0 * (1.0 - 192.0 / pi5 * (t / a) * series);
}

/// Solid rectangle: width b along local z, depth d along local y.
inline SectionProperties rectangle_properties(double b, double d) {
  return {b * d, d * b * b * b / 12.0, b * d * d * d / 12.0, rectangle_torsion_constant(b, d)};
}

/// Circular hollow section of outside diameter D and wall thickness t (t ≤ D/2); J = 2I.
inline SectionProperties circular_hollow_properties(double D, double t) {
  const double ro = D / 2.0;
  const double ri = ro - t;
  const double A = std::numbers::pi * (ro * ro - ri * ri);
  const double I = std::numbers::pi * (std::pow(ro, 4) - std::pow(ri, 4)) / 4.0;
  return {A, I, I, 2.0 * I};
}

/// Doubly symmetric I-section: flanges bf × tf, web of clear depth hw between the flanges and
/// thickness tw. Strong axis is local z (web along y). Thin-walled torsion constant
/// J = Σ b t³/3 = (2 bf tf³ + hw tw³)/3 (web taken over its clear depth).
inline SectionProperties i_section_properties(double bf, double tf, double hw, double tw) {
  const double h = hw + 2.0 * tf;
  SectionProperties p;
  p.A = 2.0 * bf * tf + hw * tw;
  p.Iz = (bf * h * h * h - (bf - tw) * hw * hw * hw) / 12.0;
  p.Iy = (2.0 * tf * bf * bf * bf + hw * tw * tw * tw) / 12.0;
  p.J = (2.0 * bf * tf * tf * tf + hw * tw * tw * tw) / 3.0;
  return p;
}

namespace detail {

inline void require_count(int count, int minimum, const std::string& what) {
  if (count < minimum)
    throw std::invalid_argument("a " + what + " needs at least " + std::to_string(minimum) +
                                " monitoring points, " + std::to_string(count) + " asked for");
}

inline void require_dimension(int dimension) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument("dimension must be 2 or 3, found " + std::to_string(dimension));
}

/// Midpoints of an ny × nz grid over the rectangle [y0, y1] × [z0, z1].
inline void add_grid(std::vector<MonitoringPoint>& out, double y0, double y1, int ny, double z0,
                     double z1, int nz) {
  const double hy = (y1 - y0) / ny;
  const double hz = (z1 - z0) / nz;
  for (int i = 0; i < ny; ++i)
    for (int j = 0; j < nz; ++j) out.push_back({y0 + (i + 0.5) * hy, z0 + (j + 0.5) * hz, hy * hz});
}

/// Layers across y only (2D): z = 0.
inline void add_layers(std::vector<MonitoringPoint>& out, double y0, double y1, int n,
                       double width) {
  const double h = (y1 - y0) / n;
  for (int i = 0; i < n; ++i) out.push_back({y0 + (i + 0.5) * h, 0.0, width * h});
}

inline int round_to_int(double x) { return static_cast<int>(std::lround(x)); }

}  // namespace detail

/// Monitoring points of a solid rectangle (width b along z, depth d along y).
inline std::vector<MonitoringPoint> rectangle_points(double b, double d, int dimension, int count) {
  detail::require_dimension(dimension);
  std::vector<MonitoringPoint> out;
  if (dimension == 2) {
    detail::require_count(count, 2, "rectangular section in 2D");
    detail::add_layers(out, -d / 2.0, d / 2.0, count, b);
  } else {
    detail::require_count(count, 4, "rectangular section in 3D");
    const int ny = std::max(2, detail::round_to_int(std::sqrt(count * d / b)));
    const int nz = std::max(2, detail::round_to_int(static_cast<double>(count) / ny));
    detail::add_grid(out, -d / 2.0, d / 2.0, ny, -b / 2.0, b / 2.0, nz);
  }
  return out;
}

/// Monitoring points of a circular hollow section (outside diameter D, thickness t).
inline std::vector<MonitoringPoint> circular_hollow_points(double D, double t, int dimension,
                                                           int count) {
  detail::require_dimension(dimension);
  detail::require_count(count, 4, "circular hollow section");
  const double ro = D / 2.0;
  const double ri = ro - t;
  const double r = std::sqrt((ro * ro + ri * ri) / 2.0);
  const double area = circular_hollow_properties(D, t).A / count;
  std::vector<MonitoringPoint> ring;
  for (int i = 0; i < count; ++i) {
    const double phi = (i + 0.5) * 2.0 * std::numbers::pi / count;
    ring.push_back({r * std::sin(phi), r * std::cos(phi), area});
  }
  if (dimension == 3) return ring;
  // 2D: merge points at the same height into one layer.
  std::sort(ring.begin(), ring.end(),
            [](const MonitoringPoint& p, const MonitoringPoint& q) { return p.y < q.y; });
  std::vector<MonitoringPoint> layers;
  for (const MonitoringPoint& p : ring) {
    if (!layers.empty() && std::abs(layers.back().y - p.y) <= 1e-12 * r)
      layers.back().area += p.area;
    else
      layers.push_back({p.y, 0.0, p.area});
  }
  return layers;
}

/// Monitoring points of a doubly symmetric I-section (see i_section_properties).
inline std::vector<MonitoringPoint> i_section_points(double bf, double tf, double hw, double tw,
                                                     int dimension, int count) {
  detail::require_dimension(dimension);
  std::vector<MonitoringPoint> out;
  const double top = hw / 2.0 + tf;
  if (dimension == 2) {
    detail::require_count(count, 3, "I-section in 2D");
    const double s = (hw + 2.0 * tf) / count;
    const int nf = std::max(1, detail::round_to_int(tf / s));
    const int nw = std::max(1, count - 2 * nf);
    detail::add_layers(out, -top, -hw / 2.0, nf, bf);
    detail::add_layers(out, -hw / 2.0, hw / 2.0, nw, tw);
    detail::add_layers(out, hw / 2.0, top, nf, bf);
  } else {
    detail::require_count(count, 5, "I-section in 3D");
    const double s = (2.0 * bf + hw) / count;
    const int nf = std::max(2, detail::round_to_int(bf / s));
    const int nw = std::max(1, count - 2 * nf);
    const double yf = (hw + tf) / 2.0;  // flange mid-line
    for (int j = 0; j < nf; ++j) {
      const double z = -bf / 2.0 + (j + 0.5) * bf / nf;
      out.push_back({-yf, z, bf * tf / nf});
    }
    const double h = hw / nw;
    for (int i = 0; i < nw; ++i) out.push_back({-hw / 2.0 + (i + 0.5) * h, 0.0, tw * h});
    for (int j = 0; j < nf; ++j) {
      const double z = -bf / 2.0 + (j + 0.5) * bf / nf;
      out.push_back({yf, z, bf * tf / nf});
    }
  }
  return out;
}

}  // namespace chord::sections
