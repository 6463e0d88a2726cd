// Unit tests of the non-structural dynamic elements (plugins/dynamic_elements): lumped mass
// (eq. 6.7), dashpot (eq. 6.15), cubic mass (eq. 6.8–6.14) and Rayleigh damping
// (eq. 6.16–6.17) through their factories, the Rayleigh constants of eq. 6.19, and the
// cantilever with tip mass (thesis 6.5.1, docs/verification.md) stepped with Newmark through
// the element interface as the dynamic driver does it.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include <chord_dynamic_elements/dynamic_elements.hpp>
#include <chord_dynamic_elements/mass_matrices.hpp>
#include <chord_dynamic_elements/rayleigh_constants.hpp>
#include <chord_linear_elements/linear_elements.hpp>
#include <chord_time_schemes/newmark_scheme.hpp>
#include <chord_sections/section_types.hpp>

namespace {

using chord::Matrix;
using chord::Vector;
using namespace chord::dynamics;

constexpr double E = 210e9, G = 81e9, A = 0.01, Iy = 4.0e-6, Iz = 8.333333333333e-6, J = 1.2e-5;

double rel_diff(const Matrix& a, const Matrix& b) { return (a - b).norm() / b.norm(); }

chord::SourceMark here() { return {"test.yaml", 40, 3}; }
chord::Value num(const std::string& text) { return chord::Value::scalar(text, here()); }
chord::Value list(const std::vector<std::string>& items) {
  std::vector<chord::Value> v;
  for (const auto& s : items) v.push_back(num(s));
  return chord::Value::sequence(std::move(v), here());
}

class FakeElementContext : public chord::ElementContext {
 public:
  FakeElementContext(int dimension, std::vector<Eigen::Vector3d> coordinates,
                     std::vector<int> nodes)
      : dimension_(dimension), coordinates_(std::move(coordinates)), nodes_(std::move(nodes)) {
    sections_["bar"] = std::make_unique<chord::sections::ElasticSection>(
        chord::ElasticResultants{E, G, A, Iy, Iz, J}, nullptr);
  }
  int dimension() const override { return dimension_; }
  const std::vector<int>& nodes() const override { return nodes_; }
  Eigen::Vector3d coordinates(int node) const override {
    return coordinates_.at(static_cast<std::size_t>(node));
  }
  int node_parameter(const chord::ParamSet& params, const std::string& name) const override {
    return static_cast<int>(params.integer(name)) - 1;  // ids are index + 1
  }
  const chord::Section& section(const std::string& name) const override {
    return *sections_.at(name);
  }
  std::unique_ptr<chord::UniaxialMaterial> material(const std::string&) const override {
    return nullptr;
  }

