/// The `cubic` element: the elasto-plastic cubic beam-column of thesis 3.3 (element types 1
/// and 31), 2D and 3D: cubic transverse shape, constant axial strain, two Gauss sections
/// with monitoring points (fig. 3.11) and one uniaxial material per point; elastic torsion.
/// The `quartic_spread` element (thesis 3.4.2, element type 2): an elastic quartic that
/// refines itself into `cubic` elements where yield appears (spread_element2d.hpp,
/// spread_element3d.hpp), 2D and 3D.

#include <algorithm>
#include <array>
#include <chord/context.hpp>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/beam_factory.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/section_shape.hpp>
#include <chord_cubic/cubic_plastic.hpp>
#include <chord_cubic/fibre_yield.hpp>
#include <chord_cubic/spread_element2d.hpp>
#include <chord_cubic/spread_element3d.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace {

using chord::cubic::CubicPlastic2d;
using chord::cubic::CubicPlastic3d;

/// The section's monitoring points for `count` (fails with the section's reason).
std::vector<chord::MonitoringPoint> points_of(const chord::Section& section,
                                              const chord::ParamSet& params, int dim) {
  const long count = params.integer("monitoring_points");
  if (count < 1 || count > 100000) params.fail("monitoring_points", "must be between 1 and 100000");
  try {
    return section.monitoring_points(dim, static_cast<int>(count));
  } catch (const chord::InputError& e) {  // too few points for the section's pattern
    params.fail("monitoring_points", "section '" + params.string("section") + "': " + e.detail());
  }
}

/// The materials of a section's monitoring points (several for fibre sections): `owned`
/// keeps the copies, `prototypes` indexes them by MonitoringPoint::material.
struct PointMaterials {
  std::vector<std::unique_ptr<chord::UniaxialMaterial>> owned;
  std::vector<const chord::UniaxialMaterial*> prototypes;
};

PointMaterials point_materials(const chord::Section& section, const chord::ParamSet& params,
                               const chord::UniaxialMaterial& material) {
  PointMaterials out;
  const int n = section.material_count();
  if (n <= 1) {
    out.prototypes.push_back(&material);
    return out;
  }
  for (int k = 0; k < n; ++k) {
    out.owned.push_back(section.point_material(k));
    if (!out.owned.back() || !(out.owned.back()->young_modulus() > 0.0))
      params.fail("section", "section '" + params.string("section") + "': material " +
                                 std::to_string(k) + " is missing or has E <= 0");
    out.prototypes.push_back(out.owned.back().get());
  }
  return out;
}

std::unique_ptr<chord::Element> make_cubic(const chord::ElementContext& ctx,
                                           const chord::ParamSet& params) {
  const int dim = ctx.dimension();
  if (dim != 2 && dim != 3) params.fail("", "the cubic element needs dimension 2 or 3");
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) params.fail("", "a cubic element needs exactly 2 nodes");

  const std::string& name = params.string("section");
  const chord::Section& section = ctx.section(name);
  const std::unique_ptr<chord::UniaxialMaterial> material = section.material();
  const std::vector<chord::MonitoringPoint> points = points_of(section, params, dim);
  if (!material || points.empty())
    params.fail("section", "section '" + name +
                               "' has no geometry or no material: the cubic element integrates "
                               "a material over monitoring points, so it needs a rectangular, "
                               "circular_hollow or i_section section (use cubic_elastic for "
                               "sections given by resultants)");
  if (!(material->young_modulus() > 0.0))
    params.fail("section", "section '" + name + "' has a material with E <= 0");
  const PointMaterials materials = point_materials(section, params, *material);

  if (dim == 2) {
    chord::beam::reject_orientation_in_2d(params, "cubic");
    const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
    return std::make_unique<chord::beam::BeamElement2d<CubicPlastic2d>>(
        nodes, chord, CubicPlastic2d(points, materials.prototypes, chord.length()));
  }

  const chord::ElasticResultants r = section.elastic();
  const double GJ = r.G * r.J;
  if (!(GJ > 0.0) || !std::isfinite(GJ)) {
    std::ostringstream os;
    os << "section '" << name << "' gives G*J = " << GJ
       << "; a 3D cubic element needs it > 0 (elastic torsion, thesis eq. 3.43)";
    params.fail("section", os.str());
  }
  const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
  return std::make_unique<chord::beam::BeamElement3d<CubicPlastic3d>>(
      nodes, chord, CubicPlastic3d(points, materials.prototypes, chord.initial_length(), GJ));
}

