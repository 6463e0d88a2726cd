// Unit tests of the steel shapes box, channel, tee and angle (plugins/sections/shape_geometry.hpp,
// steel_shapes.hpp): elastic resultants against closed forms, monitoring-point patterns, fully
// plastic moments and squash loads from the monitoring points and from the outline
// (chord_beam's interaction surface) against closed forms.

#include <gtest/gtest.h>

#include <algorithm>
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

#include "flow_yaml.hpp"
#include <chord_materials/bilinear_material.hpp>
#include <chord_sections/steel_shapes.hpp>

namespace {

using chord::MonitoringPoint;
using namespace chord::sections;

constexpr double kFy = 355.0;

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::abs(expected))
      << what << ": " << actual << " vs " << expected;
}

class Context : public chord::SectionContext {
 public:
  std::unique_ptr<chord::UniaxialMaterial> material(const std::string& name) const override {
    if (name == "steel")
      return std::make_unique<chord::materials::BilinearMaterial>(210000.0, kFy, 0.0, 81000.0);
    return nullptr;
  }
};

std::unique_ptr<chord::Section> build(const chord::ParamSchema& schema,
                                      std::unique_ptr<chord::Section> (*factory)(
                                          const chord::SectionContext&, const chord::ParamSet&),
                                      const std::string& yaml) {
  const chord::Value v = sections_test::flow_yaml(yaml);
  return factory(Context{}, chord::validate(schema, "section 's'", v));
}

// Fully plastic moment from monitoring points: fy Σ a |u − c| at the weighted median c (the
// neutral axis of zero axial force; the split fibre straddles it), u = y (about z) or z.
double points_plastic_moment(const std::vector<MonitoringPoint>& pts, bool about_z, double fy) {
  std::vector<std::pair<double, double>> u;
  double total = 0;
  for (const auto& p : pts) {
    u.push_back({about_z ? p.y : p.z, p.area});
    total += p.area;
  }
  std::sort(u.begin(), u.end());
  double acc = 0, c = u.front().first;
  for (const auto& [x, a] : u) {
    acc += a;
    if (acc >= total / 2) {
      c = x;
      break;
    }
  }
  double M = 0;
  for (const auto& [x, a] : u) M += a * std::abs(x - c);
  return fy * M;
}

double points_area(const std::vector<MonitoringPoint>& pts) {
  double a = 0;
  for (const auto& p : pts) a += p.area;
  return a;
}

// ------------------------------------------------------------------------ elastic resultants

// Closed forms (tolerance 1e-10: the sums are a handful of exact products).
TEST(SteelShapes, BoxResultantsExact) {
  const double b = 200, d = 300, tf = 12, tw = 8;
  const auto g = box_geometry(b, d, tf, tw);
  expect_rel(g.properties.A, b * d - (b - 2 * tw) * (d - 2 * tf), 1e-10, "A");
  expect_rel(g.properties.Iz, (b * d * d * d - (b - 2 * tw) * std::pow(d - 2 * tf, 3)) / 12, 1e-10,
             "Iz");
  expect_rel(g.properties.Iy, (d * b * b * b - (d - 2 * tf) * std::pow(b - 2 * tw, 3)) / 12, 1e-10,
             "Iy");
  // Bredt: J = 4 Am^2 / (sum of s/t round the mid-line).
  const double Am = (b - tw) * (d - tf);
  expect_rel(g.properties.J, 4 * Am * Am / (2 * (b - tw) / tf + 2 * (d - tf) / tw), 1e-10, "J");
  EXPECT_NEAR(g.Iyz, 0.0, 1e-10 * g.properties.Iz);
}

TEST(SteelShapes, ChannelResultantsExact) {
  const double bf = 100, tf = 10, hw = 280, tw = 7, h = hw + 2 * tf;
  const auto g = channel_geometry(bf, tf, hw, tw);
  const double A = 2 * bf * tf + hw * tw;
  const double zc = (bf * bf * tf + hw * tw * tw / 2) / A;  // from the back of the web
  expect_rel(g.properties.A, A, 1e-10, "A");
  expect_rel(g.centroid_z, zc, 1e-10, "centroid");
  expect_rel(g.properties.Iz, (bf * h * h * h - (bf - tw) * hw * hw * hw) / 12, 1e-10, "Iz");
  expect_rel(g.properties.Iy, 2 * tf * bf * bf * bf / 3 + hw * tw * tw * tw / 3 - A * zc * zc,
             1e-10, "Iy");
  expect_rel(g.properties.J, (2 * bf * tf * tf * tf + hw * tw * tw * tw) / 3, 1e-10, "J");
  EXPECT_NEAR(g.Iyz, 0.0, 1e-10 * g.properties.Iz);
}

