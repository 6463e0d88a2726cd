// The 3D cubic chord law (cubic3d.hpp) and the 3D element template (beam_element3d.hpp):
// cubic stiffness at F = 0, in-plane agreement with the 2D cubic, forces as the gradient of
// the energy and the tangent as its Hessian, and the wrapped element's global tangent against
// finite differences of its forces through committed large-rotation steps.

#include <chord/element.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/cubic3d.hpp>
#include <chord_beam/quartic3d.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

namespace {

using chord::beam::BeamElement3d;
using chord::beam::BeamSection3d;
using chord::beam::Chord3d;
using chord::beam::Chord3dIndex;
using chord::beam::ChordResponse3d;
using chord::beam::Cubic2d;
using chord::beam::Cubic3d;
using chord::beam::Matrix12d;
using chord::beam::Matrix6d;
using chord::beam::Quartic3d;
using chord::beam::Vector12d;
using chord::beam::Vector6d;
using Eigen::Vector3d;

constexpr int kY1 = Chord3dIndex::theta1y, kZ1 = Chord3dIndex::theta1z;
constexpr int kY2 = Chord3dIndex::theta2y, kZ2 = Chord3dIndex::theta2z;
constexpr int kD = Chord3dIndex::delta, kT = Chord3dIndex::twist;

const BeamSection3d kSection{120.0, 1.7, 2.9, 1.3};  // EA, EIy, EIz, GJ

double rel_err(const Eigen::MatrixXd& a, const Eigen::MatrixXd& ref) {
  return (a - ref).norm() / std::max(ref.norm(), 1e-300);
}

TEST(Cubic3d, StiffnessAtZeroAxialForce) {
  const double L = 2.5;
  const Cubic3d law(kSection, L);
  const Matrix6d k = law.compute(Vector6d::Zero()).tangent;
  // x–y plane with E·Iz, x–z plane with E·Iy: 4EI/L, 2EI/L; EA/L; GJ/L; planes uncoupled.
  EXPECT_NEAR(k(kY1, kY1), 4 * kSection.EIz / L, 1e-14);
  EXPECT_NEAR(k(kY1, kY2), 2 * kSection.EIz / L, 1e-14);
  EXPECT_NEAR(k(kZ2, kZ2), 4 * kSection.EIy / L, 1e-14);
  EXPECT_NEAR(k(kZ1, kZ2), 2 * kSection.EIy / L, 1e-14);
  EXPECT_NEAR(k(kD, kD), kSection.EA / L, 1e-13);
  EXPECT_NEAR(k(kT, kT), kSection.GJ / L, 1e-14);
  EXPECT_EQ(k(kY1, kZ1), 0.0);
  EXPECT_EQ(k(kY2, kZ2), 0.0);
  EXPECT_THROW(Cubic3d({1.0, 0.0, 1.0, 1.0}, 1.0), std::invalid_argument);
}

TEST(Cubic3d, BendingInOnePlaneEqualsCubic2d) {
  const double L = 3.0;
  const Cubic3d law(kSection, L);
  const Cubic2d y({kSection.EA, kSection.EIz}, L), z({kSection.EA, kSection.EIy}, L);
  const Eigen::Vector3d q2(0.07, -0.04, 0.01);
  for (int plane = 0; plane < 2; ++plane) {
    Vector6d q = Vector6d::Zero();
    q(plane == 0 ? kY1 : kZ1) = q2(0);
    q(plane == 0 ? kY2 : kZ2) = q2(1);
    q(kD) = q2(2);
    const ChordResponse3d r = law.compute(q);
    const chord::beam::ChordResponse2d r2 = (plane == 0 ? y : z).compute(q2);
    const int i1 = plane == 0 ? kY1 : kZ1, i2 = plane == 0 ? kY2 : kZ2;
    const int idx[3] = {i1, i2, kD};
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(r.force(idx[a]), r2.force(a), 1e-13 * r2.force.norm());
      for (int b = 0; b < 3; ++b)
        EXPECT_NEAR(r.tangent(idx[a], idx[b]), r2.tangent(a, b), 1e-13 * r2.tangent.norm());
    }
  }
}