 private:
  int dimension_;
  std::vector<Eigen::Vector3d> coordinates_;
  std::vector<int> nodes_;
  std::map<std::string, std::unique_ptr<chord::Section>> sections_;
};

using Entries = std::vector<std::pair<std::string, chord::Value>>;
using Factory = std::unique_ptr<chord::Element> (*)(const chord::ElementContext&,
                                                    const chord::ParamSet&);

std::unique_ptr<chord::Element> make(const FakeElementContext& ctx, const chord::ParamSchema& schema,
                                     Factory factory, Entries e) {
  return factory(ctx, chord::validate(schema, "element 1", chord::Value::map(std::move(e), here())));
}

/// Compute with the given total/increment displacements, velocities and accelerations.
chord::ElementResponse compute(chord::Element& el, const Vector& total, const Vector& increment,
                               const Vector& v, const Vector& a, bool dynamic = true) {
  const chord::ElementKinematics kin{v, a};
  const chord::ElementTrial trial{total, increment, dynamic ? &kin : nullptr, true};
  chord::ElementResponse r;
  el.compute(trial, r);
  return r;
}
chord::ElementResponse compute(chord::Element& el, const Vector& v, const Vector& a) {
  const Vector z = Vector::Zero(v.size());
  return compute(el, z, z, v, a);
}

/// Displacements of a rigid rotation Q about point c (translations (Q − I)(x − c)) for nodes x;
/// rotational freedoms: the rotation vector (3D) or angle (2D).
Vector rigid_rotation(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& rotation, int dim) {
  const Eigen::Matrix3d Q = rotation_matrix(rotation);
  const int m = freedoms_per_node(dim);
  Vector u(m * static_cast<Eigen::Index>(x.size()));
  for (std::size_t n = 0; n < x.size(); ++n) {
    const Eigen::Vector3d d = (Q - Eigen::Matrix3d::Identity()) * (x[n] - c);
    const auto i = static_cast<Eigen::Index>(n) * m;
    if (dim == 2) {
      u.segment<3>(i) << d.x(), d.y(), rotation.z();
    } else {
      u.segment<3>(i) = d;
      u.segment<3>(i + 3) = rotation;
    }
  }
  return u;
}

/// Velocities (or accelerations) of an infinitesimal rigid rotation rate w about point c.
Vector rigid_velocity(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& w, int dim) {
  const int m = freedoms_per_node(dim);
  Vector v(m * static_cast<Eigen::Index>(x.size()));
  for (std::size_t n = 0; n < x.size(); ++n) {
    const Eigen::Vector3d d = w.cross(x[n] - c);
    const auto i = static_cast<Eigen::Index>(n) * m;
    if (dim == 2) {
      v.segment<3>(i) << d.x(), d.y(), w.z();
    } else {
      v.segment<3>(i) = d;
      v.segment<3>(i + 3) = w;
    }
  }
  return v;
}

// ------------------------------------------------------------------------- lumped mass

TEST(LumpedMassElement, InertiaIsMassTimesAcceleration) {
  FakeElementContext ctx2(2, {{0, 0, 0}}, {0});
  auto m2 = make(ctx2, lumped_mass_schema(), make_lumped_mass, {{"mass", num("0.3")}});
  EXPECT_FALSE(m2->is_structural());
  const Vector a2 = (Vector(3) << 2.0, -1.0, 5.0).finished();
  chord::ElementResponse r = compute(*m2, Vector::Zero(3), a2);
  EXPECT_LE((r.inertia_force - Vector((Vector(3) << 0.6, -0.3, 0.0).finished())).norm(), 1e-15);
  EXPECT_LE((r.mass - Vector((Vector(3) << 0.3, 0.3, 0.0).finished()).asDiagonal().toDenseMatrix())
                .norm(),
            1e-15);
  EXPECT_EQ(r.force.size(), 0);
  EXPECT_EQ(r.damping_force.size(), 0);
  m2->commit();
  const chord::ElementReport rep = m2->report();
  ASSERT_EQ(rep.size(), 3u);
  EXPECT_EQ(rep[0].first, "fi_ux");
  EXPECT_DOUBLE_EQ(rep[0].second, 0.6);

  // 3D with rotary inertia per rotation; and a single value for all rotations.
  FakeElementContext ctx3(3, {{0, 0, 0}}, {0});
  auto m3 = make(ctx3, lumped_mass_schema(), make_lumped_mass,
                 {{"mass", num("2")}, {"rotary_inertia", list({"0.1", "0.2", "0.3"})}});
  const Vector a3 = Vector::LinSpaced(6, 1.0, 6.0);
  r = compute(*m3, Vector::Zero(6), a3);
  EXPECT_LE((r.inertia_force - (Vector(6) << 2, 4, 6, 0.4, 1.0, 1.8).finished()).norm(), 1e-14);
  auto m3s = make(ctx3, lumped_mass_schema(), make_lumped_mass,
                  {{"mass", num("2")}, {"rotary_inertia", num("0.5")}});
  EXPECT_LE((dynamic_cast<LumpedMass&>(*m3s).diagonal() -
             (Vector(6) << 2, 2, 2, 0.5, 0.5, 0.5).finished())
                .norm(),
            1e-15);
}

TEST(LumpedMassElement, RejectsBadInput) {
  FakeElementContext ctx(3, {{0, 0, 0}}, {0});
  EXPECT_THROW(make(ctx, lumped_mass_schema(), make_lumped_mass, {{"mass", num("-1")}}),
               chord::InputError);
  EXPECT_THROW(make(ctx, lumped_mass_schema(), make_lumped_mass,
                    {{"mass", num("1")}, {"rotary_inertia", list({"1", "2"})}}),
               chord::InputError);
  EXPECT_THROW(make(ctx, lumped_mass_schema(), make_lumped_mass,
                    {{"mass", num("1")}, {"rotary_inertia", num("-2")}}),
               chord::InputError);
  EXPECT_THROW(make(ctx, lumped_mass_schema(), make_lumped_mass, {}), chord::InputError);
}

TEST(DynamicElements, NoContributionInStaticRuns) {
  FakeElementContext c1(2, {{0, 0, 0}}, {0});
  FakeElementContext c2(2, {{0, 0, 0}, {3, 4, 0}}, {0, 1});
  std::vector<std::unique_ptr<chord::Element>> els;
  els.push_back(make(c1, lumped_mass_schema(), make_lumped_mass, {{"mass", num("1")}}));
  els.push_back(make(c1, dashpot_schema(), make_dashpot, {{"c", list({"1", "2", "3"})}}));
  els.push_back(make(c2, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("2")}}));
  els.push_back(make(c2, rayleigh_schema(), make_rayleigh,
                     {{"section", num("bar")}, {"mass_per_length", num("2")}, {"a1", num("0.1")},
                      {"a2", num("0.01")}}));
  for (auto& el : els) {
    EXPECT_FALSE(el->is_structural());
    const auto n = static_cast<Eigen::Index>(3 * el->nodes().size());
    const Vector u = Vector::Constant(n, 0.1);
    const chord::ElementResponse r = compute(*el, u, u, u, u, /*dynamic=*/false);
    EXPECT_EQ(r.force.size() + r.damping_force.size() + r.inertia_force.size(), 0);
    EXPECT_EQ(r.stiffness.size() + r.damping.size() + r.mass.size(), 0);
  }
}

