// Unit tests of the generic fibre section and the reinforced-concrete conveniences
// (plugins/sections/fibre_geometry.hpp, fibre_section.hpp, rc_sections.hpp): exact elastic
// resultants of patches and layers, E-weighting, monitoring points with their own materials,
// the strength-weighted outline and its plastic resultants, the per-fibre first-yield check of
// quartic_spread (plugins/cubic/fibre_yield.hpp), the cubic element's Gauss section with one
// material per fibre, and the input errors.

#include <gtest/gtest.h>

#include <chord_beam/section_shape.hpp>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord_beam/interaction_surface.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <chord_cubic/cubic_plastic.hpp>
#include <chord_cubic/fibre_yield.hpp>
#include "flow_yaml.hpp"
#include <chord_materials/bilinear_material.hpp>
#include <chord_materials/elastic_material.hpp>
#include <chord_sections/fibre_section.hpp>
#include <chord_sections/rc_sections.hpp>
#include <chord_sections/steel_shapes.hpp>

namespace {

using namespace chord::sections;
constexpr double pi = std::numbers::pi;
constexpr double kEc = 30000.0, kEs = 200000.0, kFy = 355.0, kFy2 = 460.0;

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::abs(expected))
      << what << ": " << actual << " vs " << expected;
}

/// conc: elastic E 30000 (no yield stress); steel: bilinear 200000, fy 355; hsteel: fy 460;
/// soft: elastic E 10000.
class Context : public chord::SectionContext {
 public:
  std::unique_ptr<chord::UniaxialMaterial> material(const std::string& name) const override {
    using namespace chord::materials;
    if (name == "conc") return std::make_unique<ElasticMaterial>(kEc, 12500.0);
    if (name == "soft") return std::make_unique<ElasticMaterial>(10000.0, 4000.0);
    if (name == "steel") return std::make_unique<BilinearMaterial>(kEs, kFy, 0.01, 77000.0);
    if (name == "hsteel") return std::make_unique<BilinearMaterial>(kEs, kFy2, 0.01, 77000.0);
    return nullptr;
  }
};

template <class Schema, class Factory>
std::unique_ptr<chord::Section> build(Schema schema, Factory factory, const std::string& yaml) {
  const chord::Value v = sections_test::flow_yaml(yaml);
  return factory(Context{}, chord::validate(schema(), "section 's'", v));
}

std::unique_ptr<chord::Section> fibre(const std::string& yaml) {
  return build(fibre_schema, make_fibre_section, yaml);
}

