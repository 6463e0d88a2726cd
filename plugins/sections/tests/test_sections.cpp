// Unit tests of the built-in sections (plugins/sections) and the elastic material
// (plugins/materials): exact properties, monitoring-point patterns, factories.

#include <gtest/gtest.h>

#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <chord_materials/elastic_material.hpp>
#include <chord_sections/section_types.hpp>

namespace {

using chord::MonitoringPoint;
using chord::sections::circular_hollow_points;
using chord::sections::circular_hollow_properties;
using chord::sections::i_section_points;
using chord::sections::i_section_properties;
using chord::sections::rectangle_points;
using chord::sections::rectangle_properties;
using chord::sections::rectangle_torsion_constant;

constexpr double pi = std::numbers::pi;

/// Σa, Σa·y, Σa·z, Σa·y², Σa·z², Σa·y·z of a pattern.
struct Moments {
  double a = 0, ay = 0, az = 0, ayy = 0, azz = 0, ayz = 0;
};

Moments moments(const std::vector<MonitoringPoint>& points) {
  Moments m;
  for (const MonitoringPoint& p : points) {
    m.a += p.area;
    m.ay += p.area * p.y;
    m.az += p.area * p.z;
    m.ayy += p.area * p.y * p.y;
    m.azz += p.area * p.z * p.z;
    m.ayz += p.area * p.y * p.z;
  }
  return m;
}

int distinct(const std::vector<MonitoringPoint>& points, bool along_y) {
  std::set<long long> keys;
  for (const MonitoringPoint& p : points) keys.insert(std::llround((along_y ? p.y : p.z) * 1e9));
  return static_cast<int>(keys.size());
}

void expect_rel(double actual, double expected, double tol, const std::string& what) {
  EXPECT_LE(std::abs(actual - expected), tol * std::abs(expected))
      << what << ": " << actual << " vs " << expected;
}

// Independent brute-force evaluation of Timoshenko's series (many terms, no tail trick).
double torsion_brute_force(double b, double d) {
  const double a = std::max(b, d);
  const double t = std::min(b, d);
  long double sum = 0.0L;
  for (long n = 200001; n >= 1; n -= 2) {  // smallest terms first
    const long double nn = static_cast<long double>(n);
    sum += std::tanh(nn * pi * a / (2.0 * t)) / (nn * nn * nn * nn * nn);
  }
  return a * t * t * t / 3.0 * (1.0 - 192.0 / std::pow(pi, 5) * (t / a) * static_cast<double>(sum));
}

// ------------------------------------------------------------------------------ properties

TEST(SectionGeometry, RectangleAreaAndInertiaExact) {
  const auto p = rectangle_properties(3.0, 2.0);  // b along z, d along y
  expect_rel(p.A, 6.0, 1e-15, "A");
  expect_rel(p.Iz, 3.0 * 8.0 / 12.0, 1e-15, "Iz = b d^3/12 = 2");
  expect_rel(p.Iy, 2.0 * 27.0 / 12.0, 1e-15, "Iy = d b^3/12 = 4.5");
}

TEST(SectionGeometry, RectangleTorsionMatchesSeries) {
  for (double ratio : {1.0, 1.5, 2.0, 3.0, 5.0, 10.0, 100.0}) {
    const double J = rectangle_torsion_constant(ratio * 0.7, 0.7);
    expect_rel(J, torsion_brute_force(ratio * 0.7, 0.7), 1e-12, "J series");
    // Symmetric in b and d.
    expect_rel(rectangle_torsion_constant(0.7, ratio * 0.7), J, 1e-15, "J(b,d) = J(d,b)");
  }
}

TEST(SectionGeometry, RectangleTorsionMatchesTimoshenkoTable) {
  // J = beta a t^3, Timoshenko & Goodier, Theory of Elasticity, table for twisted rectangles.
  const std::map<double, double> beta = {{1.0, 0.141}, {1.5, 0.196}, {2.0, 0.229}, {3.0, 0.263},
                                         {4.0, 0.281}, {5.0, 0.291}, {10.0, 0.312}};
  for (const auto& [ratio, b] : beta) {
    const double t = 2.0;
    const double J = rectangle_torsion_constant(ratio * t, t);
    EXPECT_NEAR(J / (ratio * t * t * t * t), b, 6e-4) << "a/t = " << ratio;
  }
  // Square: beta = 0.140577 (4 digits beyond the table); thin strip: (1 - 0.630 t/a)/3.
  EXPECT_NEAR(rectangle_torsion_constant(1.0, 1.0), 0.140577, 1e-6);
  EXPECT_NEAR(rectangle_torsion_constant(1000.0, 1.0) / 1000.0, (1.0 - 0.63025 / 1000.0) / 3.0,
              1e-8);
}

TEST(SectionGeometry, CircularHollowExact) {
  const double D = 101.7, t = 3.3, Di = D - 2 * t;
  const auto p = circular_hollow_properties(D, t);
  expect_rel(p.A, pi / 4.0 * (D * D - Di * Di), 1e-14, "A");
  const double I = pi / 64.0 * (std::pow(D, 4) - std::pow(Di, 4));
  expect_rel(p.Iz, I, 1e-14, "Iz");
  expect_rel(p.Iy, I, 1e-14, "Iy");
  expect_rel(p.J, 2.0 * I, 1e-14, "J = 2I");
}

TEST(SectionGeometry, ISectionExact) {
  // Thesis section: 350 x 25 flanges, 350 x 15 web (clear depth).
  const double bf = 350, tf = 25, hw = 350, tw = 15;
  const auto p = i_section_properties(bf, tf, hw, tw);
  expect_rel(p.A, 22750.0, 1e-15, "A");
  const double yf = (hw + tf) / 2.0;  // parallel axes
  const double Iz = 2.0 * (bf * tf * tf * tf / 12.0 + bf * tf * yf * yf) + tw * hw * hw * hw / 12.0;
  expect_rel(p.Iz, Iz, 1e-14, "Iz");
  expect_rel(p.Iz, 669739583.0 + 1.0 / 3.0, 1e-14, "Iz (number)");
  expect_rel(p.Iy, 2.0 * tf * bf * bf * bf / 12.0 + hw * tw * tw * tw / 12.0, 1e-14, "Iy");
  expect_rel(p.J, (2.0 * 350 * 25 * 25 * 25 + 350 * 15 * 15 * 15) / 3.0, 1e-14, "J");
  expect_rel(p.J, 12118750.0 / 3.0, 1e-14, "J (number)");
}

// ------------------------------------------------------------------------- monitoring points

TEST(MonitoringPoints, Rectangle2dLayers) {
  const double b = 3, d = 2;
  const auto p = rectangle_properties(b, d);
  for (int n : {2, 5, 10, 20}) {
    const auto pts = rectangle_points(b, d, 2, n);
    ASSERT_EQ(static_cast<int>(pts.size()), n);
    const Moments m = moments(pts);
    expect_rel(m.a, p.A, 1e-14, "sum of areas");
    EXPECT_NEAR(m.ay, 0.0, 1e-14 * p.A * d);
    for (const auto& q : pts) EXPECT_EQ(q.z, 0.0);
    // Midpoint rule: exactly Iz (1 - 1/n^2).
    expect_rel(m.ayy, p.Iz * (1.0 - 1.0 / (n * n)), 1e-13, "sum a y^2");
  }
  expect_rel(moments(rectangle_points(b, d, 2, 10)).ayy, p.Iz, 0.01, "10 layers within 1%");
  expect_rel(moments(rectangle_points(b, d, 2, 20)).ayy, p.Iz, 0.0025, "20 layers within 0.25%");
}

TEST(MonitoringPoints, Rectangle3dGrid) {
  const double b = 3, d = 2;
  const auto p = rectangle_properties(b, d);
  for (int count : {4, 16, 30, 100}) {
    const auto pts = rectangle_points(b, d, 3, count);
    const int ny = distinct(pts, true), nz = distinct(pts, false);
    EXPECT_EQ(static_cast<int>(pts.size()), ny * nz);
    EXPECT_GE(ny, 2);
    EXPECT_GE(nz, 2);
    const Moments m = moments(pts);
    expect_rel(m.a, p.A, 1e-14, "sum of areas");
    EXPECT_NEAR(m.ay, 0.0, 1e-14 * p.A * d);
    EXPECT_NEAR(m.az, 0.0, 1e-14 * p.A * b);
    EXPECT_NEAR(m.ayz, 0.0, 1e-14 * p.A * b * d);
    expect_rel(m.ayy, p.Iz * (1.0 - 1.0 / (ny * ny)), 1e-13, "sum a y^2");
    expect_rel(m.azz, p.Iy * (1.0 - 1.0 / (nz * nz)), 1e-13, "sum a z^2");
  }
  // 30 points on a 3 x 2 rectangle: a 4 x 8 grid, cells nearly square.
  const auto pts = rectangle_points(b, d, 3, 30);
  EXPECT_EQ(distinct(pts, true), 4);
  EXPECT_EQ(distinct(pts, false), 8);
  const Moments m = moments(pts);
  expect_rel(m.ayy, p.Iz, 0.07, "4 layers in y within 7%");
  expect_rel(m.azz, p.Iy, 0.02, "8 layers in z within 2%");
}

TEST(MonitoringPoints, CircularHollowExactInertia) {
  const double D = 101.7, t = 3.3;
  const auto p = circular_hollow_properties(D, t);
  const double ro = D / 2, ri = ro - t, r = std::sqrt((ro * ro + ri * ri) / 2);
  for (int n : {4, 6, 8, 12, 30}) {
    const auto pts = circular_hollow_points(D, t, 3, n);
    ASSERT_EQ(static_cast<int>(pts.size()), n);
    for (const auto& q : pts) expect_rel(std::hypot(q.y, q.z), r, 1e-14, "on ring radius");
    const Moments m = moments(pts);
    expect_rel(m.a, p.A, 1e-14, "sum of areas");
    EXPECT_NEAR(m.ay, 0.0, 1e-13 * p.A * D);
    EXPECT_NEAR(m.az, 0.0, 1e-13 * p.A * D);
    EXPECT_NEAR(m.ayz, 0.0, 1e-13 * p.A * D * D);
    expect_rel(m.ayy, p.Iz, 1e-13, "sum a y^2 = Iz exactly");
    expect_rel(m.azz, p.Iy, 1e-13, "sum a z^2 = Iy exactly");

    // 2D: equal heights merged into layers (z = 0), same moments.
    const auto layers = circular_hollow_points(D, t, 2, n);
    EXPECT_EQ(static_cast<int>(layers.size()), n % 4 == 0 ? n / 2 : n / 2 + 1);
    EXPECT_EQ(distinct(layers, true), static_cast<int>(layers.size()));
    const Moments ml = moments(layers);
    for (const auto& q : layers) EXPECT_EQ(q.z, 0.0);
    expect_rel(ml.a, p.A, 1e-14, "2D sum of areas");
    EXPECT_NEAR(ml.ay, 0.0, 1e-13 * p.A * D);
    expect_rel(ml.ayy, p.Iz, 1e-13, "2D sum a y^2 = Iz exactly");
  }
}

TEST(MonitoringPoints, ISection2dLayers) {
  const double bf = 350, tf = 25, hw = 350, tw = 15;
  const auto p = i_section_properties(bf, tf, hw, tw);
  // count 10: one layer per flange, 8 in the web; count 30: 2 per flange, 26 in the web.
  const struct {
    int count, nf, nw;
    double tol;
  } cases[] = {{10, 1, 8, 0.003}, {30, 2, 26, 0.0005}};
  for (const auto& c : cases) {
    const auto pts = i_section_points(bf, tf, hw, tw, 2, c.count);
    ASSERT_EQ(static_cast<int>(pts.size()), 2 * c.nf + c.nw);
    const Moments m = moments(pts);
    expect_rel(m.a, p.A, 1e-14, "sum of areas");
    EXPECT_NEAR(m.ay, 0.0, 1e-14 * p.A * hw);
    const double lost =
        2.0 * bf * tf * tf * tf / (12.0 * c.nf * c.nf) + tw * hw * hw * hw / (12.0 * c.nw * c.nw);
    expect_rel(m.ayy, p.Iz - lost, 1e-13, "sum a y^2 (midpoint rule)");
    expect_rel(m.ayy, p.Iz, c.tol, "sum a y^2 near Iz");
  }
}

TEST(MonitoringPoints, ISection3dThinWalled) {
  const double bf = 350, tf = 25, hw = 350, tw = 15;
  const auto p = i_section_properties(bf, tf, hw, tw);
  const auto pts = i_section_points(bf, tf, hw, tw, 3, 30);  // 10 per flange, 10 in the web
  ASSERT_EQ(pts.size(), 30u);
  const Moments m = moments(pts);
  expect_rel(m.a, p.A, 1e-14, "sum of areas");
  EXPECT_NEAR(m.ay, 0.0, 1e-14 * p.A * hw);
  EXPECT_NEAR(m.az, 0.0, 1e-14 * p.A * bf);
  EXPECT_NEAR(m.ayz, 0.0, 1e-14 * p.A * bf * hw);
  const int nf = 10, nw = 10;
  expect_rel(m.ayy, p.Iz - 2.0 * bf * tf * tf * tf / 12.0 - tw * hw * hw * hw / (12.0 * nw * nw),
             1e-13, "sum a y^2 (thin flanges)");
  expect_rel(m.azz, p.Iy - 2.0 * tf * bf * bf * bf / (12.0 * nf * nf) - hw * tw * tw * tw / 12.0,
             1e-13, "sum a z^2 (thin web)");
  expect_rel(m.ayy, p.Iz, 0.0025, "Iz within 0.25%");
  expect_rel(m.azz, p.Iy, 0.011, "Iy within 1.1%");
}

TEST(MonitoringPoints, TooFewPointsRejected) {
  EXPECT_THROW(rectangle_points(3, 2, 2, 1), std::invalid_argument);
  EXPECT_THROW(rectangle_points(3, 2, 3, 3), std::invalid_argument);
  EXPECT_THROW(circular_hollow_points(100, 5, 3, 3), std::invalid_argument);
  EXPECT_THROW(i_section_points(350, 25, 350, 15, 2, 2), std::invalid_argument);
  EXPECT_THROW(i_section_points(350, 25, 350, 15, 3, 4), std::invalid_argument);
  EXPECT_THROW(rectangle_points(3, 2, 4, 10), std::invalid_argument);
}

// ----------------------------------------------------------------------------- factories

chord::SourceMark here() { return {"test.yaml", 3, 5}; }
chord::Value num(const std::string& text) { return chord::Value::scalar(text, here()); }
chord::Value entries(std::vector<std::pair<std::string, chord::Value>> e) {
  return chord::Value::map(std::move(e), here());
}

class FakeSectionContext : public chord::SectionContext {
 public:
  std::unique_ptr<chord::UniaxialMaterial> material(const std::string& name) const override {
    if (name == "steel") return std::make_unique<chord::materials::ElasticMaterial>(200.0, 80.0);
    return nullptr;
  }
};

std::unique_ptr<chord::Section> build(const chord::ParamSchema& schema,
                                      std::unique_ptr<chord::Section> (*factory)(
                                          const chord::SectionContext&, const chord::ParamSet&),
                                      std::vector<std::pair<std::string, chord::Value>> e) {
  FakeSectionContext ctx;
  return factory(ctx, chord::validate(schema, "section 'bar'", entries(std::move(e))));
}

std::unique_ptr<chord::Section> elastic(std::vector<std::pair<std::string, chord::Value>> e) {
  return build(chord::sections::elastic_section_schema(), chord::sections::make_elastic_section,
               std::move(e));
}

TEST(SectionFactories, ElasticResultants) {
  auto s = elastic({{"E", num("210")}, {"A", num("10")}, {"I", num("5")}});
  auto r = s->elastic();
  EXPECT_EQ(r.E, 210.0);
  EXPECT_EQ(r.A, 10.0);
  EXPECT_EQ(r.Iz, 5.0);
  EXPECT_DOUBLE_EQ(r.G, 210.0 / 2.6);  // nu = 0.3 by default
  EXPECT_TRUE(s->monitoring_points(2, 10).empty());
  EXPECT_EQ(s->material(), nullptr);

  r = elastic({{"E", num("100")},
               {"A", num("1")},
               {"Iz", num("2")},
               {"Iy", num("3")},
               {"J", num("4")},
               {"nu", num("0.25")}})
          ->elastic();
  EXPECT_EQ(r.Iz, 2.0);
  EXPECT_EQ(r.Iy, 3.0);
  EXPECT_EQ(r.J, 4.0);
  EXPECT_DOUBLE_EQ(r.G, 40.0);
  r = elastic({{"E", num("100")},
               {"A", num("1")},
               {"I", num("2")},
               {"G", num("33")},
               {"nu", num("0.25")}})
          ->elastic();
  EXPECT_EQ(r.G, 33.0);  // G overrides nu
}

TEST(SectionFactories, ElasticFromMaterial) {
  auto s = elastic({{"A", num("1")}, {"I", num("2")}, {"material", num("steel")}});
  auto r = s->elastic();
  EXPECT_EQ(r.E, 200.0);
  EXPECT_EQ(r.G, 80.0);  // the material's
  ASSERT_NE(s->material(), nullptr);
  EXPECT_EQ(s->material()->young_modulus(), 200.0);
  // E given: it wins, and G follows E and nu.
  r = elastic({{"E", num("100")}, {"A", num("1")}, {"I", num("2")}, {"material", num("steel")}})
          ->elastic();
  EXPECT_EQ(r.E, 100.0);
  EXPECT_DOUBLE_EQ(r.G, 100.0 / 2.6);
}

TEST(SectionFactories, ElasticRejectsBadInput) {
  EXPECT_THROW(elastic({{"A", num("1")}, {"I", num("2")}}), chord::InputError);  // no E
  EXPECT_THROW(elastic({{"E", num("1")}, {"A", num("1")}}), chord::InputError);  // no I
  EXPECT_THROW(elastic({{"E", num("1")}, {"A", num("1")}, {"I", num("2")}, {"Iz", num("2")}}),
               chord::InputError);
  EXPECT_THROW(elastic({{"E", num("-1")}, {"A", num("1")}, {"I", num("2")}}), chord::InputError);
  try {
    elastic({{"E", num("1")}, {"A", num("1")}});
    FAIL();
  } catch (const chord::InputError& e) {
    EXPECT_EQ(e.entity(), "section 'bar'");
    EXPECT_NE(std::string(e.what()).find("I"), std::string::npos);
  }
}

TEST(SectionFactories, GeometricSections) {
  auto rect = build(chord::sections::rectangular_schema(), chord::sections::make_rectangular,
                    {{"material", num("steel")}, {"width", num("3")}, {"depth", num("2")}});
  auto r = rect->elastic();
  EXPECT_EQ(r.E, 200.0);
  EXPECT_EQ(r.G, 80.0);
  EXPECT_EQ(r.A, 6.0);
  EXPECT_DOUBLE_EQ(r.Iz, 2.0);
  EXPECT_DOUBLE_EQ(r.Iy, 4.5);
  EXPECT_DOUBLE_EQ(r.J, rectangle_torsion_constant(3, 2));
  EXPECT_EQ(rect->monitoring_points(2, 10).size(), 10u);
  // Too few points: an InputError naming the section.
  try {
    rect->monitoring_points(2, 1);
    FAIL();
  } catch (const chord::InputError& e) {
    EXPECT_EQ(e.entity(), "section 'bar'");
  }

  // material(): fresh, independent copies in the virgin state.
  auto m1 = rect->material();
  m1->trial(0.01);
  m1->commit();
  auto m2 = rect->material();
  EXPECT_EQ(m2->trial(0.0).stress, 0.0);

  auto tube =
      build(chord::sections::circular_hollow_schema(), chord::sections::make_circular_hollow,
            {{"material", num("steel")}, {"diameter", num("101.7")}, {"thickness", num("3.3")}});
  EXPECT_DOUBLE_EQ(tube->elastic().J, 2.0 * circular_hollow_properties(101.7, 3.3).Iz);
  EXPECT_THROW(
      build(chord::sections::circular_hollow_schema(), chord::sections::make_circular_hollow,
            {{"material", num("steel")}, {"diameter", num("10")}, {"thickness", num("6")}}),
      chord::InputError);

  auto beam = build(chord::sections::i_section_schema(), chord::sections::make_i_section,
                    {{"material", num("steel")},
                     {"flange_width", num("350")},
                     {"flange_thickness", num("25")},
                     {"web_depth", num("350")},
                     {"web_thickness", num("15")}});
  EXPECT_DOUBLE_EQ(beam->elastic().A, 22750.0);
  EXPECT_EQ(beam->monitoring_points(3, 30).size(), 30u);
  EXPECT_THROW(build(chord::sections::i_section_schema(), chord::sections::make_i_section,
                     {{"material", num("steel")},
                      {"flange_width", num("10")},
                      {"flange_thickness", num("2")},
                      {"web_depth", num("20")},
                      {"web_thickness", num("12")}}),
               chord::InputError);
}

TEST(SectionFactories, SchemasDescribeEveryParameter) {
  for (const auto& schema :
       {chord::sections::elastic_section_schema(), chord::sections::rectangular_schema(),
        chord::sections::circular_hollow_schema(), chord::sections::i_section_schema(),
        chord::materials::elastic_material_schema()})
    for (const auto& spec : schema.specs()) EXPECT_FALSE(spec.description.empty()) << spec.name;
  // The run-file keys of config-format.md.
  const auto has = [](const chord::ParamSchema& s, const char* key) {
    return s.find(key) != nullptr;
  };
  EXPECT_TRUE(has(chord::sections::rectangular_schema(), "width"));
  EXPECT_TRUE(has(chord::sections::rectangular_schema(), "depth"));
  EXPECT_TRUE(has(chord::sections::circular_hollow_schema(), "diameter"));
  EXPECT_TRUE(has(chord::sections::circular_hollow_schema(), "thickness"));
  for (const char* key : {"flange_width", "flange_thickness", "web_depth", "web_thickness"})
    EXPECT_TRUE(has(chord::sections::i_section_schema(), key)) << key;
  for (const char* key : {"E", "A", "I", "Iy", "Iz", "J", "G"})
    EXPECT_TRUE(has(chord::sections::elastic_section_schema(), key)) << key;
}

// ------------------------------------------------------------------------------ material

TEST(ElasticMaterial, StressCommitRevert) {
  chord::materials::ElasticMaterial m(200.0, 80.0);
  auto r = m.trial(0.001);
  EXPECT_DOUBLE_EQ(r.stress, 0.2);
  EXPECT_EQ(r.tangent, 200.0);
  m.commit();
  r = m.trial(0.002);  // increment from the committed strain
  EXPECT_DOUBLE_EQ(r.stress, 0.6);
  m.revert();
  EXPECT_DOUBLE_EQ(m.trial(0.0).stress, 0.2);
  m.revert();
  EXPECT_DOUBLE_EQ(m.committed_strain(), 0.001);
  auto copy = m.fresh_copy();
  EXPECT_EQ(copy->trial(0.0).stress, 0.0);
  EXPECT_EQ(copy->young_modulus(), 200.0);
  EXPECT_EQ(copy->shear_modulus(), 80.0);
}

TEST(ElasticMaterial, ShearModulusFromNuOrG) {
  const auto schema = chord::materials::elastic_material_schema();
  const auto make = [&](std::vector<std::pair<std::string, chord::Value>> e) {
    return chord::materials::make_elastic_material(
        chord::validate(schema, "material 'steel'", entries(std::move(e))));
  };
  EXPECT_DOUBLE_EQ(make({{"E", num("720")}})->shear_modulus(), 720.0 / 2.6);
  EXPECT_DOUBLE_EQ(make({{"E", num("720")}, {"nu", num("0.2")}})->shear_modulus(), 300.0);
  EXPECT_EQ(make({{"E", num("720")}, {"nu", num("0.2")}, {"G", num("250")}})->shear_modulus(),
            250.0);
  EXPECT_EQ(make({{"E", num("720")}})->young_modulus(), 720.0);
  EXPECT_THROW(make({{"E", num("0")}}), chord::InputError);
  EXPECT_THROW(make({{"E", num("720")}, {"nu", num("0.6")}}), chord::InputError);
  EXPECT_THROW(make({{"E", num("720")}, {"nu", num("-1")}}), chord::InputError);
  EXPECT_THROW(make({{"E", num("720")}, {"G", num("-1")}}), chord::InputError);
}

}  // namespace