// ------------------------------------------------------------------------------ dashpot

TEST(DashpotElement, DampingForceIsCTimesVelocity) {
  FakeElementContext ctx(2, {{0, 0, 0}}, {0});
  auto d = make(ctx, dashpot_schema(), make_dashpot, {{"c", list({"1394", "0", "0"})}});
  EXPECT_FALSE(d->is_structural());
  const Vector v = (Vector(3) << 0.2, 1.0, -3.0).finished();
  chord::ElementResponse r = compute(*d, v, Vector::Zero(3));
  EXPECT_LE((r.damping_force - (Vector(3) << 278.8, 0, 0).finished()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(r.damping(0, 0), 1394.0);
  EXPECT_EQ(r.damping.cwiseAbs().sum(), 1394.0);
  EXPECT_EQ(r.inertia_force.size(), 0);

  // 3D, translational constants only: rotations undamped.
  FakeElementContext ctx3(3, {{0, 0, 0}}, {0});
  auto d3 = make(ctx3, dashpot_schema(), make_dashpot, {{"c", list({"1", "2", "3"})}});
  r = compute(*d3, Vector::Ones(6), Vector::Zero(6));
  EXPECT_LE((r.damping_force - (Vector(6) << 1, 2, 3, 0, 0, 0).finished()).norm(), 1e-15);
  EXPECT_THROW(make(ctx3, dashpot_schema(), make_dashpot, {{"c", list({"1", "2"})}}),
               chord::InputError);
  EXPECT_THROW(make(ctx, dashpot_schema(), make_dashpot, {{"c", list({"1", "-2", "0"})}}),
               chord::InputError);
}

// --------------------------------------------------------------------------- cubic mass

/// The textbook consistent mass ρAL/420·[…] of a straight member along global x (no torsion).
Matrix textbook_mass_3d(double M, double L) {
  Matrix m = Matrix::Zero(12, 12);
  auto set = [&](int i, int j, double v) { m(i, j) = m(j, i) = v; };
  set(0, 0, 140); set(6, 6, 140); set(0, 6, 70);                                  // axial
  set(1, 1, 156); set(7, 7, 156); set(1, 7, 54);                                  // v
  set(1, 5, 22 * L); set(1, 11, -13 * L); set(5, 7, 13 * L); set(7, 11, -22 * L);  // v, θz
  set(5, 5, 4 * L * L); set(11, 11, 4 * L * L); set(5, 11, -3 * L * L);
  set(2, 2, 156); set(8, 8, 156); set(2, 8, 54);                                  // w
  set(2, 4, -22 * L); set(2, 10, 13 * L); set(4, 8, -13 * L); set(8, 10, 22 * L);  // w, θy
  set(4, 4, 4 * L * L); set(10, 10, 4 * L * L); set(4, 10, -3 * L * L);
  return M / 420.0 * m;
}

Matrix textbook_mass_2d(double M, double L) {
  Matrix m(6, 6);
  m << 140, 0, 0, 70, 0, 0,                       //
      0, 156, 22 * L, 0, 54, -13 * L,             //
      0, 22 * L, 4 * L * L, 0, 13 * L, -3 * L * L,  //
      70, 0, 0, 140, 0, 0,                        //
      0, 54, 13 * L, 0, 156, -22 * L,             //
      0, -13 * L, -3 * L * L, 0, -22 * L, 4 * L * L;
  return M / 420.0 * m;
}

TEST(CubicMassElement, StraightMemberIsTheTextbookConsistentMass) {
  const double L = 2.5, m = 7.8;
  FakeElementContext c2(2, {{1, 2, 0}, {1 + L, 2, 0}}, {0, 1});
  auto e2 = make(c2, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("7.8")}});
  const Vector a = Vector::Random(6);
  chord::ElementResponse r = compute(*e2, Vector::Zero(6), a);
  EXPECT_LT(rel_diff(r.mass, textbook_mass_2d(m * L, L)), 1e-14);
  EXPECT_LT((r.inertia_force - r.mass * a).norm(), 1e-13 * r.inertia_force.norm());

  FakeElementContext c3(3, {{0, 0, 1}, {L, 0, 1}}, {0, 1});
  auto e3 = make(c3, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("7.8")}});
  r = compute(*e3, Vector::Zero(12), Vector::Random(12));
  EXPECT_LT(rel_diff(r.mass, textbook_mass_3d(m * L, L)), 1e-14);
  // The local matrices themselves (eq. 6.12).
  EXPECT_LT(rel_diff(cubic_mass_local_3d(m * L, L), textbook_mass_3d(m * L, L)), 1e-15);
  EXPECT_LT(rel_diff(cubic_mass_local_2d(m * L, L), textbook_mass_2d(m * L, L)), 1e-15);
}