/// Largest distance of the section's outline from the centroid along local y (2D).
double extreme_fibre(const chord::SectionOutline& outline) {
  double c = 0.0;
  for (const auto& r : outline.rectangles) c = std::max({c, std::abs(r.y0), std::abs(r.y1)});
  for (const auto& a : outline.annuli) c = std::max(c, a.outer_radius);
  return c;
}

/// The section's material and its first-yield stress for a spread section (2D or 3D);
/// `has_geometry`: the section has monitoring points and an outline to check yield on.
template <class SpreadSectionData>
void set_spread_material(SpreadSectionData& s, const chord::Section& section,
                         const chord::ParamSet& params, bool has_geometry) {
  const std::string& name = params.string("section");
  std::unique_ptr<chord::UniaxialMaterial> material = section.material();
  if (!material || !has_geometry)
    params.fail("section", "section '" + name +
                               "' has no geometry or no material: quartic_spread checks yield at "
                               "the extreme fibres and inserts cubic elements, so it needs a "
                               "rectangular, circular_hollow or i_section section");
  if (section.material_count() > 1) {  // fibre sections: per-fibre first yield
    for (int k = 0; k < section.material_count(); ++k) {
      std::shared_ptr<const chord::UniaxialMaterial> m = section.point_material(k);
      if (!m || !(m->young_modulus() > 0.0))
        params.fail("section", "section '" + name + "': material " + std::to_string(k) +
                                   " is missing or has E <= 0");
      s.point_materials.push_back(std::move(m));
    }
    const chord::ElasticResultants r = section.elastic();
    s.fibre_check.EA = r.E * r.A;
    s.fibre_check.EIz = r.E * r.Iz;
    s.fibre_check.EIy = r.E * r.Iy;
    std::vector<std::array<double, 2>> limits;
    for (const auto& m : s.point_materials)
      limits.push_back(chord::cubic::first_yield_stresses(*m));
    bool any = false;
    for (const chord::MonitoringPoint& p : s.points) {
      const auto k = static_cast<std::size_t>(p.material);
      const auto& lim = limits.at(k);
      any = any || std::isfinite(lim[0]) || std::isfinite(lim[1]);
      s.fibre_check.fibres.push_back(
          {p.y, p.z, s.point_materials[k]->young_modulus(), lim[0], lim[1]});
    }
    if (!any)
      params.fail("section", "no material of section '" + name +
                                 "' departs from its linear law (elastic?): quartic_spread "
                                 "would never refine; use quartic");
    s.yield_stress = chord::yield_stress_of(*material);
    s.material = std::move(material);
    return;
  }
  s.yield_stress = chord::yield_stress_of(*material);
  if (!(s.yield_stress > 0.0))
    params.fail("section", "the material of section '" + name +
                               "' has no yield stress (elastic?): quartic_spread would never "
                               "refine; use quartic");
  s.material = std::move(material);
}

/// The section data the spread elements of one section share (ctx.shared).
std::shared_ptr<const chord::cubic::SpreadSection> spread_section(const chord::ElementContext& ctx,
                                                                  const chord::ParamSet& params) {
  const std::string& name = params.string("section");
  const chord::Section& section = ctx.section(name);
  auto s = std::make_shared<chord::cubic::SpreadSection>();
  s->elastic = chord::beam::section_2d(ctx, params, "quartic_spread");
  const chord::ElasticResultants r = section.elastic();
  s->area = r.A;
  s->inertia = r.Iz;
  s->extreme_fibre = extreme_fibre(chord::outline_of(section));
  s->points = points_of(section, params, 2);
  set_spread_material(
      *s, section, params,
      !s->points.empty() && (s->extreme_fibre > 0.0 || section.material_count() > 1));
  return s;
}

/// The 3D counterpart: the section's outline, Iy, Iz and the 3D monitoring points.
std::shared_ptr<const chord::cubic::SpreadSection3d> spread_section_3d(
    const chord::ElementContext& ctx, const chord::ParamSet& params) {
  const std::string& name = params.string("section");
  const chord::Section& section = ctx.section(name);
  auto s = std::make_shared<chord::cubic::SpreadSection3d>();
  s->elastic = chord::beam::section_3d(ctx, params, "quartic_spread");
  const chord::ElasticResultants r = section.elastic();
  s->area = r.A;
  s->inertia_y = r.Iy;
  s->inertia_z = r.Iz;
  s->outline = chord::outline_of(section);
  s->points = points_of(section, params, 3);
  set_spread_material(*s, section, params,
                      !s->points.empty() && (!s->outline.empty() || section.material_count() > 1));
  return s;
}

