#pragma once
/// \file shape_geometry.hpp
/// Steel shapes made of rectangles: box (rectangular hollow), channel, tee and angle. Their
/// exact elastic properties, their outline (the rectangles, for fully plastic resultants) and
/// their monitoring points. Header-only, so unit tests compile it directly.
///
/// Local axes as section_geometry.hpp: y across the depth (the web of a channel or tee, 2D
/// bending, Iz = ∫y² dA), z across the width (Iy = ∫z² dA), both through the centroid. The
/// channel is symmetric about local z only, the tee about local y only, so their axes y, z are
/// principal. The angle is symmetric about neither: Iy and Iz are about the centroidal axes
/// parallel to its legs (the geometric axes), and its product of inertia Iyz = ∫yz dA ≠ 0.
///
/// Shapes, drawn before the shift to the centroid:
///  - box: width b (along z), depth d (along y); top and bottom walls of thickness tf
///    (`flange_thickness`), side walls of thickness tw (`web_thickness`) between them.
///    Bredt's thin-walled torsion constant J = 4 Am² / ∮ds/t, Am = (b − tw)(d − tf),
///    ∮ds/t = 2(b − tw)/tf + 2(d − tf)/tw.
///  - channel: web of clear depth hw and thickness tw along y at z ∈ [0, tw]; flanges bf × tf
///    (bf the overall width, including the web) at top and bottom, towards +z (the toes).
///    J = (2 bf tf³ + hw tw³)/3, as the I-section.
///  - tee: flange bf × tf on top (y from hw to hw + tf), stem of depth hw and thickness tw
///    below it (y from 0 to hw), centred on z = 0. J = (bf tf³ + hw tw³)/3.
///  - angle: leg of depth d along y at z ∈ [0, t], leg of width b along z at y ∈ [0, t]
///    (the corner square in the first), thickness t. J = (b + d − t) t³/3.
///
/// Monitoring points (midpoint rule, each point at the centroid of its area, areas summing
/// to A exactly):
///  - 2D: layers about count over the depth, thickness s = (overall depth)/count: each
///    rectangle gets max(1, round(h/s)) layers across its height h, of its width; layers at
///    the same height (the two walls of a box) are merged (count ≥ 2).
///  - 3D: a grid per rectangle with spacing s = Σ(longer side of each rectangle)/count,
///    max(1, round(h/s)) × max(1, round(w/s)) points: about `count` points on the walls'
///    mid-lines while s exceeds the wall thicknesses (the I-section's thin-walled pattern);
///    a finer `count` also puts several points across each wall, so the total then grows
///    faster than count (count ≥ 4).

#include <algorithm>
#include <chord/section.hpp>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <chord_sections/section_geometry.hpp>