TEST(CubicMassElement, RigidBodyInertiaOfAnInclinedMember) {
  // Translation: resultant = total mass × acceleration; rotation about the centre: kinetic
  // "energy" aᵀMa = (mL·L²/12)·α² (cubic interpolation is exact for rigid motion).
  const double L = 5.0, m = 3.0;
  const std::vector<Eigen::Vector3d> x{{0, 0, 0}, {3, 4, 0}};
  FakeElementContext ctx(2, x, {0, 1});
  auto el = make(ctx, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("3")}});
  const Vector a_t = (Vector(6) << 1, 0, 0, 1, 0, 0).finished();
  chord::ElementResponse r = compute(*el, Vector::Zero(6), a_t);
  EXPECT_NEAR(r.inertia_force[0] + r.inertia_force[3], m * L, 1e-12);
  EXPECT_NEAR(r.inertia_force[1] + r.inertia_force[4], 0.0, 1e-12);
  const Eigen::Vector3d c = 0.5 * (x[0] + x[1]);
  const Vector a_r = rigid_velocity(x, c, {0, 0, 1}, 2);  // unit angular acceleration
  r = compute(*el, Vector::Zero(6), a_r);
  EXPECT_NEAR(a_r.dot(r.inertia_force), m * L * L * L / 12.0, 1e-12 * m * L * L * L);
}

TEST(CubicMassElement, FollowsTheChordOfTheLastEquilibrium2d) {
  const double L = 4.0, phi = 0.7;
  const std::vector<Eigen::Vector3d> x{{1, 1, 0}, {1 + L, 1, 0}};
  FakeElementContext ctx(2, x, {0, 1});
  auto el = make(ctx, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("2")}});
  // Committed state = rigid rotation by φ about node 1 (total − increment); this trial adds
  // an increment that must not change M (constant within the step, eq. 6.4).
  const Vector committed = rigid_rotation(x, x[0], {0, 0, phi}, 2);
  const Vector increment = rigid_rotation(x, x[0], {0, 0, 0.3}, 2);
  const Vector a = Vector::Random(6);
  chord::ElementResponse r = compute(*el, committed + increment, increment, Vector::Zero(6), a);
  const Matrix T = chord::linear::block_transformation(
      chord::linear::rotation_2d(std::cos(phi), std::sin(phi)), 2);
  const Matrix expected = T.transpose() * textbook_mass_2d(2 * L, L) * T;
  EXPECT_LT(rel_diff(r.mass, expected), 1e-14);
  // Same as a member built along the rotated chord.
  FakeElementContext turned(2, {{1, 1, 0}, {1 + L * std::cos(phi), 1 + L * std::sin(phi), 0}},
                            {0, 1});
  auto el2 = make(turned, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("2")}});
  EXPECT_LT(rel_diff(compute(*el2, Vector::Zero(6), a).mass, r.mass), 1e-13);
}

