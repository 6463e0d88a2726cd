#pragma once
/// \file rc_sections.hpp
/// Reinforced-concrete conveniences over the fibre section (fibre_section.hpp):
/// `rc_rectangular` and `rc_circular`, the common cases in a few lines of YAML.
///
/// `cover` is measured from the concrete face to the centre line of the longitudinal bars;
/// the confined core is the region inside that line (as the usual OpenSees practice of
/// bounding the core by the hoops), the cover concrete the rest. Bars are point fibres and do
/// not displace concrete (the concrete area is the gross area, as in OpenSees).
///
/// rc_rectangular (width b along local z, depth h along local y, c = cover):
///  - core: rectangle |y| ≤ h/2 − c, |z| ≤ b/2 − c, core_divisions [ny, nz];
///  - cover: top and bottom strips (full width, thickness c) with [cover_divisions, nz] cells,
///    side strips (between them) with [ny, cover_divisions] cells;
///  - bars: `top` (+y face) and `bottom` layers of `bars` bars from z = −(b/2 − c) to
///    +(b/2 − c) at y = ±(h/2 − c); `sides`: `bars` intermediate bars on each side face
///    z = ±(b/2 − c), equally spaced strictly between the top and bottom layers;
///  - J: the gross rectangle's Saint-Venant constant (section_geometry.hpp) unless given.
/// rc_circular (diameter D, c = cover): core disc of radius R = D/2 − c with core_divisions
/// [radial, circumferential], cover ring R to D/2 with [cover_divisions, circumferential]
/// cells, `bars` bars on the circle of radius R from local +y; J = π D⁴/32 unless given.

#include <chord/context.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <chord_sections/fibre_section.hpp>
#include <chord_sections/section_geometry.hpp>