namespace chord::sections {

/// A shape as rectangles about its centroid, with its exact properties.
struct ShapeGeometry {
  std::vector<SectionOutline::Rectangle> rectangles;  ///< about the centroid
  SectionProperties properties;                       ///< A, Iy, Iz (centroidal), J
  double Iyz = 0.0;                                   ///< ∫ y z dA (angle only ≠ 0)
  double centroid_y = 0.0, centroid_z = 0.0;          ///< of the drawing, before the shift
};

namespace detail {

/// Shifts drawn rectangles to their centroid and sums their exact A, Iy, Iz, Iyz.
inline ShapeGeometry centred(std::vector<SectionOutline::Rectangle> drawn, double J) {
  ShapeGeometry g;
  double A = 0.0, Sy = 0.0, Sz = 0.0;
  for (const auto& r : drawn) {
    const double a = (r.y1 - r.y0) * (r.z1 - r.z0);
    A += a;
    Sy += a * 0.5 * (r.y0 + r.y1);
    Sz += a * 0.5 * (r.z0 + r.z1);
  }
  g.centroid_y = Sy / A;
  g.centroid_z = Sz / A;
  for (auto r : drawn) {
    r.y0 -= g.centroid_y;
    r.y1 -= g.centroid_y;
    r.z0 -= g.centroid_z;
    r.z1 -= g.centroid_z;
    const double h = r.y1 - r.y0, w = r.z1 - r.z0, a = h * w;
    const double yc = 0.5 * (r.y0 + r.y1), zc = 0.5 * (r.z0 + r.z1);
    g.properties.Iz += w * h * h * h / 12.0 + a * yc * yc;
    g.properties.Iy += h * w * w * w / 12.0 + a * zc * zc;
    g.Iyz += a * yc * zc;
    g.rectangles.push_back(r);
  }
  g.properties.A = A;
  g.properties.J = J;
  return g;
}

}  // namespace detail

/// Rectangular hollow section (see the file comment). Requires 2tw < b and 2tf < d.
inline ShapeGeometry box_geometry(double b, double d, double tf, double tw) {
  const double Am = (b - tw) * (d - tf);
  const double J = 4.0 * Am * Am / (2.0 * (b - tw) / tf + 2.0 * (d - tf) / tw);
  return detail::centred({{d / 2 - tf, d / 2, -b / 2, b / 2},
                          {-d / 2, -d / 2 + tf, -b / 2, b / 2},
                          {-d / 2 + tf, d / 2 - tf, -b / 2, -b / 2 + tw},
                          {-d / 2 + tf, d / 2 - tf, b / 2 - tw, b / 2}},
                         J);
}

/// Channel: flanges bf × tf (bf overall), web hw × tw (clear depth). Requires tw < bf.
inline ShapeGeometry channel_geometry(double bf, double tf, double hw, double tw) {
  const double J = (2.0 * bf * tf * tf * tf + hw * tw * tw * tw) / 3.0;
  return detail::centred({{hw / 2, hw / 2 + tf, 0.0, bf},
                          {-hw / 2, hw / 2, 0.0, tw},
                          {-hw / 2 - tf, -hw / 2, 0.0, bf}},
                         J);
}

/// Tee: flange bf × tf on top of a stem hw × tw. Requires tw ≤ bf.
inline ShapeGeometry tee_geometry(double bf, double tf, double hw, double tw) {
  const double J = (bf * tf * tf * tf + hw * tw * tw * tw) / 3.0;
  return detail::centred({{hw, hw + tf, -bf / 2, bf / 2}, {0.0, hw, -tw / 2, tw / 2}}, J);
}

/// Angle: legs of depth d (along y) and width b (along z), thickness t < min(b, d).
inline ShapeGeometry angle_geometry(double d, double b, double t) {
  const double J = (b + d - t) * t * t * t / 3.0;
  return detail::centred({{0.0, d, 0.0, t}, {0.0, t, t, b}}, J);
}

/// Monitoring points of a shape of rectangles (see the file comment).
inline std::vector<MonitoringPoint> rectangles_points(
    const std::vector<SectionOutline::Rectangle>& rects, int dimension, int count,
    const std::string& what) {
  detail::require_dimension(dimension);
  std::vector<MonitoringPoint> out;
  if (dimension == 2) {
    detail::require_count(count, 2, what + " in 2D");
    double lo = rects.front().y0, hi = rects.front().y1;
    for (const auto& r : rects) lo = std::min(lo, r.y0), hi = std::max(hi, r.y1);
    const double s = (hi - lo) / count;
    std::vector<MonitoringPoint> layers;
    for (const auto& r : rects) {
      const int n = std::max(1, detail::round_to_int((r.y1 - r.y0) / s));
      detail::add_layers(layers, r.y0, r.y1, n, r.z1 - r.z0);
    }
    std::stable_sort(layers.begin(), layers.end(),
                     [](const MonitoringPoint& p, const MonitoringPoint& q) { return p.y < q.y; });
    for (const MonitoringPoint& p : layers) {
      if (!out.empty() && std::abs(out.back().y - p.y) <= 1e-12 * (hi - lo))
        out.back().area += p.area;
      else
        out.push_back({p.y, 0.0, p.area});
    }
  } else {
    detail::require_count(count, 4, what + " in 3D");
    double total = 0.0;
    for (const auto& r : rects) total += std::max(r.y1 - r.y0, r.z1 - r.z0);
    const double s = total / count;
    for (const auto& r : rects) {
      const int ny = std::max(1, detail::round_to_int((r.y1 - r.y0) / s));
      const int nz = std::max(1, detail::round_to_int((r.z1 - r.z0) / s));
      detail::add_grid(out, r.y0, r.y1, ny, r.z0, r.z1, nz);
    }
  }
  return out;
}

}  // namespace chord::sections