TEST(CubicMassElement, GlobalMatrixDependsOnlyOnTheChordDirection3d) {
  // Eq. 6.14: with X = x xᵀ and S = skew(x), the blocks are M(13/35 I − 4/105 X), ….
  const double L = 3.0, m = 1.5, M = m * L;
  const Eigen::Vector3d x1(1, -2, 0.5), x2 = x1 + L * Eigen::Vector3d(1, 2, 2) / 3.0;
  FakeElementContext ctx(3, {x1, x2}, {0, 1});
  auto el = make(ctx, cubic_mass_schema(), make_cubic_mass, {{"mass_per_length", num("1.5")}});
  const Matrix Mg = compute(*el, Vector::Zero(12), Vector::Random(12)).mass;
  const Eigen::Vector3d ex = (x2 - x1) / L;
  const Eigen::Matrix3d X = ex * ex.transpose(), I = Eigen::Matrix3d::Identity();
  Eigen::Matrix3d S;
  S << 0, -ex.z(), ex.y(), ex.z(), 0, -ex.x(), -ex.y(), ex.x(), 0;
  Matrix expect = Matrix::Zero(12, 12);
  auto put = [&](int i, int j, const Eigen::Matrix3d& B) {
    expect.block<3, 3>(i, j) = B;
    expect.block<3, 3>(j, i) = B.transpose();
  };
  put(0, 0, M * (13.0 / 35 * I - 4.0 / 105 * X));
  put(6, 6, M * (13.0 / 35 * I - 4.0 / 105 * X));
  put(0, 6, M * (9.0 / 70 * I + 4.0 / 105 * X));
  put(0, 3, -11.0 / 210 * M * L * S);
  put(6, 9, 11.0 / 210 * M * L * S);
  put(0, 9, 13.0 / 420 * M * L * S);
  put(3, 6, 13.0 / 420 * M * L * S);
  put(3, 3, M * L * L / 105 * (I - X));
  put(9, 9, M * L * L / 105 * (I - X));
  put(3, 9, -M * L * L / 140 * (I - X));
  EXPECT_LT(rel_diff(Mg, expect), 1e-14);

  // Rigid rotation Q of the committed state: M(Q x) = T_Q M(x) T_Qᵀ.
  const Eigen::Vector3d psi(0.3, -0.5, 0.8);
  const Vector committed = rigid_rotation({x1, x2}, x1, psi, 3);
  const Matrix Mq = compute(*el, committed, Vector::Zero(12), Vector::Zero(12), Vector::Random(12)).mass;
  const Matrix TQ = chord::linear::block_transformation(rotation_matrix(psi), 4);
  EXPECT_LT(rel_diff(Mq, TQ * Mg * TQ.transpose()), 1e-13);
}

// ----------------------------------------------------------------------------- rayleigh

TEST(RayleighElement, DampingIsA1MPlusA2K2d) {
  const double L = 5.0, m = 40.0, a1 = 0.3, a2 = 0.004;
  const std::vector<Eigen::Vector3d> x{{0, 0, 0}, {3, 4, 0}};
  FakeElementContext ctx(2, x, {0, 1});
  auto el = make(ctx, rayleigh_schema(), make_rayleigh,
                 {{"section", num("bar")}, {"mass_per_length", num("40")}, {"a1", num("0.3")},
                  {"a2", num("0.004")}});
  const Vector v = Vector::Random(6);
  chord::ElementResponse r = compute(*el, v, Vector::Zero(6));
  const Eigen::Matrix3d R = chord::linear::rotation_2d(3, 4);
  const Matrix K = chord::linear::ElasticBeam::global_stiffness(
      chord::linear::local_stiffness_2d(E, A, Iz, L), R, 2);
  const Matrix M = cubic_mass_global_2d(m * L, L, 3, 4);
  EXPECT_LT(rel_diff(r.damping, a1 * M + a2 * K), 1e-14);
  EXPECT_LT((r.damping_force - r.damping * v).norm(), 1e-13 * r.damping_force.norm());
  EXPECT_EQ(r.inertia_force.size(), 0);

  // Stiffness-proportional damping gives no force for a rigid-body velocity; mass-
  // proportional damping does (thesis 6.3.4.2: support excitation).
  auto ks = make(ctx, rayleigh_schema(), make_rayleigh, {{"section", num("bar")}, {"a2", num("0.004")}});
  auto ms = make(ctx, rayleigh_schema(), make_rayleigh,
                 {{"mass_per_length", num("40")}, {"a1", num("0.3")}});
  const Vector rigid = rigid_velocity(x, {1, -2, 0}, {0, 0, 1}, 2) +
                       (Vector(6) << 0.5, -0.2, 0, 0.5, -0.2, 0).finished();  // + translation
  EXPECT_LT(compute(*ks, rigid, Vector::Zero(6)).damping_force.norm(),
            1e-12 * a2 * K.norm() * rigid.norm());
  EXPECT_GT(compute(*ms, rigid, Vector::Zero(6)).damping_force.norm(), 1.0);
}