namespace chord::sections {

namespace rc_detail {

/// A bar layer given as {bars, diameter | area}: count and area of one bar.
struct BarSet {
  int count = 0;
  double area = 0.0;
};

inline ParamSchema bar_set_schema() {
  ParamSchema s;
  s.required("bars", ParamType::integer, "number of bars")
      .range(0, 1000)
      .optional_no_default("diameter", ParamType::real, "bar diameter (area pi d^2/4)")
      .positive()
      .optional_no_default("area", ParamType::real, "area of one bar")
      .positive();
  return s;
}

/// The bar set of map parameter `key` (absent: none).
inline BarSet bar_set(const ParamSet& p, const std::string& key) {
  if (!p.has(key)) return {};
  const Value& v = p.value(key);
  if (!v.is_map()) p.fail(key, "give {bars: n, diameter: d} or {bars: n, area: a}");
  const ParamSet b = validate(bar_set_schema(), p.entity() + ", " + key, v);
  const long n = b.integer("bars");
  if (n == 0) return {};
  return {static_cast<int>(n), fibre_input::bar_area(b)};
}

inline void common_schema(ParamSchema& s, const std::string& core_default) {
  s.required("cover", ParamType::real,
             "distance from the concrete face to the centre line of the longitudinal bars (the "
             "confined core lies inside it)")
      .positive()
      .required("core_material", ParamType::material_ref,
                "concrete of the core (e.g. confined_concrete)")
      .optional_no_default("cover_material", ParamType::material_ref,
                           "concrete of the cover (e.g. unconfined concrete; default "
                           "core_material)")
      .required("steel", ParamType::material_ref, "material of the longitudinal bars")
      .optional("core_divisions", ParamType::integers, core_default,
                "fibres of the core (see the section's description)")
      .optional("cover_divisions", ParamType::integer, "2", "fibres across the cover thickness")
      .range(1, 1000)
      .optional_no_default("reference_material", ParamType::material_ref,
                           "material whose E and G the elastic resultants are weighted to "
                           "(default core_material)")
      .optional_no_default("J", ParamType::real, "torsion constant (default the gross section's)")
      .positive();
}

inline const std::string& cover_material(const ParamSet& p) {
  return p.has("cover_material") ? p.string("cover_material") : p.string("core_material");
}

}  // namespace rc_detail

inline ParamSchema rc_rectangular_schema() {
  ParamSchema s;
  s.required("width", ParamType::real, "width b, along local z")
      .positive()
      .required("depth", ParamType::real, "depth h, along local y (2D bending depth)")
      .positive();
  rc_detail::common_schema(s, "[20, 10]");
  s.optional_no_default("top", ParamType::any,
                        "bars at the +y face: {bars: n, diameter: d} or {bars: n, area: a}, "
                        "spread over the core width")
      .optional_no_default("bottom", ParamType::any, "bars at the -y face, as `top`")
      .optional_no_default("sides", ParamType::any,
                           "intermediate bars on each side face (z = +-(b/2 - cover)) between "
                           "top and bottom: {bars: n per side, diameter | area}");
  return s;
}

inline ParamSchema rc_circular_schema() {
  ParamSchema s;
  s.required("diameter", ParamType::real, "outside diameter D").positive();
  rc_detail::common_schema(s, "[8, 24]");
  s.required("bars", ParamType::any,
             "longitudinal bars on the circle of radius D/2 - cover, the first on local +y: "
             "{bars: n, diameter: d} or {bars: n, area: a}");
  return s;
}

inline std::unique_ptr<Section> make_rc_rectangular(const SectionContext& ctx, const ParamSet& p) {
  const double b = p.real("width"), h = p.real("depth"), c = p.real("cover");
  if (!(2.0 * c < b && 2.0 * c < h)) p.fail("cover", "must be less than half the width and depth");
  const std::array<int, 2> n = fibre_input::divisions(p, "core_divisions");
  const int nc = static_cast<int>(p.integer("cover_divisions"));
  FibreModel m;
  const int core = m.material_index(ctx, p.string("core_material"), p, "core_material");
  const int cover = m.material_index(ctx, rc_detail::cover_material(p), p, "cover_material");
  const int steel = m.material_index(ctx, p.string("steel"), p, "steel");
  const double yc = h / 2 - c, zc = b / 2 - c;
  auto rect = [&](double y0, double y1, double z0, double z1, int ny, int nz, int mat) {
    const std::size_t first = m.fibres.size();
    add_quadrilateral(m.fibres, {{{y0, z0}, {y1, z0}, {y1, z1}, {y0, z1}}}, ny, nz, mat);
    m.rectangles.push_back({{y0, y1, z0, z1}, first, m.fibres.size(), mat});
  };
  fibre_input::guarded(p, [&] {
    rect(-yc, yc, -zc, zc, n[0], n[1], core);
    rect(yc, h / 2, -b / 2, b / 2, nc, n[1], cover);    // top strip
    rect(-h / 2, -yc, -b / 2, b / 2, nc, n[1], cover);  // bottom strip
    rect(-yc, yc, -b / 2, -zc, n[0], nc, cover);        // side strips
    rect(-yc, yc, zc, b / 2, n[0], nc, cover);
  });
  const rc_detail::BarSet top = rc_detail::bar_set(p, "top"),
                          bottom = rc_detail::bar_set(p, "bottom");
  const rc_detail::BarSet sides = rc_detail::bar_set(p, "sides");
  if (top.count > 0) add_straight_layer(m.fibres, yc, -zc, yc, zc, top.count, top.area, steel);
  if (bottom.count > 0)
    add_straight_layer(m.fibres, -yc, -zc, -yc, zc, bottom.count, bottom.area, steel);
  for (int k = 1; k <= sides.count; ++k) {
    const double y = -yc + 2.0 * yc * k / (sides.count + 1);
    add_bar(m.fibres, y, -zc, sides.area, steel);
    add_bar(m.fibres, y, zc, sides.area, steel);
  }
  if (top.count + bottom.count + sides.count == 0)
    p.fail("", "no bars: give `top`, `bottom` or `sides` (use `fibre` for plain concrete)");
  finish_model(m, p);
  if (!p.has("reference_material")) m.reference = core;
  if (!m.J) m.J = rectangle_torsion_constant(b, h);
  return std::make_unique<FibreSection>(std::move(m));
}

inline std::unique_ptr<Section> make_rc_circular(const SectionContext& ctx, const ParamSet& p) {
  const double D = p.real("diameter"), c = p.real("cover");
  if (!(2.0 * c < D)) p.fail("cover", "must be less than the radius");
  const std::array<int, 2> n = fibre_input::divisions(p, "core_divisions");
  const int nc = static_cast<int>(p.integer("cover_divisions"));
  FibreModel m;
  const int core = m.material_index(ctx, p.string("core_material"), p, "core_material");
  const int cover = m.material_index(ctx, rc_detail::cover_material(p), p, "cover_material");
  const int steel = m.material_index(ctx, p.string("steel"), p, "steel");
  const double R = D / 2 - c, two_pi = 2.0 * std::numbers::pi;
  fibre_input::guarded(p, [&] {
    add_annular_sector(m.fibres, 0.0, 0.0, 0.0, R, 0.0, two_pi, n[0], n[1], core);
    add_annular_sector(m.fibres, 0.0, 0.0, R, D / 2, 0.0, two_pi, nc, n[1], cover);
  });
  const rc_detail::BarSet bars = rc_detail::bar_set(p, "bars");
  if (bars.count == 0) p.fail("bars", "give at least one bar");
  add_circular_layer(m.fibres, 0.0, 0.0, R, 0.0, two_pi * (1.0 - 1.0 / bars.count), bars.count,
                     bars.area, steel);
  finish_model(m, p);
  if (!p.has("reference_material")) m.reference = core;
  if (!m.J) m.J = std::numbers::pi * D * D * D * D / 32.0;
  return std::make_unique<FibreSection>(std::move(m));
}

}  // namespace chord::sections