/// What a spread section depends on besides the model: the section and the points per
/// Gauss section. Built by the first element that asks (its errors are that element's).
std::string shared_section_key(const char* dim, const chord::ParamSet& params) {
  return std::string("quartic_spread/section") + dim + "/" +
         std::to_string(params.integer("monitoring_points")) + "/" + params.string("section");
}

/// The subdivision pattern of a member and the smallest cell toward a yield front, as a
/// fraction of the member's length (0: no splitting; spread_pattern.hpp).
struct SpreadPattern {
  std::vector<chord::cubic::PotentialCubic> cells;
  double front_fraction = 0.0;
};

SpreadPattern spread_pattern(const chord::ParamSet& params) {
  const std::vector<double> ratios = params.reals("subdivision_pattern");
  if (ratios.empty() || ratios.size() > 1000)
    params.fail("subdivision_pattern", "give between 1 and 1000 length ratios");
  for (double v : ratios)
    if (!(v > 0.0) || !std::isfinite(v))
      params.fail("subdivision_pattern", "the length ratios must be > 0");
  SpreadPattern out{chord::cubic::potential_cubics(ratios), 0.0};
  if (params.has("yield_front_cell") && !params.boolean("split_yield_front"))
    params.fail("yield_front_cell",
                "is the smallest cell of split_yield_front: give split_yield_front: true too");
  if (params.boolean("split_yield_front")) {
    double total = 0.0;
    for (double v : ratios) total += v;
    const double cell = params.has("yield_front_cell")
                            ? params.real("yield_front_cell")
                            : *std::min_element(ratios.begin(), ratios.end());
    out.front_fraction = cell / total;
  }
  return out;
}

std::unique_ptr<chord::Element> make_spread_3d(const chord::ElementContext& ctx,
                                               const chord::ParamSet& params) {
  const SpreadPattern pattern = spread_pattern(params);
  const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
  const double L = chord.initial_length();
  const auto imperfection = chord::beam::quartic_imperfection_3d(params, L);
  const auto section = std::static_pointer_cast<const chord::cubic::SpreadSection3d>(
      ctx.shared(shared_section_key("3d", params),
                 [&] { return std::shared_ptr<const void>(spread_section_3d(ctx, params)); }));
  return std::make_unique<chord::cubic::SpreadElement3d>(
      ctx.nodes(), chord, chord::beam::Quartic3d(section->elastic, L, imperfection),
      ctx.coordinates(ctx.nodes()[0]), chord::beam::orientation_3d(ctx, params), section,
      pattern.cells, params.boolean("subdivide"), chord::beam::geometric_refinement_3d(params, L),
      pattern.front_fraction * L);
}

std::unique_ptr<chord::Element> make_spread(const chord::ElementContext& ctx,
                                            const chord::ParamSet& params) {
  if (ctx.dimension() != 2 && ctx.dimension() != 3)
    params.fail("", "the quartic_spread element needs dimension 2 or 3");
  if (ctx.nodes().size() != 2) params.fail("", "a quartic_spread element needs exactly 2 nodes");
  if (ctx.dimension() == 3) return make_spread_3d(ctx, params);
  chord::beam::reject_orientation_in_2d(params, "quartic_spread");
  const SpreadPattern pattern = spread_pattern(params);
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  const auto imperfection = chord::beam::quartic_imperfection_2d(params, chord.length());
  const auto section = std::static_pointer_cast<const chord::cubic::SpreadSection>(
      ctx.shared(shared_section_key("2d", params),
                 [&] { return std::shared_ptr<const void>(spread_section(ctx, params)); }));
  const Eigen::Vector3d x1 = ctx.coordinates(ctx.nodes()[0]);
  return std::make_unique<chord::cubic::SpreadElement2d>(
      ctx.nodes(), chord, chord::beam::Quartic2d(section->elastic, chord.length(), imperfection),
      Eigen::Vector2d(x1.x(), x1.y()), section, pattern.cells, params.boolean("subdivide"),
      chord::beam::geometric_refinement(params, chord.length()),
      pattern.front_fraction * chord.length());
}