TEST(RayleighElement, DampingIsA1MPlusA2K3dAndFollowsRigidRotation) {
  const double L = 4.0, m = 12.0, a1 = 0.2, a2 = 0.003;
  const Eigen::Vector3d x1(0, 0, 0), x2(4, 0, 0), vy(0, 1, 1);
  FakeElementContext ctx(3, {x1, x2}, {0, 1});
  auto el = make(ctx, rayleigh_schema(), make_rayleigh,
                 {{"section", num("bar")}, {"mass_per_length", num("12")}, {"a1", num("0.2")},
                  {"a2", num("0.003")}, {"orientation", list({"0", "1", "1"})}});
  const Eigen::Matrix3d R = chord::linear::local_axes_3d(x1, x2, vy);
  const Matrix K = chord::linear::ElasticBeam::global_stiffness(
      chord::linear::local_stiffness_3d(E, G, A, Iy, Iz, J, L), R, 3);
  const Matrix M = cubic_mass_global_3d(m * L, L, Eigen::Vector3d::UnitX());
  const Vector z = Vector::Zero(12);
  chord::ElementResponse r = compute(*el, z, z, Vector::Random(12), z);
  EXPECT_LT(rel_diff(r.damping, a1 * M + a2 * K), 1e-14);

  // A converged rigid rotation ψ about node 1 (increments from the initial state), then the
  // next step's C equals that of the member built in the rotated position and orientation.
  const Eigen::Vector3d psi(0.2, 0.5, -0.4);
  const Vector u = rigid_rotation({x1, x2}, x1, psi, 3);
  compute(*el, u, u, z, z);
  el->commit();
  r = compute(*el, u, z, Vector::Random(12), z);
  const Eigen::Matrix3d Q = rotation_matrix(psi);
  const Eigen::Vector3d qv = Q * vy;
  FakeElementContext turned(3, {x1, x1 + Q * (x2 - x1)}, {0, 1});
  auto fresh = make(turned, rayleigh_schema(), make_rayleigh,
                    {{"section", num("bar")}, {"mass_per_length", num("12")}, {"a1", num("0.2")},
                     {"a2", num("0.003")},
                     {"orientation", list({std::to_string(qv.x()), std::to_string(qv.y()),
                                           std::to_string(qv.z())})}});
  const Matrix expected = compute(*fresh, z, z, Vector::Random(12), z).damping;
  EXPECT_LT(rel_diff(r.damping, expected), 1e-6);  // orientation text has 6 digits
  const Matrix TQ = chord::linear::block_transformation(Q, 4);
  EXPECT_LT(rel_diff(r.damping, TQ * (a1 * M + a2 * K) * TQ.transpose()), 1e-13);

  // A reverted trial leaves the committed axes.
  compute(*el, 2 * u, u, z, z);
  el->revert();
  EXPECT_LT(rel_diff(compute(*el, u, z, z, z).damping, r.damping), 1e-14);
}

TEST(RayleighElement, RejectsIncompleteInput) {
  FakeElementContext c2(2, {{0, 0, 0}, {3, 4, 0}}, {0, 1});
  EXPECT_THROW(make(c2, rayleigh_schema(), make_rayleigh, {{"a1", num("0.1")}}), chord::InputError);
  EXPECT_THROW(make(c2, rayleigh_schema(), make_rayleigh, {{"a2", num("0.1")}}), chord::InputError);
  EXPECT_THROW(make(c2, rayleigh_schema(), make_rayleigh,
                    {{"section", num("bar")}, {"a2", num("0.1")}, {"orientation", list({"0", "0", "1"})}}),
               chord::InputError);
  EXPECT_THROW(make(c2, rayleigh_schema(), make_rayleigh, {{"a2", num("-0.1")}}), chord::InputError);
  // config-format.md's example, exactly as written.
  EXPECT_NO_THROW(make(c2, rayleigh_schema(), make_rayleigh,
                       {{"section", num("bar")}, {"mass_per_length", num("1000")},
                        {"a1", num("0.0")}, {"a2", num("0.0065")}}));
}

