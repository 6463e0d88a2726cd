// The geometric indicator of the 3D quartic (quartic3d_geometric.hpp,
// docs/geometric-refinement.md "3D"): its field part against the 2D estimate in one plane, its
// end-response estimate against the field under axial force, and zero in the linear range.
#include <gtest/gtest.h>

#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d_geometric.hpp>
#include <chord_beam/quartic3d_geometric.hpp>
#include <cmath>

namespace {

using chord::beam::BeamSection3d;
using chord::beam::Quartic2d;
using chord::beam::Quartic3d;
using chord::beam::Vector6d;

// Lee's frame member in 3D: E = 720, A = 6, Iz = 2 (depth 2 along y), Iy = 4.5, L = 120.
const BeamSection3d kSection{720.0 * 6.0, 720.0 * 4.5, 720.0 * 2.0, 277.0 * 3.0};
constexpr double kL = 120.0;

/// The converged state of a 3D quartic at (θ1y, θ1z, θ2y, θ2z, φ), Δ such that the axial
/// force is F (Newton), and its indicator.
chord::beam::Quartic3dIndicator indicator(Vector6d q, double F = 0.0) {
  Quartic3d quartic(kSection, kL);
  for (int it = 0; it < 60; ++it) {
    const chord::beam::ChordResponse3d r = quartic.evaluate(q, true);
    const double res = r.force(4) - F;
    if (std::abs(res) < 1e-12 * kSection.EA) break;
    q(4) -= res / r.tangent(4, 4);
  }
  const chord::beam::ChordResponse3d r = quartic.compute(q, false);
  return chord::beam::quartic3d_geometric_indicator(quartic, q, r.midside);
}

Vector6d chord_q(double t1y, double t1z, double t2y, double t2z, double phi) {
  Vector6d q;
  q << t1y, t1z, t2y, t2z, 0.0, phi;
  return q;
}

constexpr double kTolerance = chord::beam::GeometricRefinement::default_tolerance;

TEST(Quartic3dIndicator, VanishesInTheLinearRange) {
  // 1e-5 rad in either plane, both, single and double curvature, twist alone and with
  // bending: the quartic is the exact cubic and the halves reproduce it.
  const double th = 1e-5;
  for (const Vector6d& q :
       {chord_q(th, 0, -th, 0, 0), chord_q(th, 0, th, 0, 0), chord_q(0, th, 0, -th, 0),
        chord_q(th, th, -th, -th, 0), chord_q(0, 0, 0, 0, th), chord_q(th, 0, -th, 0, th)}) {
    const chord::beam::Quartic3dIndicator r = indicator(q);
    EXPECT_LT(r.eta, 1e-4) << q.transpose();
  }
}

TEST(Quartic3dIndicator, FieldPartIsTheTwoDimensionalEstimateInOnePlane) {
  // Bending in the x–y plane only, no axial force: the 3D halves (full chord states) give
  // the 2D estimate's ½ RᵀK⁻¹R to the digits.
  for (double th : {0.01, 0.1}) {
    Quartic2d plane({kSection.EA, kSection.EIz}, kL);
    Eigen::Vector3d q(th, -th, 0.0);
    for (int it = 0; it < 60; ++it) {
      const chord::beam::ChordResponse2d r = plane.evaluate(q, true);
      if (std::abs(r.force(2)) < 1e-12 * kSection.EA) break;
      q(2) -= r.force(2) / r.tangent(2, 2);
    }
    const double t = plane.compute(q, false).midside;
    const double two = chord::beam::quartic2d_geometric_indicator(plane, q, t).eta;
    EXPECT_NEAR(indicator(chord_q(th, 0, -th, 0, 0)).field_eta, two, 1e-6 * two) << th;
  }
}

TEST(Quartic3dIndicator, UnderAxialForceTheEndsChangeFarLessThanTheField) {
  // Double curvature at 0.01 rad under compression FL²/EI = ρ: the field estimate grows as
  // about 0.007 |ρ| (the quartic's interior moment field lacks F·v), the end forces, exact to
  // first order in ρ, change far less: the end-response η stays under the tolerance to ρ = −8.
  for (double rho : {-1.0, -2.0, -4.0, -8.0}) {
    const chord::beam::Quartic3dIndicator r =
        indicator(chord_q(0.01, 0, 0.01, 0, 0), rho * kSection.EIz / (kL * kL));
    EXPECT_NEAR(r.field_eta, -0.007 * rho, -0.0025 * rho) << rho;
    EXPECT_LT(r.eta, 0.25 * r.field_eta) << rho;
    EXPECT_LT(r.eta, 0.5 * kTolerance) << rho;
  }
}

TEST(Quartic3dIndicator, TwistCouplesTheBendingPlanes) {
  // Single curvature of 0.1 rad: far below the tolerance alone; with a twist of 0.1 rad the
  // bending planes turn along the member (the flexure–torsion coupling the chord-system
  // quartic leaves out, thesis 2.4.2) and η is several times the tolerance.
  EXPECT_LT(indicator(chord_q(0.1, 0, -0.1, 0, 0)).eta, 0.1 * kTolerance);
  EXPECT_GT(indicator(chord_q(0.1, 0, -0.1, 0, 0.1)).eta, 3.0 * kTolerance);
}

}  // namespace