TEST(SteelShapes, TeeResultantsExact) {
  const double bf = 200, tf = 15, hw = 185, tw = 10;
  const auto g = tee_geometry(bf, tf, hw, tw);
  const double A = bf * tf + hw * tw;
  const double yc = (bf * tf * (hw + tf / 2) + tw * hw * hw / 2) / A;  // from the stem's foot
  const double Iz = bf * tf * tf * tf / 12 + bf * tf * std::pow(hw + tf / 2 - yc, 2) +
                    tw * hw * hw * hw / 12 + tw * hw * std::pow(hw / 2 - yc, 2);
  expect_rel(g.properties.A, A, 1e-10, "A");
  expect_rel(g.centroid_y, yc, 1e-10, "centroid");
  expect_rel(g.properties.Iz, Iz, 1e-10, "Iz");
  expect_rel(g.properties.Iy, (tf * bf * bf * bf + hw * tw * tw * tw) / 12, 1e-10, "Iy");
  expect_rel(g.properties.J, (bf * tf * tf * tf + hw * tw * tw * tw) / 3, 1e-10, "J");
}

TEST(SteelShapes, AngleResultantsAndProductOfInertiaExact) {
  const double d = 150, b = 100, t = 10;
  const auto g = angle_geometry(d, b, t);
  const double A = (d + b - t) * t;
  const double yc = (t * d * d / 2 + (b - t) * t * t / 2) / A;  // from the corner
  const double zc = (d * t * t / 2 + t * (b * b - t * t) / 2) / A;
  const double Iz = t * d * d * d / 3 + (b - t) * t * t * t / 3 - A * yc * yc;
  const double Iy = d * t * t * t / 3 + t * (b * b * b - t * t * t) / 3 - A * zc * zc;
  const double Iyz = d * d / 2 * t * t / 2 + t * t / 2 * (b * b - t * t) / 2 - A * yc * zc;
  expect_rel(g.properties.A, A, 1e-10, "A");
  expect_rel(g.properties.Iz, Iz, 1e-10, "Iz");
  expect_rel(g.properties.Iy, Iy, 1e-10, "Iy");
  expect_rel(g.Iyz, Iyz, 1e-10, "Iyz");
  expect_rel(g.properties.J, (b + d - t) * t * t * t / 3, 1e-10, "J");
  // The principal axes are turned from the legs: tan 2a = -2 Iyz/(Iz - Iy), 24.0° here for
  // the unequal angle (steel tables, with root fillets, give a little less).
  const double alpha = 0.5 * std::atan2(-2 * Iyz, Iz - Iy);
  EXPECT_GT(std::abs(alpha), 0.35);
  EXPECT_LT(std::abs(alpha), 0.48);
}

TEST(SteelShapes, FactoriesCheckInputAndGiveResultants) {
  const auto s = build(box_schema(), make_box,
                       "{material: steel, width: 200, depth: 300, flange_thickness: 12, "
                       "web_thickness: 8}");
  const auto r = s->elastic();
  EXPECT_EQ(r.E, 210000.0);
  EXPECT_EQ(r.G, 81000.0);
  expect_rel(r.A, 200 * 300 - 184 * 276, 1e-12, "A");
  EXPECT_FALSE(chord::outline_of(*s).empty());
  EXPECT_THROW(build(box_schema(), make_box,
                     "{material: steel, width: 200, depth: 300, flange_thickness: 150, "
                     "web_thickness: 8}"),
               chord::InputError);
  EXPECT_THROW(build(angle_schema(), make_angle,
                     "{material: steel, depth: 100, width: 100, thickness: 100}"),
               chord::InputError);
  EXPECT_THROW(build(tee_schema(), make_tee,
                     "{material: steel, flange_width: 10, flange_thickness: 5, web_depth: 50, "
                     "web_thickness: 12}"),
               chord::InputError);
  try {
    s->monitoring_points(2, 1);
    ADD_FAILURE() << "one point accepted";
  } catch (const chord::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("section 's'"), std::string::npos) << e.what();
  }
}

// Points sum to the exact area and first moments vanish (centroidal), in 2D and 3D.
TEST(SteelShapes, MonitoringPointsAreCentroidalAndSumToTheArea) {
  for (const ShapeGeometry& g : {box_geometry(200, 300, 12, 8), channel_geometry(100, 10, 280, 7),
                                 tee_geometry(200, 15, 185, 10), angle_geometry(150, 100, 10)}) {
    for (const int dim : {2, 3}) {
      const auto pts = rectangles_points(g.rectangles, dim, 40, "shape");
      double a = 0, ay = 0, az = 0, ayy = 0;
      for (const auto& p : pts) {
        a += p.area;
        ay += p.area * p.y;
        az += p.area * p.z;
        ayy += p.area * p.y * p.y;
      }
      expect_rel(a, g.properties.A, 1e-12, "area");
      EXPECT_NEAR(ay, 0.0, 1e-9 * g.properties.A * 300);
      if (dim == 3) {
        EXPECT_NEAR(az, 0.0, 1e-9 * g.properties.A * 300);
      }
      // Midpoint rule: Σ a y² falls short by the layers' own inertia (< 2 % at 40 layers).
      EXPECT_LT(ayy, g.properties.Iz * (1 + 1e-12));
      EXPECT_GT(ayy, 0.98 * g.properties.Iz);
    }
  }
}

// --------------------------------------------------------------- fully plastic resultants