TEST(RayleighConstantsHelper, ThesisExample) {
  // Thesis 6.5.3: 5 % critical at ω1 = 15.47 rad/s.
  const RayleighConstants mass = rayleigh_constants(0.05, 15.47, RayleighProportion::mass);
  const RayleighConstants stiff = rayleigh_constants(0.05, 15.47, RayleighProportion::stiffness);
  std::printf("[ measured ] Rayleigh 5 %% at 15.47 rad/s: a1 = %.6f, a2 = %.7f\n", mass.a1, stiff.a2);
  EXPECT_NEAR(mass.a1, 1.547, 1e-12);
  EXPECT_EQ(mass.a2, 0.0);
  EXPECT_NEAR(stiff.a2, 0.006464, 5e-7);
  EXPECT_EQ(stiff.a1, 0.0);
  EXPECT_NEAR(rayleigh_damping_ratio(mass, 15.47), 0.05, 1e-15);
  EXPECT_NEAR(rayleigh_damping_ratio(stiff, 15.47), 0.05, 1e-15);
  // Two frequencies met exactly; the ratio between them is lower (fig. 6.3).
  const RayleighConstants two = rayleigh_constants(0.05, 15.47, 0.02, 60.0);
  EXPECT_NEAR(rayleigh_damping_ratio(two, 15.47), 0.05, 1e-14);
  EXPECT_NEAR(rayleigh_damping_ratio(two, 60.0), 0.02, 1e-14);
  const RayleighConstants same = rayleigh_constants(0.05, 10.0, 0.05, 40.0);
  EXPECT_LT(rayleigh_damping_ratio(same, 20.0), 0.05);
  EXPECT_THROW(rayleigh_constants(0.05, 10.0, 0.05, 10.0), std::invalid_argument);
}

// ----------------------------------------- cantilever with tip mass through the elements

/// Element-level stepping as the dynamic driver does it: global freedoms 3 per node, node 0
/// fixed; residual R = P − Σ_family (w_new F_new + w_old F_old) with the integrator's weights.
struct MiniModel {
  std::vector<std::unique_ptr<chord::Element>> elements;
  int nodes = 2;
  int free_of(int node, int k) const { return node == 0 ? -1 : 3 * (node - 1) + k; }
  Eigen::Index size() const { return 3 * (nodes - 1); }

  struct Sums {
    Vector F, Fd, Fm;
    Matrix K, C, M;
  };
  Sums evaluate(const Vector& U, const Vector& Uc, const Vector& V, const Vector& Acc) {
    const Eigen::Index n = size();
    Sums s{Vector::Zero(n), Vector::Zero(n), Vector::Zero(n),
           Matrix::Zero(n, n), Matrix::Zero(n, n), Matrix::Zero(n, n)};
    for (auto& el : elements) {
      std::vector<int> dofs;
      for (int node : el->nodes())
        for (int k = 0; k < 3; ++k) dofs.push_back(free_of(node, k));
      const auto m = static_cast<Eigen::Index>(dofs.size());
      Vector tot = Vector::Zero(m), inc = Vector::Zero(m), vel = Vector::Zero(m),
             acc = Vector::Zero(m);
      for (Eigen::Index i = 0; i < m; ++i) {
        const int g = dofs[static_cast<std::size_t>(i)];
        if (g < 0) continue;
        tot[i] = U[g];
        inc[i] = U[g] - Uc[g];
        vel[i] = V[g];
        acc[i] = Acc[g];
      }
      const chord::ElementResponse r = compute(*el, tot, inc, vel, acc);
      auto scatter = [&](const Vector& f, const Matrix& k, Vector& F, Matrix& Kg) {
        if (f.size() == 0) return;
        for (Eigen::Index i = 0; i < m; ++i) {
          const int gi = dofs[static_cast<std::size_t>(i)];
          if (gi < 0) continue;
          F[gi] += f[i];
          for (Eigen::Index j = 0; j < m; ++j) {
            const int gj = dofs[static_cast<std::size_t>(j)];
            if (gj >= 0) Kg(gi, gj) += k(i, j);
          }
        }
      };
      scatter(r.force, r.stiffness, s.F, s.K);
      scatter(r.damping_force, r.damping, s.Fd, s.C);
      scatter(r.inertia_force, r.mass, s.Fm, s.M);
    }
    return s;
  }
};