chord::ParamSchema spread_schema() {
  chord::ParamSchema schema;
  schema.required("section", chord::ParamType::section_ref,
                  "cross-section with geometry (rectangular, circular_hollow, i_section, the "
                  "steel shapes, fibre or RC sections): elastic E, A, I for the quartic; "
                  "extreme fibre and the material's yield stress for the yield check (fibre "
                  "sections of several materials: each fibre's first yield, docs/sections.md); "
                  "monitoring points and materials for the cubic elements inserted");
  schema
      .optional("monitoring_points", chord::ParamType::integer, "20",
                "monitoring-point density per Gauss section of the cubic elements inserted, as "
                "for `cubic` (2D and 3D patterns)")
      .positive();
  schema.optional("subdivision_pattern", chord::ParamType::reals, "[1, 2, 3, 2, 1, 1, 2, 3, 2, 1]",
                  "length ratios of the potential cubic elements along the member, from end 1 "
                  "(thesis fig. 3.14); yield is checked at their Gauss sections. The default (the "
                  "diagonals' pattern of Appendix B.5.2.1) is fine at both ends and at "
                  "mid-length, where frame members yield first (end moments, buckling, mid-span "
                  "loads)");
  schema.optional("split_yield_front", chord::ParamType::boolean, "false",
                  "split a potential cubic that holds the front of a plastic zone (one of its "
                  "Gauss sections yields, the other not) into halves, recursively down to "
                  "`yield_front_cell`, before inserting cubic elements: the halves that yield "
                  "become cubic elements, the others stay potential cubics checked as the zone "
                  "spreads (beyond thesis 3.4.2, which converts the whole cell; docs/"
                  "verification.md \"Splitting toward the yield front\"). false: the thesis's "
                  "conversion");
  schema
      .optional_no_default("yield_front_cell", chord::ParamType::real,
                           "smallest cell of split_yield_front, in the length-ratio units of "
                           "subdivision_pattern (default: the pattern's smallest ratio)")
      .positive();
  schema.optional("subdivide", chord::ParamType::boolean, "true",
                  "automatic mesh refinement (thesis 3.4.2); false: an elastic quartic throughout");
  schema.optional_no_default("imperfection", chord::ParamType::any,
                             "initial transverse offsets from the chord, as for `quartic`: 2D "
                             "[v at 0.25L, 0.5L, 0.75L]; 3D {y: [..3..], z: [..3..]}");
  chord::beam::add_orientation_params(schema);
  chord::beam::add_geometric_refinement_param(schema);
  return schema;
}

chord::ParamSchema cubic_schema() {
  chord::ParamSchema schema;
  schema.required("section", chord::ParamType::section_ref,
                  "cross-section with geometry (rectangular, circular_hollow, i_section, box, "
                  "channel, tee, angle, fibre, rc_rectangular, rc_circular): its monitoring "
                  "points and their materials (one material copy per point and Gauss section; "
                  "a fibre section's points are its fibres, each with its own material); in 3D "
                  "its elastic G*J gives the (elastic) torsion");
  schema
      .optional("monitoring_points", chord::ParamType::integer, "20",
                "monitoring-point density per Gauss section (thesis fig. 3.11), as the section "
                "interprets it: rectangular 2D = layers across the depth (>= 2; sum a*y^2 = "
                "I(1 - 1/n^2), even n integrates the plastic moment exactly), 3D = an ny x nz "
                "grid of about that many points (>= 4); circular_hollow = points on the ring "
                "(>= 4; I exact), merged into layers in 2D; i_section 2D = layers of about equal "
                "thickness over the depth, flanges and web (>= 3), 3D = points on the flange "
                "and web mid-lines (>= 5); box, channel, tee, angle: layers (2D) or points on "
                "the walls (3D); fibre sections: ignored (the fibres)")
      .range(1, 10000);
  chord::beam::add_orientation_params(schema);
  return schema;
}

void register_cubic(chord::Registry& registry) {
  registry.add_element("cubic",
                       "elasto-plastic cubic beam-column (thesis 3.3; types 1, 31): cubic "
                       "transverse shape, constant axial strain, two Gauss sections with "
                       "monitoring points and a uniaxial material per point, elastic torsion; "
                       "2D and 3D (3D default orientation as elastic_beam)",
                       chord::ElementShape{2}, cubic_schema(), make_cubic);
  registry.add_element(
      "quartic_spread",
      "elastic quartic with distributed plasticity (thesis 3.4.2; type 2): one "
      "per member; where yield appears at the extreme fibres (eq. 3.49) it is "
      "replaced by cubic elements over the yielded zones of its subdivision "
      "pattern and quartic_spread elements between; 2D and 3D (3D: biaxial bending on "
      "the section's outline; default orientation as elastic_beam)",
      chord::ElementShape{2}, spread_schema(), make_spread);
}

}  // namespace

CHORD_PLUGIN(register_cubic)