// Closed-form plastic moduli. Box about z: Zp = b d²/4 − (b−2tw)(d−2tf)²/4. Channel about z:
// flanges at their centroids plus the web, Zp = bf tf (hw + tf) + tw hw²/4; about y the
// plastic neutral axis lies in the web at zp = A/(2h) from its back (h = hw + 2tf, valid
// when zp ≤ tw): Zp = h (zp² + (tw − zp)²)/2 + tf ((bf − zp)² − (tw − zp)²). Tee about z:
// neutral axis in the flange a = A/(2 bf) below the top (valid when A/2 ≤ bf tf):
// Zp = bf a²/2 + bf (tf − a)²/2 + tw hw (tf − a + hw/2); about y (symmetric):
// Zp = tf bf²/4 + hw tw²/4. Box about y by symmetry of the formula.
struct PlasticCase {
  std::string name;
  ShapeGeometry g;
  double Zz, Zy;
};

std::vector<PlasticCase> plastic_cases() {
  std::vector<PlasticCase> out;
  {
    const double b = 200, d = 300, tf = 12, tw = 8;
    out.push_back({"box", box_geometry(b, d, tf, tw),
                   b * d * d / 4 - (b - 2 * tw) * std::pow(d - 2 * tf, 2) / 4,
                   d * b * b / 4 - (d - 2 * tf) * std::pow(b - 2 * tw, 2) / 4});
  }
  {
    const double bf = 100, tf = 10, hw = 280, tw = 7, h = hw + 2 * tf;
    const double A = 2 * bf * tf + hw * tw, zp = A / (2 * h);
    EXPECT_LE(zp, tw);
    out.push_back({"channel", channel_geometry(bf, tf, hw, tw),
                   bf * tf * (hw + tf) + tw * hw * hw / 4,
                   h * (zp * zp + (tw - zp) * (tw - zp)) / 2 +
                       tf * ((bf - zp) * (bf - zp) - (tw - zp) * (tw - zp))});
  }
  {
    const double bf = 200, tf = 15, hw = 185, tw = 10;
    const double A = bf * tf + hw * tw, a = A / (2 * bf);
    EXPECT_LE(A / 2, bf * tf);
    out.push_back({"tee", tee_geometry(bf, tf, hw, tw),
                   bf * a * a / 2 + bf * (tf - a) * (tf - a) / 2 + tw * hw * (tf - a + hw / 2),
                   tf * bf * bf / 4 + hw * tw * tw / 4});
  }
  return out;
}

// From the monitoring points (what the cubic element integrates): 2D with 100 layers
// (about z), 3D with count 1000 (about y; the channel's web needs several points across its
// 7 mm, at 1000 it gets 15). Tolerance 0.5 % (the issue's): the split fibre at the neutral
// axis and the thin walls' mid-line points are the only errors.
TEST(SteelShapes, PlasticMomentAndSquashLoadFromFibresWithinHalfAPercent) {
  for (const PlasticCase& c : plastic_cases()) {
    const auto p2 = rectangles_points(c.g.rectangles, 2, 100, c.name);
    const auto p3 = rectangles_points(c.g.rectangles, 3, 1000, c.name);
    expect_rel(kFy * points_area(p2), kFy * c.g.properties.A, 1e-12, c.name + " squash 2D");
    expect_rel(kFy * points_area(p3), kFy * c.g.properties.A, 1e-12, c.name + " squash 3D");
    std::printf("%s: Mpz 2D (%zu layers) %+.2e, 3D (%zu points) %+.2e; Mpy 3D %+.2e\n",
                c.name.c_str(), p2.size(), points_plastic_moment(p2, true, kFy) / (kFy * c.Zz) - 1,
                p3.size(), points_plastic_moment(p3, true, kFy) / (kFy * c.Zz) - 1,
                points_plastic_moment(p3, false, kFy) / (kFy * c.Zy) - 1);
    expect_rel(points_plastic_moment(p2, true, kFy), kFy * c.Zz, 5e-3, c.name + " Mpz 2D");
    expect_rel(points_plastic_moment(p3, true, kFy), kFy * c.Zz, 5e-3, c.name + " Mpz 3D");
    expect_rel(points_plastic_moment(p3, false, kFy), kFy * c.Zy, 5e-3, c.name + " Mpy 3D");
  }
}

// From the outline (what quartic_hinge's interaction surface uses): exact, including the
// unsymmetric directions, where the plastic neutral axis is off the centroid (1e-9: the
// bisection for the neutral axis).
TEST(SteelShapes, InteractionSurfacePlasticMomentsExactForUnsymmetricShapes) {
  for (const PlasticCase& c : plastic_cases()) {
    const chord::beam::PlasticSectionShape shape{chord::SectionOutline{c.g.rectangles, {}}};
    expect_rel(chord::beam::plastic::area(shape) * kFy, kFy * c.g.properties.A, 1e-12, c.name);
    expect_rel(chord::beam::plastic::plastic_moment_z(shape, kFy), kFy * c.Zz, 1e-9,
               c.name + " Mpz");
    expect_rel(chord::beam::plastic::plastic_moment_y(shape, kFy), kFy * c.Zy, 1e-9,
               c.name + " Mpy");
  }
}

}  // namespace