TEST(DynamicElements, CantileverWithTipMassSteadyState) {
  // Thesis 6.5.1: vertical cantilever L = 3 m, 0.1 × 0.1 m, E = 210 GPa, tip mass 1000 kg,
  // P = 1 kN sin(10 t) along x, Δt = 0.009, Newmark (¼, ½); dashpot {c: [1394, 0, 0]}.
  const double L = 3.0, mass = 1000.0, P = 1000.0, W = 10.0, dt = 0.009;
  const double I = 1e-4 / 12.0, k = 3.0 * E * I / (L * L * L), omega = std::sqrt(k / mass);
  const double r = W / omega;
  for (const bool damped : {false, true}) {
    SCOPED_TRACE(damped ? "damped" : "undamped");
    MiniModel model;
    model.elements.push_back(std::make_unique<chord::linear::ElasticBeam>(
        std::vector<int>{0, 1}, 2, chord::linear::local_stiffness_2d(E, 0.01, I, L),
        chord::linear::rotation_2d(0.0, L)));
    FakeElementContext tip(2, {{0, 0, 0}, {0, L, 0}}, {1});
    model.elements.push_back(make(tip, lumped_mass_schema(), make_lumped_mass, {{"mass", num("1000")}}));
    if (damped)
      model.elements.push_back(make(tip, dashpot_schema(), make_dashpot, {{"c", list({"1394", "0", "0"})}}));
    const double xi = damped ? 1394.0 / (2 * mass * omega) : 0.0;
    const double U = P / k / std::hypot(1 - r * r, 2 * xi * r);
    const double phi = std::atan2(2 * xi * r, 1 - r * r);

    const Eigen::Index n = model.size();
    Vector u = Vector::Zero(n), v = Vector::Zero(n), a = Vector::Zero(n);
    if (!damped) {  // on the steady orbit: tip velocity UΩ, the massless rotation consistent
      v[0] = U * W;
      const MiniModel::Sums s0 = model.evaluate(u, u, v, a);
      v[2] = -s0.K(2, 0) / s0.K(2, 2) * v[0];
    }
    Newmark nm(0.25, 0.5);
    double t = 0.0, peak = 0.0, deviation = 0.0;
    const int steps = damped ? 5000 : 2000;
    int max_corrections = 0;
    for (int step = 0; step < steps; ++step) {
      nm.start_step(dt, u, v, a);
      const chord::ResidualWeights w = nm.weights();
      const chord::EffectiveFactors f = nm.factors();
      const MiniModel::Sums old = model.evaluate(u, u, v, a);
      Vector Pv = Vector::Zero(n);
      Pv[0] = P * std::sin(W * (t + w.load_time * dt));
      Vector du = Vector::Zero(n), vt, at;
      int corrections = 0;
      for (; corrections < 6; ++corrections) {
        nm.kinematics(du, vt, at);
        const MiniModel::Sums s = model.evaluate(u + du, u, vt, at);
        const Vector R = Pv - (w.internal_new * s.F + w.internal_old * old.F +
                               w.damping_new * s.Fd + w.damping_old * old.Fd +
                               w.inertia_new * s.Fm + w.inertia_old * old.Fm);
        if (R.norm() <= 1e-10 * P) break;
        const Matrix K_eff = f.stiffness * s.K + f.damping * s.C + f.mass * s.M;
        du += K_eff.lu().solve(R);
      }
      max_corrections = std::max(max_corrections, corrections);
      nm.kinematics(du, vt, at);
      u += du;
      v = vt;
      a = at;
      t += dt;
      for (auto& el : model.elements) el->commit();
      if (damped && t < 40.0) continue;
      peak = std::max(peak, std::abs(u[0]));
      deviation = std::max(deviation, std::abs(u[0] - U * std::sin(W * t - phi)));
    }
    std::printf("[ measured ] cantilever through elements (%s): U = %.6e m, peak %.6e (%+.3f %%), "
                "max |u - u_ss|/U = %.3f %%, corrections per step <= %d\n",
                damped ? "c = 1394" : "undamped", U, peak, 100 * (peak - U) / U,
                100 * deviation / U, max_corrections);
    EXPECT_LE(max_corrections, 1);  // linear: one correction with the exact K_eff
    EXPECT_LT(std::abs(peak - U) / U, 0.01);
    EXPECT_LT(deviation / U, 0.01);
  }
}

}  // namespace
