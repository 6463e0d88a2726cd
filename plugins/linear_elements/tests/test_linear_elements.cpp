// Unit tests of the linear elements (plugins/linear_elements): elastic_beam stiffness in 2D
// and 3D, local axes and transformations, end-force reports, and the two-node spring.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord/errors.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <cmath>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <chord_linear_elements/linear_elements.hpp>
#include <chord_materials/elastic_material.hpp>
#include <chord_sections/section_types.hpp>

namespace {

using chord::Matrix;
using chord::Vector;
using namespace chord::linear;

constexpr double E = 210000.0, G = 81000.0, A = 5380.0, Iy = 1.42e7, Iz = 5.79e7, J = 2.5e5;

double rel_diff(const Matrix& a, const Matrix& b) { return (a - b).norm() / b.norm(); }

/// Displacement vector of rigid motion: translation t plus rotation w about the origin.
Vector rigid_motion(const std::vector<Eigen::Vector3d>& x, const Eigen::Vector3d& t,
                    const Eigen::Vector3d& w) {
  Vector u(6 * static_cast<Eigen::Index>(x.size()));
  for (std::size_t n = 0; n < x.size(); ++n) {
    const auto i = 6 * static_cast<Eigen::Index>(n);
    u.segment<3>(i) = t + w.cross(x[n]);
    u.segment<3>(i + 3) = w;
  }
  return u;
}

/// Solve K u = f with the freedoms `fixed` removed (zero displacement there).
Vector solve_restrained(const Matrix& K, const Vector& f, const std::vector<int>& fixed) {
  std::vector<int> free;
  for (int i = 0; i < K.rows(); ++i)
    if (std::find(fixed.begin(), fixed.end(), i) == fixed.end()) free.push_back(i);
  const auto n = static_cast<Eigen::Index>(free.size());
  Matrix Kff(n, n);
  Vector ff(n);
  for (Eigen::Index a = 0; a < n; ++a) {
    ff[a] = f[free[static_cast<std::size_t>(a)]];
    for (Eigen::Index b = 0; b < n; ++b)
      Kff(a, b) = K(free[static_cast<std::size_t>(a)], free[static_cast<std::size_t>(b)]);
  }
  const Vector uf = Kff.ldlt().solve(ff);
  Vector u = Vector::Zero(K.rows());
  for (Eigen::Index a = 0; a < n; ++a) u[free[static_cast<std::size_t>(a)]] = uf[a];
  return u;
}

Eigen::Matrix3d rotation(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// ------------------------------------------------------------------------------------ 2D

TEST(ElasticBeam2d, LocalStiffnessIsTextbook) {
  const double L = 3000.0, I = Iz;
  const double a = E * A / L, b = 12 * E * I / (L * L * L), c = 6 * E * I / (L * L),
               d = 4 * E * I / L, e = 2 * E * I / L;
  Matrix6d k;
  k << a, 0, 0, -a, 0, 0,   //
      0, b, c, 0, -b, c,    //
      0, c, d, 0, -c, e,    //
      -a, 0, 0, a, 0, 0,    //
      0, -b, -c, 0, b, -c,  //
      0, c, e, 0, -c, d;
  const Matrix6d got = local_stiffness_2d(E, A, I, L);
  EXPECT_LE((got - k).cwiseAbs().maxCoeff(), 1e-12 * k.cwiseAbs().maxCoeff());
}

TEST(ElasticBeam2d, InclinedGlobalStiffnessIsTextbook) {
  // Member at 30 degrees, L = 4: the explicit global matrix of any frame-analysis text.
  const double L = 4.0, I = 3.0, EA = 2.0e3, th = std::numbers::pi / 6;
  const double c = std::cos(th), s = std::sin(th);
  const double l = EA / L, m = 12 * 1.0 * I / (L * L * L), n = 6 * 1.0 * I / (L * L),
               p = 4 * 1.0 * I / L, q = 2 * 1.0 * I / L;
  const double xx = l * c * c + m * s * s, yy = l * s * s + m * c * c, xy = (l - m) * c * s;
  Matrix6d K;
  K << xx, xy, -n * s, -xx, -xy, -n * s,   //
      xy, yy, n * c, -xy, -yy, n * c,      //
      -n * s, n * c, p, n * s, -n * c, q,  //
      -xx, -xy, n * s, xx, xy, n * s,      //
      -xy, -yy, -n * c, xy, yy, -n * c,    //
      -n * s, n * c, q, n * s, -n * c, p;
  const Matrix Kg = ElasticBeam::global_stiffness(local_stiffness_2d(1.0, EA, I, L),
                                                  rotation_2d(L * c, L * s), 2);
  EXPECT_LE(rel_diff(Kg, K), 1e-14);
  EXPECT_LE((Kg - Kg.transpose()).norm(), 1e-14 * Kg.norm());
}

TEST(ElasticBeam2d, RigidBodyModesAndRank) {
  const double L = 5.0;
  const Matrix K =
      ElasticBeam::global_stiffness(local_stiffness_2d(E, A, Iz, L), rotation_2d(3.0, 4.0), 2);
  // Translations and a rotation about node 1 (node 2 at (3, 4)).
  Vector tx(6), ty(6), rz(6);
  tx << 1, 0, 0, 1, 0, 0;
  ty << 0, 1, 0, 0, 1, 0;
  rz << 0, 0, 1, -4, 3, 1;
  for (const Vector& u : {tx, ty, rz}) EXPECT_LE((K * u).norm(), 1e-9 * K.norm() * u.norm());
  Eigen::SelfAdjointEigenSolver<Matrix> eig(K);
  const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
  EXPECT_LE(std::abs(eig.eigenvalues()[2]), 1e-9 * top);
  EXPECT_GE(eig.eigenvalues()[3], 1e-9 * top);
}

// ------------------------------------------------------------------------------------ 3D

TEST(ElasticBeam3d, LocalStiffnessEntries) {
  const double L = 2500.0;
  const Matrix12d k = local_stiffness_3d(E, G, A, Iy, Iz, J, L);
  EXPECT_LE((k - k.transpose()).norm(), 1e-15 * k.norm());
  const double L2 = L * L, L3 = L2 * L;
  // (row, col, value) of the textbook matrix (e.g. Przemieniecki; McGuire et al., Matrix
  // Structural Analysis, eq. 4.34): axial, torsion, bending x-y (Iz), bending x-z (Iy).
  const struct {
    int r, c;
    double v;
  } entries[] = {{0, 0, E * A / L},
                 {0, 6, -E * A / L},
                 {3, 3, G * J / L},
                 {3, 9, -G * J / L},
                 {1, 1, 12 * E * Iz / L3},
                 {1, 5, 6 * E * Iz / L2},
                 {1, 7, -12 * E * Iz / L3},
                 {1, 11, 6 * E * Iz / L2},
                 {5, 5, 4 * E * Iz / L},
                 {5, 11, 2 * E * Iz / L},
                 {7, 11, -6 * E * Iz / L2},
                 {2, 2, 12 * E * Iy / L3},
                 {2, 4, -6 * E * Iy / L2},
                 {2, 8, -12 * E * Iy / L3},
                 {2, 10, -6 * E * Iy / L2},
                 {4, 4, 4 * E * Iy / L},
                 {4, 10, 2 * E * Iy / L},
                 {8, 10, 6 * E * Iy / L2},
                 {4, 8, 6 * E * Iy / L2},
                 {0, 1, 0.0},
                 {1, 2, 0.0},
                 {3, 4, 0.0},
                 {4, 5, 0.0}};
  for (const auto& e : entries)
    EXPECT_NEAR(k(e.r, e.c), e.v, 1e-12 * k.cwiseAbs().maxCoeff()) << e.r << "," << e.c;
}

TEST(ElasticBeam3d, DefaultLocalAxes) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  const auto X = Eigen::Vector3d::UnitX(), Y = Eigen::Vector3d::UnitY(),
             Z = Eigen::Vector3d::UnitZ();
  // Along X: y = +Z (vertical plane through the member), z = x × Z = −Y.
  Eigen::Matrix3d R = local_axes_3d(o, 2 * X);
  EXPECT_LE((R.row(1).transpose() - Z).norm(), 1e-15);
  EXPECT_LE((R.row(2).transpose() + Y).norm(), 1e-15);
  // Along Y: y = +Z, z = +X.
  R = local_axes_3d(o, 3 * Y);
  EXPECT_LE((R.row(1).transpose() - Z).norm(), 1e-15);
  EXPECT_LE((R.row(2).transpose() - X).norm(), 1e-15);
  // Vertical members (either way up): y = +X.
  R = local_axes_3d(o, 4 * Z);
  EXPECT_LE((R.row(1).transpose() - X).norm(), 1e-15);
  EXPECT_LE((R.row(2).transpose() - Y).norm(), 1e-15);
  R = local_axes_3d(4 * Z, o);
  EXPECT_LE((R.row(1).transpose() - X).norm(), 1e-15);
  // Inclined: orthonormal, right-handed, y points up, z horizontal.
  R = local_axes_3d(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(4, -2, 8));
  EXPECT_LE((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-15);
  EXPECT_GT(R(1, 2), 0.0);
  EXPECT_NEAR(R(2, 2), 0.0, 1e-15);
}

TEST(ElasticBeam3d, OrientationVector) {
  const Eigen::Vector3d x1(1, 2, 3), x2(4, -2, 8), v(0.3, 1.0, -0.2);
  const Eigen::Matrix3d R = local_axes_3d(x1, x2, v);
  EXPECT_LE((R * R.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(R.row(2).dot(v), 0.0, 1e-15);  // v in the local x-y plane
  EXPECT_GT(R.row(1).dot(v), 0.0);           // on the +y side
  // The length of v does not matter.
  EXPECT_LE((local_axes_3d(x1, x2, 7.0 * v) - R).norm(), 1e-15);
  // Parallel (either sense) or zero: rejected.
  EXPECT_THROW(local_axes_3d(x1, x2, Eigen::Vector3d(x2 - x1)), std::invalid_argument);
  EXPECT_THROW(local_axes_3d(x1, x2, Eigen::Vector3d(x1 - x2)), std::invalid_argument);
  EXPECT_THROW(local_axes_3d(x1, x2, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_THROW(local_axes_3d(x1, x1, v), std::invalid_argument);
}

TEST(ElasticBeam3d, SymmetricWithSixRigidBodyModes) {
  const Eigen::Vector3d x1(1, 2, 3), x2(4, -2, 8);
  const Eigen::Vector3d v(0.3, 1.0, -0.2);
  const double L = (x2 - x1).norm();
  const Matrix K = ElasticBeam::global_stiffness(local_stiffness_3d(E, G, A, Iy, Iz, J, L),
                                                 local_axes_3d(x1, x2, v), 3);
  EXPECT_LE((K - K.transpose()).norm(), 1e-14 * K.norm());
  for (int i = 0; i < 3; ++i) {
    const Vector t = rigid_motion({x1, x2}, Eigen::Vector3d::Unit(i), Eigen::Vector3d::Zero());
    const Vector w = rigid_motion({x1, x2}, Eigen::Vector3d::Zero(), Eigen::Vector3d::Unit(i));
    EXPECT_LE((K * t).norm(), 1e-9 * K.norm() * t.norm()) << "translation " << i;
    EXPECT_LE((K * w).norm(), 1e-9 * K.norm() * w.norm()) << "rotation " << i;
  }
  // Exactly six zero eigenvalues; the other six are positive.
  Eigen::SelfAdjointEigenSolver<Matrix> eig(K);
  const double top = eig.eigenvalues().cwiseAbs().maxCoeff();
  for (int i = 0; i < 6; ++i) EXPECT_LE(std::abs(eig.eigenvalues()[i]), 1e-9 * top);
  for (int i = 6; i < 12; ++i) EXPECT_GT(eig.eigenvalues()[i], 1e-12 * top);
}

TEST(ElasticBeam3d, RotatedMemberTransformsAsTensor) {
  // A member along global x with local y = global y: global = local matrix.
  const double L = 3.5;
  const Eigen::Vector3d x1 = Eigen::Vector3d::Zero(), x2(L, 0, 0), v = Eigen::Vector3d::UnitY();
  const Matrix12d k = local_stiffness_3d(E, G, A, Iy, Iz, J, L);
  const Matrix K0 = ElasticBeam::global_stiffness(k, local_axes_3d(x1, x2, v), 3);
  EXPECT_LE(rel_diff(K0, k), 1e-15);
  // The same member and orientation rotated by Q: K = Q~ K0 Q~ᵀ, Q~ = diag(Q, Q, Q, Q).
  for (const auto& [axis, angle] : std::vector<std::pair<Eigen::Vector3d, double>>{
           {{1, 2, 3}, 0.7}, {{0, 0, 1}, std::numbers::pi / 3}, {{-1, 0.5, 0.2}, 2.4}}) {
    const Eigen::Matrix3d Q = rotation(axis, angle);
    const Eigen::Vector3d shift(10, -3, 7);  // translation does not matter
    const Eigen::Matrix3d R = local_axes_3d(Q * x1 + shift, Q * x2 + shift, Q * v);
    EXPECT_LE((R - Q.transpose()).norm(), 1e-14);
    const Matrix K = ElasticBeam::global_stiffness(k, R, 3);
    const Matrix Qt = block_transformation(Q, 4);
    EXPECT_LE(rel_diff(K, Qt * K0 * Qt.transpose()), 1e-13);
  }
}

TEST(ElasticBeam3d, CantileverClosedForms) {
  // Cantilever along an inclined axis: tip loads in local axes give Euler-Bernoulli answers.
  const Eigen::Vector3d x1(0.5, -1, 2), x2(2.5, 3, 6);
  const double L = (x2 - x1).norm();
  const Eigen::Matrix3d R = local_axes_3d(x1, x2, Eigen::Vector3d(1, 1, 0));
  const Matrix K = ElasticBeam::global_stiffness(local_stiffness_3d(E, G, A, Iy, Iz, J, L), R, 3);
  const std::vector<int> fixed = {0, 1, 2, 3, 4, 5};
  const auto tip = [&](int local, double value) {  // load on local freedom of node 2
    Vector f = Vector::Zero(12);
    const int block = local < 3 ? 6 : 9;
    f.segment<3>(block) = R.row(local % 3).transpose() * value;
    const Vector u = solve_restrained(K, f, fixed);
    Vector ul(6);
    ul << R * u.segment<3>(6), R * u.segment<3>(9);
    return ul;  // local (u, v, w, θx, θy, θz) at the tip
  };
  const double P = 1234.0, M = 5.6e4;
  Vector u = tip(0, P);
  EXPECT_NEAR(u[0], P * L / (E * A), 1e-12 * P * L / (E * A));
  u = tip(1, P);  // y: v = PL³/3EIz, θz = PL²/2EIz
  EXPECT_NEAR(u[1], P * L * L * L / (3 * E * Iz), 1e-9 * std::abs(u[1]));
  EXPECT_NEAR(u[5], P * L * L / (2 * E * Iz), 1e-9 * std::abs(u[5]));
  u = tip(2, P);  // z: w = PL³/3EIy, θy = −PL²/2EIy
  EXPECT_NEAR(u[2], P * L * L * L / (3 * E * Iy), 1e-9 * std::abs(u[2]));
  EXPECT_NEAR(u[4], -P * L * L / (2 * E * Iy), 1e-9 * std::abs(u[4]));
  u = tip(3, M);  // torque: θx = TL/GJ
  EXPECT_NEAR(u[3], M * L / (G * J), 1e-9 * std::abs(u[3]));
  u = tip(4, M);  // My: θy = ML/EIy, w = −ML²/2EIy
  EXPECT_NEAR(u[4], M * L / (E * Iy), 1e-9 * std::abs(u[4]));
  EXPECT_NEAR(u[2], -M * L * L / (2 * E * Iy), 1e-9 * std::abs(u[2]));
  u = tip(5, M);  // Mz: θz = ML/EIz, v = ML²/2EIz
  EXPECT_NEAR(u[5], M * L / (E * Iz), 1e-9 * std::abs(u[5]));
  EXPECT_NEAR(u[1], M * L * L / (2 * E * Iz), 1e-9 * std::abs(u[1]));
}

// ----------------------------------------------------------------------- through factories

chord::SourceMark here() { return {"test.yaml", 12, 7}; }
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
    chord::ElasticResultants r{E, G, A, Iy, Iz, J};
    sections_["beam"] = std::make_unique<chord::sections::ElasticSection>(r, nullptr);
    chord::ElasticResultants flat{E, G, A, 0.0, Iz, 0.0};
    sections_["flat"] = std::make_unique<chord::sections::ElasticSection>(flat, nullptr);
  }
  int dimension() const override { return dimension_; }
  const std::vector<int>& nodes() const override { return nodes_; }
  Eigen::Vector3d coordinates(int node) const override {
    return coordinates_.at(static_cast<std::size_t>(node));
  }
  /// Node ids are index + 1 in this fake model.
  int node_parameter(const chord::ParamSet& params, const std::string& name) const override {
    return static_cast<int>(params.integer(name)) - 1;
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

std::unique_ptr<chord::Element> make_beam(const FakeElementContext& ctx,
                                          std::vector<std::pair<std::string, chord::Value>> e) {
  return make_elastic_beam(ctx, chord::validate(elastic_beam_schema(), "element 1",
                                                chord::Value::map(std::move(e), here())));
}

TEST(ElasticBeamElement, Cantilever2dForcesAndReport) {
  // Cantilever along y (a column), tip load P in −x: tip sway PL³/3EI, local end forces.
  const double L = 2000.0, P = 1500.0;
  FakeElementContext ctx(2, {{0, 0, 0}, {0, L, 0}}, {0, 1});
  auto beam = make_beam(ctx, {{"section", num("flat")}});
  EXPECT_EQ(beam->nodes(), (std::vector<int>{0, 1}));
  const Vector zero = Vector::Zero(6);
  chord::ElementResponse resp;
  beam->compute({zero, zero, nullptr, true}, resp);
  ASSERT_EQ(resp.stiffness.rows(), 6);
  Vector f = Vector::Zero(6);
  f[3] = -P;
  const Vector u = solve_restrained(resp.stiffness, f, {0, 1, 2});
  EXPECT_NEAR(u[3], -P * L * L * L / (3 * E * Iz), 1e-9 * std::abs(u[3]));
  EXPECT_NEAR(u[5], P * L * L / (2 * E * Iz), 1e-9 * std::abs(u[5]));

  // Forces are K·total; the report shows committed state only.
  beam->compute({u, u, nullptr, false}, resp);
  EXPECT_LE((resp.force.tail<3>() - f.tail<3>()).norm(), 1e-9 * P);
  for (const auto& [name, value] : beam->report()) EXPECT_EQ(value, 0.0) << name;
  beam->commit();
  const chord::ElementReport rep = beam->report();
  ASSERT_EQ(rep.size(), 6u);
  std::map<std::string, double> r(rep.begin(), rep.end());
  // Local y = −global x for a member along +y: the load −P x is +P along local y.
  EXPECT_NEAR(r["N1"], 0.0, 1e-9 * P);
  EXPECT_NEAR(r["V2"], P, 1e-9 * P);
  EXPECT_NEAR(r["M2"], 0.0, 1e-9 * P * L);
  EXPECT_NEAR(r["V1"], -P, 1e-9 * P);
  EXPECT_NEAR(r["M1"], -P * L, 1e-9 * P * L);
  // Revert goes back to the committed state.
  beam->compute({zero, zero, nullptr, false}, resp);
  beam->revert();
  const chord::ElementReport after = beam->report();
  const std::map<std::string, double> r_after(after.begin(), after.end());
  EXPECT_NEAR(r_after.at("V2"), P, 1e-9 * P);
}

TEST(ElasticBeamElement, AxialReportSign) {
  const double L = 3.0;
  FakeElementContext ctx(2, {{0, 0, 0}, {L * 0.6, L * 0.8, 0}}, {0, 1});
  auto beam = make_beam(ctx, {{"section", num("flat")}});
  Vector u = Vector::Zero(6);
  const double stretch = 1e-3;
  u[3] = 0.6 * stretch;
  u[4] = 0.8 * stretch;
  chord::ElementResponse resp;
  beam->compute({u, u, nullptr, true}, resp);
  beam->commit();
  const chord::ElementReport rep = beam->report();
  std::map<std::string, double> r(rep.begin(), rep.end());
  const double T = E * A * stretch / L;  // tension: N1 = −T, N2 = +T
  EXPECT_NEAR(r["N1"], -T, 1e-9 * T);
  EXPECT_NEAR(r["N2"], T, 1e-9 * T);
  EXPECT_NEAR(r["V1"], 0.0, 1e-9 * T);
}

TEST(ElasticBeamElement, Orientation3d) {
  FakeElementContext ctx(3, {{0, 0, 0}, {4, 0, 0}, {1, 0, 5}}, {0, 1});
  // Default: local y = +Z; orientation [0, 0, 1] and orient_node 3 (at (1, 0, 5)) agree.
  auto def = make_beam(ctx, {{"section", num("beam")}});
  auto vec = make_beam(ctx, {{"section", num("beam")}, {"orientation", list({"0", "0", "1"})}});
  auto node = make_beam(ctx, {{"section", num("beam")}, {"orient_node", num("3")}});
  const Vector zero = Vector::Zero(12);
  chord::ElementResponse a, b, c;
  def->compute({zero, zero, nullptr, true}, a);
  vec->compute({zero, zero, nullptr, true}, b);
  node->compute({zero, zero, nullptr, true}, c);
  EXPECT_LE(rel_diff(b.stiffness, a.stiffness), 1e-15);
  EXPECT_LE(rel_diff(c.stiffness, a.stiffness), 1e-15);
  ASSERT_EQ(def->report().size(), 12u);
  EXPECT_EQ(def->report()[3].first, "T1");

  // Rejected: orientation parallel to the member, both keys, wrong length, 2D use,
  // a section without Iy/J.
  try {
    make_beam(ctx, {{"section", num("beam")}, {"orientation", list({"-2", "0", "0"})}});
    FAIL();
  } catch (const chord::InputError& e) {
    EXPECT_EQ(e.entity(), "element 1");
    EXPECT_NE(e.detail().find("orientation"), std::string::npos);
    EXPECT_NE(e.detail().find("parallel"), std::string::npos);
  }
  FakeElementContext along(3, {{0, 0, 0}, {4, 0, 0}, {9, 0, 0}}, {0, 1});
  EXPECT_THROW(make_beam(along, {{"section", num("beam")}, {"orient_node", num("3")}}),
               chord::InputError);
  EXPECT_THROW(make_beam(ctx, {{"section", num("beam")},
                               {"orientation", list({"0", "0", "1"})},
                               {"orient_node", num("3")}}),
               chord::InputError);
  EXPECT_THROW(make_beam(ctx, {{"section", num("beam")}, {"orientation", list({"0", "1"})}}),
               chord::InputError);
  EXPECT_THROW(make_beam(ctx, {{"section", num("flat")}}), chord::InputError);
  FakeElementContext plane(2, {{0, 0, 0}, {4, 0, 0}}, {0, 1});
  EXPECT_THROW(make_beam(plane, {{"section", num("beam")}, {"orientation", list({"0", "0", "1"})}}),
               chord::InputError);
}

TEST(ElasticBeamElement, IncrementsAccumulateWhenNoTotal) {
  // A kernel that passes only increments (size-0 total) still gets K·(committed + increment).
  FakeElementContext ctx(2, {{0, 0, 0}, {3, 0, 0}}, {0, 1});
  auto beam = make_beam(ctx, {{"section", num("flat")}});
  Vector du = Vector::Zero(6);
  du[4] = 1e-3;
  const Vector none(0);
  chord::ElementResponse r1, r2;
  beam->compute({none, du, nullptr, true}, r1);
  beam->commit();
  beam->compute({none, du, nullptr, true}, r2);
  EXPECT_LE((r2.force - 2.0 * r1.force).norm(), 1e-12 * r1.force.norm());
}

// -------------------------------------------------------------------------------- spring

TEST(SpringElement, ForcesStiffnessReport2d) {
  FakeElementContext ctx(2, {{0, 0, 0}, {0, 0, 0}}, {0, 1});  // coincident nodes are fine
  auto spring = make_spring(
      ctx, chord::validate(spring_schema(), "element 2",
                           chord::Value::map({{"k", list({"100", "200", "3000"})}}, here())));
  Vector u(6);
  u << 0.1, 0.2, 0.3, 0.5, -0.1, 0.0;
  chord::ElementResponse resp;
  spring->compute({u, u, nullptr, true}, resp);
  Vector expected(6);
  expected << 100 * (0.1 - 0.5), 200 * (0.2 + 0.1), 3000 * 0.3, 0, 0, 0;
  expected.tail<3>() = -expected.head<3>();
  EXPECT_LE((resp.force - expected).norm(), 1e-12 * expected.norm());
  EXPECT_LE((resp.stiffness - resp.stiffness.transpose()).norm(), 0.0);
  EXPECT_EQ(resp.stiffness(0, 3), -100.0);
  EXPECT_EQ(resp.stiffness(2, 2), 3000.0);
  EXPECT_EQ(resp.stiffness(0, 1), 0.0);
  spring->commit();
  const chord::ElementReport rep = spring->report();
  ASSERT_EQ(rep.size(), 3u);
  EXPECT_EQ(rep[0].first, "f_ux");
  EXPECT_DOUBLE_EQ(rep[0].second, 100 * (0.5 - 0.1));  // k (u2 − u1)
  EXPECT_DOUBLE_EQ(rep[2].second, -3000 * 0.3);
}

TEST(SpringElement, Checks3d) {
  FakeElementContext ctx(3, {{0, 0, 0}, {1, 0, 0}}, {0, 1});
  const auto make = [&](const std::vector<std::string>& k) {
    return make_spring(ctx, chord::validate(spring_schema(), "element 2",
                                            chord::Value::map({{"k", list(k)}}, here())));
  };
  auto s = make({"1", "2", "3", "4", "5", "6"});
  chord::ElementResponse resp;
  const Vector u = Vector::LinSpaced(12, 0.0, 1.1);
  s->compute({u, u, nullptr, true}, resp);
  EXPECT_EQ(resp.stiffness.rows(), 12);
  EXPECT_DOUBLE_EQ(resp.force[5], 6.0 * (u[5] - u[11]));
  EXPECT_THROW(make({"1", "2", "3"}), chord::InputError);                  // 2D count in 3D
  EXPECT_THROW(make({"1", "2", "3", "4", "5", "-6"}), chord::InputError);  // negative
}

}  // namespace