std::string error_of(const std::string& yaml) {
  try {
    fibre(yaml);
  } catch (const chord::InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// ------------------------------------------------------------------- patches and layers

// A rectangle patch's resultants are exact integrals whatever the divisions (1e-10).
TEST(FibreSection, RectanglePatchResultantsExactForAnyDivisions) {
  for (const std::string div : {"[1, 1]", "[7, 3]", "[40, 20]"}) {
    const auto s = fibre(
        "{patches: [{type: rectangle, material: conc, y: [-250, 350], z: [-150, "
        "150], divisions: " +
        div + "}]}");
    const auto r = s->elastic();
    expect_rel(r.A, 600 * 300, 1e-10, "A");
    expect_rel(r.Iz, 300.0 * 600 * 600 * 600 / 12, 1e-10, "Iz = b d^3/12");
    expect_rel(r.Iy, 600.0 * 300 * 300 * 300 / 12, 1e-10, "Iy");
    EXPECT_EQ(r.E, kEc);
    const auto* f = dynamic_cast<const FibreSection*>(s.get());
    ASSERT_NE(f, nullptr);
    expect_rel(f->centroid_y(), 50.0, 1e-12, "centroid");
    EXPECT_NEAR(f->product_of_inertia(), 0.0, 1e-6);
  }
}

// A general quadrilateral (a trapezoid, corners clockwise) against its closed form: parallel
// sides along z of widths a (y = 0) and b (y = h): A = (a + b) h/2, centroid
// ȳ = h (a + 2b)/(3(a + b)), Iz = h³ (a² + 4ab + b²)/(36 (a + b)).
TEST(FibreSection, TrapezoidPatchExact) {
  const double a = 300, b = 150, h = 400;
  const auto s = fibre(
      "{patches: [{type: quadrilateral, material: conc, corners: [[0, -150], [400, -75], [400, "
      "75], [0, 150]], divisions: [9, 4]}]}");
  const auto r = s->elastic();
  expect_rel(r.A, (a + b) * h / 2, 1e-10, "A");
  expect_rel(r.Iz, h * h * h * (a * a + 4 * a * b + b * b) / (36 * (a + b)), 1e-10, "Iz");
  expect_rel(dynamic_cast<const FibreSection&>(*s).centroid_y(), h * (a + 2 * b) / (3 * (a + b)),
             1e-12, "centroid");
}

// A full disc and a half ring: A = πR², I = πR⁴/4; half ring 0° to 180° (z ≥ 0):
// z̄ = 4(R³ − r³)/(3π(R² − r²)), Iz = π(R⁴ − r⁴)/8, Iy = π(R⁴ − r⁴)/8 − A z̄².
TEST(FibreSection, CircularPatchesExact) {
  const double R = 300, r = 200;
  const auto disc =
      fibre("{patches: [{type: circular, material: conc, radii: [0, 300], divisions: [6, 16]}]}");
  expect_rel(disc->elastic().A, pi * R * R, 1e-10, "disc A");
  expect_rel(disc->elastic().Iz, pi * std::pow(R, 4) / 4, 1e-10, "disc Iz");
  expect_rel(disc->elastic().Iy, pi * std::pow(R, 4) / 4, 1e-10, "disc Iy");
  expect_rel(disc->elastic().J, pi * std::pow(R, 4) / 2, 1e-10, "disc J = polar");
  const auto half = fibre(
      "{patches: [{type: circular, material: conc, centre: [0, 0], radii: [200, 300], angles: "
      "[0, 180], divisions: [3, 10]}]}");
  const double A = pi * (R * R - r * r) / 2,
               zb = 4 * (R * R * R - r * r * r) / (3 * pi * (R * R - r * r));
  expect_rel(half->elastic().A, A, 1e-10, "half ring A");
  expect_rel(dynamic_cast<const FibreSection&>(*half).centroid_z(), zb, 1e-10, "z centroid");
  expect_rel(half->elastic().Iz, pi * (std::pow(R, 4) - std::pow(r, 4)) / 8, 1e-10, "Iz");
  expect_rel(half->elastic().Iy, pi * (std::pow(R, 4) - std::pow(r, 4)) / 8 - A * zb * zb, 1e-10,
             "Iy");
}

// Layers and single fibres: bars are points; E-weighted to the reference material.
TEST(FibreSection, LayersAndFibresAreEWeighted) {
  const auto s = fibre(
      "{reference_material: conc, layers: [{type: straight, material: steel, start: [200, -100], "
      "end: [200, 100], bars: 3, diameter: 20}, {type: circular, material: steel, centre: [0, 0], "
      "radius: 100, bars: 4, area: 300}], fibres: [{material: conc, y: -200, z: 0, area: 1000}]}");
  const double n = kEs / kEc, ab = pi * 100.0;  // bar of 20 mm
  const double A = n * (3 * ab + 4 * 300) + 1000;
  const double yb = (n * 3 * ab * 200 - 1000 * 200) / A;
  // circular layer from +y: bars at y = ±100 (two) and y = 0 (two).
  const double Syy = n * (3 * ab * 200 * 200 + 2 * 300 * 100 * 100) + 1000 * 200 * 200;
  const double Szz = n * (2 * ab * 100 * 100 + 2 * 300 * 100 * 100);
  const auto r = s->elastic();
  EXPECT_EQ(r.E, kEc);
  EXPECT_EQ(r.G, 12500.0);
  expect_rel(r.A, A, 1e-12, "A");
  expect_rel(r.Iz, Syy - A * yb * yb, 1e-10, "Iz");
  expect_rel(r.Iy, Szz, 1e-10, "Iy");
  EXPECT_EQ(s->material_count(), 2);
  EXPECT_EQ(s->material()->young_modulus(), kEc);
}

// Monitoring points are the fibres about the E-weighted centroid, each with its material;
// in 2D fibres of one material at one height are merged.
TEST(FibreSection, MonitoringPointsCarryTheirMaterials) {
  const auto s = build(rc_rectangular_schema, make_rc_rectangular,
                       "{width: 300, depth: 500, cover: 40, core_material: conc, cover_material: "
                       "soft, steel: steel, top: {bars: 3, diameter: 20}, bottom: {bars: 3, "
                       "diameter: 20}, core_divisions: [10, 4]}");
  ASSERT_EQ(s->material_count(), 3);
  EXPECT_EQ(s->point_material(0)->young_modulus(), kEc);
  EXPECT_EQ(s->point_material(1)->young_modulus(), 10000.0);
  EXPECT_EQ(s->point_material(2)->young_modulus(), kEs);
  for (const int dim : {2, 3}) {
    const auto pts = s->monitoring_points(dim, 20);
    double EA = 0, ES = 0, EI = 0;
    int bars = 0;
    for (const auto& p : pts) {
      const double E = s->point_material(p.material)->young_modulus();
      EA += E * p.area;
      ES += E * p.area * p.y;
      EI += E * p.area * p.y * p.y;
      bars += p.material == 2;
    }
    const auto r = s->elastic();
    expect_rel(EA, r.E * r.A, 1e-12, "EA");
    EXPECT_NEAR(ES, 0.0, 1e-9 * EA * 500);
    EXPECT_LT(EI, r.E * r.Iz);  // midpoint rule: the cells' own inertia is missing
    EXPECT_GT(EI, 0.98 * r.E * r.Iz);
    EXPECT_EQ(bars, dim == 2 ? 2 : 6);  // 2D: each layer of 3 bars merged
  }
}

// ----------------------------------------------------------------- reinforced concrete

// rc_rectangular: gross concrete plus the bars transformed (n = Es/Ec), unsymmetric bars
// shift the centroid; exact to 1e-10 against the transformed-section formulas.
TEST(RcSections, RectangularTransformedSectionExact) {
  const double b = 300, h = 500, c = 40, n = kEs / kEc;
  const double at = pi * 25 * 25 / 4, ab = 314.0, as = pi * 16 * 16 / 4;
  const auto s = build(rc_rectangular_schema, make_rc_rectangular,
                       "{width: 300, depth: 500, cover: 40, core_material: conc, steel: steel, "
                       "top: {bars: 4, diameter: 25}, bottom: {bars: 2, area: 314}, sides: {bars: "
                       "2, diameter: 16}}");
  const double yc = h / 2 - c;
  const double A = b * h + n * (4 * at + 2 * ab + 4 * as);
  const double yb = n * (4 * at - 2 * ab) * yc / A;
  const double ys = -yc + 2 * yc / 3;  // side bars at ±(yc/3)
  const double Syy = b * h * h * h / 12 + n * ((4 * at + 2 * ab) * yc * yc + 4 * as * ys * ys);
  const double zc = b / 2 - c;
  const double Szz = h * b * b * b / 12 + n * ((4 * at * (zc * zc + zc * zc / 9) / 2) +
                                               2 * ab * zc * zc + 4 * as * zc * zc);
  const auto r = s->elastic();
  expect_rel(r.A, A, 1e-10, "A");
  expect_rel(dynamic_cast<const FibreSection&>(*s).centroid_y(), yb, 1e-10, "centroid");
  expect_rel(r.Iz, Syy - A * yb * yb, 1e-10, "Iz");
  expect_rel(r.Iy, Szz, 1e-10, "Iy");
  expect_rel(r.J, rectangle_torsion_constant(b, h), 1e-12, "J of the gross rectangle");
  EXPECT_TRUE(chord::outline_of(*s).empty());  // concrete has no yield stress
}

// rc_circular: A = πD²/4 + n·N·Ab, Iz = Iy = πD⁴/64 + n·Ab·N R²/2 (N ≥ 3 bars equally
// spaced), J = πD⁴/32.
TEST(RcSections, CircularTransformedSectionExact) {
  const double D = 600, c = 50, R = D / 2 - c, n = kEs / kEc, ab = pi * 25 * 25 / 4;
  const auto s = build(rc_circular_schema, make_rc_circular,
                       "{diameter: 600, cover: 50, core_material: conc, steel: steel, bars: "
                       "{bars: 10, diameter: 25}}");
  const auto r = s->elastic();
  expect_rel(r.A, pi * D * D / 4 + n * 10 * ab, 1e-10, "A");
  expect_rel(r.Iz, pi * std::pow(D, 4) / 64 + n * ab * 10 * R * R / 2, 1e-10, "Iz");
  expect_rel(r.Iy, pi * std::pow(D, 4) / 64 + n * ab * 10 * R * R / 2, 1e-10, "Iy");
  expect_rel(r.J, pi * std::pow(D, 4) / 32, 1e-12, "J");
}

// ------------------------------------------------------------------- plastic outline

// A welded steel I of two grades as a fibre section: web plate fy 355 (the reference, one
// exact rectangle), flanges fy 460 (strength-weighted fibre squares). Symmetric, so the
// neutral axis never cuts a square at F = 0: Mp = 460·2 bf tf (hw + tf)/2 + 355·tw hw²/4
// and Fp = 460·2 bf tf + 355·tw hw, exact (1e-9).
TEST(FibreSection, OutlineGivesThePlasticMomentOfMixedGrades) {
  const double bf = 200, tf = 16, hw = 368, tw = 10;
  const auto s = fibre(
      "{reference_material: steel, patches: [{type: rectangle, material: steel, y: [-184, 184], "
      "z: [-5, 5], divisions: [46, 1]}, {type: rectangle, material: hsteel, y: [184, 200], z: "
      "[-100, 100], divisions: [4, 20]}, {type: rectangle, material: hsteel, y: [-200, -184], z: "
      "[-100, 100], divisions: [4, 20]}]}");
  const auto outline = chord::outline_of(*s);
  ASSERT_FALSE(outline.empty());
  const chord::beam::PlasticSectionShape shape{outline};
  expect_rel(chord::beam::plastic::area(shape) * kFy, kFy2 * 2 * bf * tf + kFy * tw * hw, 1e-12,
             "Fp");
  expect_rel(chord::beam::plastic::plastic_moment_z(shape, kFy),
             kFy2 * 2 * bf * tf * (hw + tf) / 2 + kFy * tw * hw * hw / 4, 1e-9, "Mp");
  // And a section with an elastic material has no plastic outline (quartic_hinge refuses it).
  EXPECT_TRUE(chord::outline_of(*fibre("{patches: [{type: rectangle, material: conc, y: [0, 1], "
                                       "z: [0, 1], divisions: [1, 1]}]}"))
                  .empty());
}

// The fitted interaction surface of a tee (unbalanced about z): exact Mp and Fp, and f1
// between the two exact branches M(F > 0), M(F < 0), within half their spread plus 2 %.
TEST(FibreSection, TeeInteractionSurfaceBetweenTheTwoBranches) {
  const auto g = tee_geometry(200, 15, 185, 10);
  const chord::beam::PlasticSectionShape shape{chord::SectionOutline{g.rectangles, {}}};
  const auto is = chord::beam::InteractionSurface::fit(shape, kFy);
  const double A = 200 * 15 + 185 * 10.0, a = A / 400;
  expect_rel(is.plastic_moment_z(),
             kFy * (200 * a * a / 2 + 200 * (15 - a) * (15 - a) / 2 + 10 * 185 * (15 - a + 92.5)),
             1e-9, "Mpz");
  expect_rel(is.squash_load(), kFy * A, 1e-12, "Fp");
  expect_rel(is.f1(0.0), is.plastic_moment_z(), 1e-12, "f1(0)");
  // Exact branches by sweeping the neutral axis.
  using chord::beam::plastic::stress_block;
  double worst = 0, spread = 0;
  for (double p = 0.05; p < 0.96; p += 0.05) {
    double m[2];
    for (int side = 0; side < 2; ++side) {
      const double F = (side == 0 ? 1 : -1) * p * is.squash_load();
      double lo = -400, hi = 400;
      for (int k = 0; k < 200; ++k) {
        const double mid = 0.5 * (lo + hi);
        (stress_block(shape, kFy, 0.0, mid).F > F ? lo : hi) = mid;
      }
      m[side] = std::abs(stress_block(shape, kFy, 0.0, 0.5 * (lo + hi)).Mz);
    }
    const double f = is.f1(p * is.squash_load());
    worst = std::max({worst, std::abs(f - m[0]), std::abs(f - m[1])});
    spread = std::max(spread, std::abs(m[0] - m[1]));
  }
  std::printf("tee f1: largest deviation from a branch %.4f Mp, branch spread %.4f Mp\n",
              worst / is.plastic_moment_z(), spread / is.plastic_moment_z());
  EXPECT_LE(worst, 0.5 * spread + 0.02 * is.plastic_moment_z());
}

// ------------------------------------------------------------------- first yield

// First-yield stresses of the spread element's per-fibre check: bilinear steel with
// hardening h yields (secant 0.95 E) at the strain ε = εy (1 − h)/(0.95 − h); elastic never.
TEST(FibreYield, FirstYieldStressesOfTheLaws) {
  const chord::materials::BilinearMaterial steel(kEs, kFy, 0.01, 77000.0);
  const auto lim = chord::cubic::first_yield_stresses(steel);
  const double expected = kFy * (1 - 0.01) / (0.95 - 0.01);
  expect_rel(lim[0], expected, 1e-6, "tension");
  expect_rel(lim[1], expected, 1e-6, "compression");
  const chord::materials::ElasticMaterial elastic(kEc, 12500.0);
  EXPECT_TRUE(std::isinf(chord::cubic::first_yield_stresses(elastic)[0]));
}

// The per-fibre check: a bar layer at y = 200 reaches its limit under the moment that
// strains it to 1.053 εy; the concrete (elastic here) never limits.
TEST(FibreYield, UtilisationOfTheMostStrainedFibre) {
  chord::cubic::FibreYieldCheck check;
  check.EA = 1e9;
  check.EIz = 4e13;
  const double inf = std::numeric_limits<double>::infinity();
  check.fibres = {{200, 0, kEs, 373.0, 373.0}, {-200, 0, kEc, inf, inf}};
  // σ = Es·(−y·M/EIz) at y = 200: M = −373·EIz/(Es·200) gives utilisation 1 in tension.
  const double M = -373.0 * check.EIz / (kEs * 200);
  EXPECT_NEAR(check.utilisation(0.0, M), 1.0, 1e-12);
  EXPECT_NEAR(check.utilisation(0.0, -M), 1.0, 1e-12);  // compression side, same limit
  EXPECT_NEAR(check.utilisation(0.0, M / 2), 0.5, 1e-12);
}

// ------------------------------------------------------------------- cubic Gauss section

// The cubic element's Gauss section gives each point its own material: for bars (points,
// exact) its elastic tangent equals the section's E-weighted rigidities EA, EIz.
TEST(FibreSection, GaussSectionTangentIsTheTransformedRigidity) {
  const auto s = fibre(
      "{reference_material: conc, layers: [{type: straight, material: steel, start: [200, 0], "
      "end: [200, 0], bars: 1, area: 1000}, {type: straight, material: conc, start: [-200, 0], "
      "end: [-200, 0], bars: 1, area: 4000}]}");
  const auto pts = s->monitoring_points(2, 20);
  std::vector<std::unique_ptr<chord::UniaxialMaterial>> owned;
  std::vector<const chord::UniaxialMaterial*> protos;
  for (int k = 0; k < s->material_count(); ++k) {
    owned.push_back(s->point_material(k));
    protos.push_back(owned.back().get());
  }
  chord::cubic::GaussSection<2> g(pts, protos);
  Eigen::Matrix2d D;
  g.trial(Eigen::Vector2d(1e-5, 0.0), &D);
  const auto r = s->elastic();
  expect_rel(D(0, 0), r.E * r.A, 1e-12, "EA");
  expect_rel(D(1, 1), r.E * r.Iz, 1e-12, "EIz");
  EXPECT_NEAR(D(0, 1), 0.0, 1e-9 * D(0, 0) * 200);
  // Out-of-range material index: a clear error.
  auto bad = pts;
  bad[0].material = 7;
  EXPECT_THROW((chord::cubic::GaussSection<2>(bad, protos)), std::invalid_argument);
}

// ------------------------------------------------------------------- input errors

TEST(FibreSection, InputErrorsNameThePatch) {
  EXPECT_NE(error_of("{patches: [{type: hexagon, material: conc}]}").find("unknown type 'hexagon'"),
            std::string::npos);
  EXPECT_NE(error_of("{patches: [{type: rectangle, material: conc, y: [0, 1], z: [0, 1], "
                     "divisions: [1, 1]}, {type: rectangle, material: wood, y: [0, 1], z: [0, "
                     "1], divisions: [1, 1]}]}")
                .find("patch 2"),
            std::string::npos);
  EXPECT_NE(error_of("{patches: [{type: quadrilateral, material: conc, corners: [[0, 0], [1, 1], "
                     "[2, 2], [3, 3]], divisions: [1, 1]}]}")
                .find("zero area"),
            std::string::npos);
  EXPECT_NE(error_of("{layers: [{type: straight, material: steel, start: [0, 0], end: [1, 0], "
                     "bars: 2}]}")
                .find("area"),
            std::string::npos);
  EXPECT_NE(error_of("{}").find("no fibres"), std::string::npos);
  EXPECT_NE(error_of("{patches: [{type: rectangle, material: conc, y: [0, 1], z: [0, 1], "
                     "divisions: [10000, 10000]}]}")
                .find("too many fibres"),
            std::string::npos);
  EXPECT_NE(error_of("{reference_material: soft, fibres: [{material: conc, y: 0, z: 0, area: 1}]}")
                .find("not a material of the section"),
            std::string::npos);
}

}  // namespace