TEST(Cubic3d, ForcesAreTheGradientOfTheEnergyAndTangentItsHessian) {
  const double L = 2.0;
  const Cubic3d law(kSection, L);
  auto energy = [&](const Vector6d& q) {
    const double e = law.axial_strain(q);
    const double y = q(kY1) * q(kY1) + q(kY1) * q(kY2) + q(kY2) * q(kY2);
    const double z = q(kZ1) * q(kZ1) + q(kZ1) * q(kZ2) + q(kZ2) * q(kZ2);
    return 0.5 * kSection.EA * L * e * e + 2 * kSection.EIz / L * y + 2 * kSection.EIy / L * z +
           0.5 * kSection.GJ / L * q(kT) * q(kT);
  };
  Vector6d q;
  q << 0.09, -0.05, -0.03, 0.08, 0.004, 0.12;
  const ChordResponse3d r = law.compute(q);
  Vector6d g;
  Matrix6d k;
  for (int j = 0; j < 6; ++j) {
    const double h = 1e-6;
    Vector6d qp = q, qm = q;
    qp(j) += h;
    qm(j) -= h;
    g(j) = (energy(qp) - energy(qm)) / (2 * h);
    k.col(j) = (law.compute(qp, false).force - law.compute(qm, false).force) / (2 * h);
  }
  EXPECT_LT(rel_err(r.force, g), 1e-8);
  EXPECT_LT(rel_err(r.tangent, k), 1e-8);
  EXPECT_LT(rel_err(r.tangent, r.tangent.transpose()), 1e-15);
}

// --- The element template -------------------------------------------------------------

Vector3d random_vector(std::mt19937& rng, double scale) {
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  return scale * Vector3d(d(rng), d(rng), d(rng));
}

/// A rigid motion of the committed chord by rotation w and translation p, plus deformation.
Vector12d random_increment(std::mt19937& rng, const Chord3d& c, double rot, double def) {
  const double L = c.initial_length();
  const Vector3d w = random_vector(rng, rot), p = random_vector(rng, 0.3 * L);
  Vector12d u;
  u << p, w,
      p + (chord::beam::rotation_matrix(w) - Eigen::Matrix3d::Identity()) * c.committed_chord(), w;
  for (int e = 0; e < 2; ++e) {
    u.segment<3>(6 * e) += random_vector(rng, 0.2 * def * L);
    u.segment<3>(6 * e + 3) += random_vector(rng, def);
  }
  return u;
}

/// The element's response through the chord::Element interface.
chord::ElementResponse respond(chord::Element& e, const Vector12d& u, bool tangent) {
  const Eigen::VectorXd total = Eigen::VectorXd::Zero(12), increment = u;
  chord::ElementResponse r;
  e.compute(chord::ElementTrial{total, increment, nullptr, tangent}, r);
  return r;
}

template <class Local>
double global_tangent_error(BeamElement3d<Local> element, std::mt19937& rng) {
  // Two committed large-rotation steps, then a trial; tangent against central differences.
  for (int s = 0; s < 2; ++s) {
    respond(element, random_increment(rng, element.chord(), 1.2, 0.05), false);
    element.commit();
  }
  const Vector12d u = random_increment(rng, element.chord(), 0.8, 0.05);
  const chord::ElementResponse r = respond(element, u, true);
  const double L = element.chord().initial_length();
  Matrix12d fd;
  for (int j = 0; j < 12; ++j) {
    const double h = (j % 6 < 3 ? L : 1.0) * 1e-5;
    Vector12d up = u, um = u;
    up(j) += h;
    um(j) -= h;
    fd.col(j) = (respond(element, up, false).force - respond(element, um, false).force) / (2 * h);
  }
  element.revert();
  return rel_err(r.stiffness, fd);
}

TEST(BeamElement3d, GlobalTangentMatchesFiniteDifferencesThroughCommittedSteps) {
  std::mt19937 rng(7);
  double worst_cubic = 0.0, worst_quartic = 0.0;
  for (int trial = 0; trial < 6; ++trial) {
    const Vector3d x1 = random_vector(rng, 2.0), x2 = x1 + Vector3d(2.5, 0.7, -0.4);
    const Chord3d chord(x1, x2, Vector3d(0.1, 0.2, 1.0));
    const double L = chord.initial_length();
    worst_cubic = std::max(
        worst_cubic,
        global_tangent_error(BeamElement3d<Cubic3d>({0, 1}, chord, Cubic3d(kSection, L)), rng));
    const auto imperfection =
        chord::beam::quartic3d_imperfection(L, {0.01 * L, 0.015 * L, 0.01 * L}, {0, 0.005 * L, 0});
    worst_quartic = std::max(
        worst_quartic,
        global_tangent_error(
            BeamElement3d<Quartic3d>({0, 1}, chord, Quartic3d(kSection, L, imperfection)), rng));
  }
  std::printf("3D element template, global tangent vs FD: cubic %.2e, quartic %.2e\n", worst_cubic,
              worst_quartic);
  EXPECT_LT(worst_cubic, 1e-6);
  EXPECT_LT(worst_quartic, 1e-6);
}

TEST(BeamElement3d, CommitRevertAndReport) {
  const Chord3d chord(Vector3d(0, 0, 0), Vector3d(2, 0, 0), Vector3d(0, 0, 1));
  BeamElement3d<Quartic3d> e({3, 4}, chord, Quartic3d(kSection, 2.0));
  EXPECT_EQ(e.nodes(), (std::vector<int>{3, 4}));
  Vector12d u = Vector12d::Zero();
  u(8) = 0.02;  // end 2 up along z: bending in the local x–y plane (local y = Z)
  const Eigen::VectorXd first = respond(e, u, true).force;
  e.commit();
  const Vector6d q = e.committed_chord_displacement();
  EXPECT_NEAR(q(kY1), -std::atan(0.01), 1e-12);
  // A trial that is reverted leaves the committed state; a zero increment then gives the
  // committed forces again.
  respond(e, 5.0 * u, false);
  e.revert();
  EXPECT_LT((respond(e, Vector12d::Zero(), false).force - first).norm(), 1e-12 * first.norm());
  const chord::ElementReport report = e.report();
  ASSERT_EQ(report.size(), 6u + 2u + 12u);  // chord forces, ty tz, global end forces
  EXPECT_EQ(report[0].first, "M1y");
  EXPECT_EQ(report[6].first, "ty");
  EXPECT_EQ(report[8].first, "Fx1");
  EXPECT_EQ(report[19].first, "Mz2");
  EXPECT_NEAR(report[10].second, first(2), 1e-12 * first.norm());  // Fz1
  // Wrong number of freedoms (a 2D trial) is a SolutionError, not a crash.
  const Eigen::VectorXd six = Eigen::VectorXd::Zero(6);
  chord::ElementResponse r;
  EXPECT_THROW(e.compute(chord::ElementTrial{six, six, nullptr, true}, r), chord::SolutionError);
}

}  // namespace

// The drawn shape of a 3D cubic (Element::deflected_shape): per local plane the cubic of
// eq. 3.33 along local y and z. Chord along X, local y = Y; end rotations ±a about Z give
// θ1y = a, θ2y = −a (v = a·L/4 at mid-span, towards +Y); end rotations ±b about Y give
// θ1z = −b, θ2z = b (w = −b·L/4, towards −Z). Rotations of 1e-3 make the exact (Rodrigues)
// chord angles differ from a, b by O(a³): tolerance 1e-6 relative.
TEST(BeamElement3d, DeflectedShapeFollowsBothLocalPlanes) {
  const double L = 2.0, a = 1e-3, b = 2e-3;
  const Chord3d chord(Vector3d(0, 0, 0), Vector3d(L, 0, 0), Vector3d(0, 1, 0));
  BeamElement3d<Cubic3d> e({0, 1}, chord, Cubic3d(kSection, L));
  Vector12d u = Vector12d::Zero();
  u(5) = a;    // rz1
  u(11) = -a;  // rz2
  u(4) = b;    // ry1
  u(10) = -b;  // ry2
  respond(e, u, false);
  e.commit();
  const std::vector<Vector3d> points = e.deflected_shape(Vector3d::Zero(), 2);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_NEAR((points[0] - Vector3d::Zero()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((points[2] - Vector3d(L, 0, 0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(points[1].x(), L / 2, 1e-9);
  EXPECT_NEAR(points[1].y(), a * L / 4, 1e-6 * a * L);
  EXPECT_NEAR(points[1].z(), -b * L / 4, 1e-6 * b * L);
}
