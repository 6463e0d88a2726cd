// The plastic-hinge quartic chord law (thesis 3.2, plugins/quartic_hinge/hinge_law.hpp):
// elastic range, return to the interaction surface, scaling back, unloading, the chord
// tangent against finite differences, full axial plasticity, 2D and 3D.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/interaction_surface.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <cmath>
#include <memory>
#include <string>

#include <chord_quartic_hinge/hinge_law.hpp>

namespace {

using chord::beam::InteractionSurface;
using chord::beam::PlasticSectionShape;
using chord::quartic_hinge::HingeLaw;
using chord::quartic_hinge::Plane;
using chord::quartic_hinge::Space;

// Rectangle 100 x 300 mm, fy 250 MPa, E 210 GPa, L = 3 m (units N, m).
constexpr double kE = 2.1e11, kFy = 2.5e8, kB = 0.1, kD = 0.3, kL = 3.0;
const double kA = kB * kD, kI = kB * kD * kD * kD / 12;
const double kMp = kFy * kB * kD * kD / 4, kFp = kFy * kA;

std::shared_ptr<const InteractionSurface> rectangle_surface() {
  static const auto s = std::make_shared<const InteractionSurface>(
      InteractionSurface::fit(PlasticSectionShape::rectangle(kB, kD), kFy));
  return s;
}

HingeLaw<Plane> law2d() {
  return HingeLaw<Plane>(chord::beam::Quartic2d({kE * kA, kE * kI}, kL), rectangle_surface());
}

// Chord rotations that give end moments M1 = −M2 (double curvature, anti-symmetric) and the
// small-displacement moment Mz = 6EI/L θ for θ1 = θ2 = θ: M1 = M2 = 6EIθ/L.
double theta_for_moment(double M) { return M * kL / (6 * kE * kI); }

TEST(QuarticHinge, ElasticRangeIsTheQuartic) {
  auto law = law2d();
  const chord::beam::Quartic2d q({kE * kA, kE * kI}, kL);
  const Eigen::Vector3d u(theta_for_moment(0.5 * kMp), -0.3 * theta_for_moment(kMp), 1e-5);
  const auto a = law.compute(u);
  const auto b = q.evaluate(u);
  EXPECT_NEAR((a.force - b.force).norm(), 0.0, 1e-12 * b.force.norm());
  EXPECT_NEAR((a.tangent - b.tangent).norm(), 0.0, 1e-12 * b.tangent.norm());
  EXPECT_FALSE(law.trial_plastic(0) || law.trial_plastic(1));
}

TEST(QuarticHinge, RigidHingeOvershootIsScaledBackToTheSurface) {
  // One increment to twice the elastic limit: both hinges form inside the step (3.2.2.2)
  // and end on the surface: φ ∈ [1 − 1e-9, 1 + 1e-6] (the thesis tolerance [1, 1 + 10⁻⁶]
  // at the scaling, then corrected onto the surface to 1e-10 by eq. 3.16).
  auto law = law2d();
  const double th = 2.0 * theta_for_moment(kMp);
  law.compute(Eigen::Vector3d(th, th, 0.0));
  law.commit();
  ASSERT_TRUE(law.committed_plastic(0) && law.committed_plastic(1));
  for (int h = 0; h < 2; ++h) {
    const double phi = law.interaction(law.committed_force(), h);
    EXPECT_GE(phi, 1.0 - 1e-9);
    EXPECT_LE(phi, 1.0 + 1e-6);
  }
  // The plastic rotations take the excess: total θ minus the elastic θ at Mp (≈ th/2).
  const auto& qp = law.committed_plastic_displacement();
  EXPECT_NEAR(qp(0), th / 2, 0.02 * th);
  EXPECT_NEAR(qp(1), th / 2, 0.02 * th);
  const auto events = law.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NE(events[0].find("P.H.F."), std::string::npos);
}

TEST(QuarticHinge, FlowFollowsTheSurfaceUnderAxialLoad) {
  // Rotations with a growing extension: the hinges move along the surface towards higher
  // F; after each committed step φ = 1 (eq. 3.13–3.16), and M follows f1(F).
  auto law = law2d();
  Eigen::Vector3d u = Eigen::Vector3d::Zero();
  const Eigen::Vector3d du(0.3 * theta_for_moment(kMp), 0.3 * theta_for_moment(kMp),
                           0.05 * kFp * kL / (kE * kA));
  for (int k = 0; k < 12; ++k) {
    u += du;
    law.compute(u);
    law.commit();
  }
  ASSERT_TRUE(law.committed_plastic(0));
  const auto& f = law.committed_force();
  EXPECT_NEAR(law.interaction(f, 0), 1.0, 1e-8);
  EXPECT_NEAR(std::abs(f(0)), rectangle_surface()->f1(f(2)), 1e-8 * kMp);
  EXPECT_GT(f(2), 0.05 * kFp);  // the axial force grew with the extension
  // Flow rule (eq. 3.2): the plastic extension is positive in tension (normal ∂φ/∂F > 0).
  EXPECT_GT(law.committed_plastic_displacement()(2), 0.0);
}

TEST(QuarticHinge, ReversalUnloadsElastically) {
  auto law = law2d();
  const double th = 2.0 * theta_for_moment(kMp);
  law.compute(Eigen::Vector3d(th, th, 0.0));
  law.commit();
  law.take_events();
  const Eigen::Vector3d qp = law.committed_plastic_displacement();
  const Eigen::Vector3d f0 = law.committed_force();
  const double back = -0.2 * theta_for_moment(kMp);
  const auto r = law.compute(Eigen::Vector3d(th + back, th + back, 0.0));
  law.commit();
  EXPECT_FALSE(law.committed_plastic(0) || law.committed_plastic(1));
  // Unloading: no new plastic deformation, and the moment drops by the elastic 6EI/L·Δθ
  // (to the quartic's geometric nonlinearity, < 1 % here).
  EXPECT_NEAR((law.committed_plastic_displacement() - qp).norm(), 0.0, 1e-15);
  EXPECT_NEAR(r.force(0) - f0(0), 6 * kE * kI / kL * back,
              0.01 * std::abs(6 * kE * kI / kL * back));
  const auto events = law.take_events();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_NE(events[0].find("P.H.C."), std::string::npos);
}

template <class Law, class Vec>
void expect_tangent_matches_differences(Law& law, const Vec& u, double rel) {
  const auto r = law.compute(u);
  const Eigen::MatrixXd K = r.tangent;
  Eigen::MatrixXd fd(K.rows(), K.cols());
  for (int j = 0; j < u.size(); ++j) {
    const double h = 1e-7 * std::max(1.0, std::abs(u(j))) + 1e-9;
    Vec up = u, um = u;
    up(j) += h;
    um(j) -= h;
    fd.col(j) = (law.compute(up).force - law.compute(um).force) / (2 * h);
  }
  law.compute(u);  // leave the trial at u
  EXPECT_LE((K - fd).norm(), rel * K.norm()) << "tangent\n" << K << "\nfinite differences\n" << fd;
}

TEST(QuarticHinge, ChordTangentWithPlasticHingesMatchesFiniteDifferences) {
  // Both hinges plastic and loading on: eq. 3.30 with the flow normals on the right is the
  // derivative of the chord forces along the plastic path (the thesis's symmetric form,
  // N0 = N, is off by ~1e-4 here). Central differences (h ~ 1e-7) agree to ~2e-8;
  // 1e-6 leaves a margin for rounding.
  auto law = law2d();
  const Eigen::Vector3d u0(1.5 * theta_for_moment(kMp), 1.2 * theta_for_moment(kMp),
                           0.1 * kFp * kL / (kE * kA));
  law.compute(u0);
  law.commit();
  ASSERT_TRUE(law.committed_plastic(0) && law.committed_plastic(1));
  const Eigen::Vector3d u = u0 + 0.02 * u0;
  expect_tangent_matches_differences(law, u, 1e-6);
}

TEST(QuarticHinge, FullAxialPlasticityHoldsAndUnloads) {
  // Pure extension past the squash load: F is scaled back to Fp (3.2.2.4) and stays there
  // under further extension with a zero tangent (eq. 3.31); a shortening unloads elastically.
  auto law = law2d();
  const double dy = kFp * kL / (kE * kA);  // yield extension
  law.compute(Eigen::Vector3d(0.0, 0.0, 1.5 * dy));
  law.commit();
  EXPECT_EQ(law.committed_axial(), 1);
  EXPECT_NEAR(law.committed_force()(2), kFp, 1e-5 * kFp);
  const auto r = law.compute(Eigen::Vector3d(0.0, 0.0, 2.5 * dy));
  law.commit();
  EXPECT_NEAR(r.force(2), kFp, 1e-5 * kFp);
  EXPECT_NEAR(r.tangent.norm(), 0.0, 1e-12);
  EXPECT_NEAR(law.committed_plastic_displacement()(2), 1.5 * dy, 1e-5 * dy);
  const auto back = law.compute(Eigen::Vector3d(0.0, 0.0, 2.4 * dy));
  law.commit();
  EXPECT_EQ(law.committed_axial(), 0);
  EXPECT_NEAR(back.force(2), 0.9 * kFp, 1e-3 * kFp);
}

TEST(QuarticHinge, AxialTipLeftByRotationsReturnsOntoTheSurface) {
  // At full axial plasticity, rotations larger than the boundary-normal cone allows
  // (eq. 3.24) unload the element onto the surface next to the tip; the hinges then flow
  // on the surface with moments in the direction of the rotations.
  auto law = law2d();
  const double dy = kFp * kL / (kE * kA);
  law.compute(Eigen::Vector3d(0.0, 0.0, 1.5 * dy));
  law.commit();
  ASSERT_EQ(law.committed_axial(), 1);
  law.compute(Eigen::Vector3d(theta_for_moment(0.5 * kMp), -theta_for_moment(0.5 * kMp), 1.5 * dy));
  law.commit();
  EXPECT_EQ(law.committed_axial(), 0);
  const auto& f = law.committed_force();
  EXPECT_GT(f(0), 0.0);
  EXPECT_LT(f(1), 0.0);
  for (int h = 0; h < 2; ++h) {
    if (law.committed_plastic(h)) {
      EXPECT_NEAR(law.interaction(f, h), 1.0, 1e-6);
    }
  }
  EXPECT_LT(f(2), kFp);
}

TEST(QuarticHinge, SuppressedHingeStaysRigidForItsStep) {
  // Thesis 3.2.4.3: end 2 suppressed in even steps. Step 0 (even): only end 1 may turn
  // plastic even though both reach Mp; step 1 (odd): end 2 forms.
  chord::quartic_hinge::HingeOptions o;
  o.suppression = {-1, 0};
  HingeLaw<Plane> law(chord::beam::Quartic2d({kE * kA, kE * kI}, kL), rectangle_surface(), o);
  const double th = theta_for_moment(kMp);
  law.compute(Eigen::Vector3d(1.5 * th, 1.5 * th, 0.0));
  law.commit();
  EXPECT_TRUE(law.committed_plastic(0));
  EXPECT_FALSE(law.committed_plastic(1));
  law.compute(Eigen::Vector3d(1.6 * th, 1.6 * th, 0.0));
  law.commit();
  EXPECT_TRUE(law.committed_plastic(1));
  EXPECT_NEAR(law.interaction(law.committed_force(), 1), 1.0, 1e-6);
}

// A plastic hinge held rigid for a step (3.2.4.3) ends it outside the surface; activated
// again, it must return onto the surface (eq. 3.13–3.16) even when the new increment alone
// would unload it: its flow magnitude b includes the return D⁻¹(φ − 1). Before the fix b came
// from the increment only (eq. 3.12), was negative, and the hinge closed with φ well above 1
// (the 3D jacket's diagonal at its pinned base closed at φ = 1.10).
TEST(QuarticHinge, HingeActivatedOutsideTheSurfaceNeverClosesOutsideIt) {
  chord::quartic_hinge::HingeOptions o;
  o.suppression = {-1, 1};  // end 2 held rigid in odd steps
  const double th = theta_for_moment(kMp);
  auto outside = [&] {
    HingeLaw<Plane> law(chord::beam::Quartic2d({kE * kA, kE * kI}, kL), rectangle_surface(), o);
    law.compute(Eigen::Vector3d(1.5 * th, 1.5 * th, 0.0));  // step 0: both hinges form
    law.commit();
    law.compute(Eigen::Vector3d(1.8 * th, 1.8 * th, 0.0));  // step 1: end 2 suppressed
    law.commit();
    law.take_events();
    return law;
  };
  {
    auto law = outside();
    const double phi = law.interaction(law.committed_force(), 1);
    ASSERT_TRUE(law.committed_plastic(1));
    ASSERT_GT(phi, 1.1) << "the suppressed hinge is outside the surface (measured 1.15)";
    // A reversal of a tenth of the excess: the hinge returns onto the surface and the rest
    // of the reversal unloads it elastically (measured φ = 0.986); never rigid outside.
    const double back = 0.1 * (phi - 1.0) * th;
    law.compute(Eigen::Vector3d(1.8 * th - back, 1.8 * th - back, 0.0));
    law.commit();
    EXPECT_LE(law.interaction(law.committed_force(), 1), 1.0 + 1e-6);
    EXPECT_GT(law.interaction(law.committed_force(), 1), 0.95);
    for (const auto& e : law.take_events()) {
      if (e.find("P.H.C.") != std::string::npos && e.find("end 2") != std::string::npos) {
        EXPECT_NE(e.find("phi = 0.9"), std::string::npos) << e;
      }
    }
  }
  {
    // Loading on: the hinge flows and is back on the surface, still plastic.
    auto law = outside();
    law.compute(Eigen::Vector3d(1.85 * th, 1.85 * th, 0.0));
    law.commit();
    EXPECT_TRUE(law.committed_plastic(1));
    EXPECT_NEAR(law.interaction(law.committed_force(), 1), 1.0, 1e-6);
  }
}

TEST(QuarticHinge, RevertRestoresTheCommittedState) {
  auto law = law2d();
  const double th = 2.0 * theta_for_moment(kMp);
  law.compute(Eigen::Vector3d(th, th, 0.0));
  EXPECT_TRUE(law.trial_plastic(0));
  law.revert();
  EXPECT_FALSE(law.trial_plastic(0));
  law.compute(Eigen::Vector3d(0.5 * th / 2, 0.5 * th / 2, 0.0));
  law.commit();
  EXPECT_FALSE(law.committed_plastic(0));
  EXPECT_NEAR(law.committed_plastic_displacement().norm(), 0.0, 0.0);
}

// 3D: circular hollow section (biaxial interaction nearly circular, psi ~ 1).
constexpr double kDo = 0.3, kT = 0.01;
std::shared_ptr<const InteractionSurface> chs_surface() {
  static const auto s = std::make_shared<const InteractionSurface>(
      InteractionSurface::fit(PlasticSectionShape::circular_hollow(kDo, kT), kFy));
  return s;
}
HingeLaw<Space> law3d() {
  const double ro = kDo / 2, ri = ro - kT;
  const double A = std::numbers::pi * (ro * ro - ri * ri);
  const double I = std::numbers::pi / 4 * (std::pow(ro, 4) - std::pow(ri, 4));
  return HingeLaw<Space>(chord::beam::Quartic3d({kE * A, kE * I, kE * I, 8.1e10 * 2 * I}, kL),
                         chs_surface());
}

TEST(QuarticHinge, BiaxialFlowIn3dStaysOnTheSurface) {
  auto law = law3d();
  const double ro = kDo / 2, ri = ro - kT;
  const double I = std::numbers::pi / 4 * (std::pow(ro, 4) - std::pow(ri, 4));
  const double Mp = chs_surface()->plastic_moment_z();
  const double th = Mp * kL / (6 * kE * I);
  // Both planes bent in double curvature, the x–z plane at half the rate, plus twist.
  chord::beam::Vector6d u;
  u << 1.6 * th, 0.8 * th, 1.6 * th, 0.8 * th, 0.0, 1e-3;
  law.compute(u);
  law.commit();
  ASSERT_TRUE(law.committed_plastic(0) && law.committed_plastic(1));
  const auto& f = law.committed_force();
  for (int h = 0; h < 2; ++h) EXPECT_NEAR(law.interaction(f, h), 1.0, 1e-6);
  // The CHS moment vector points along the rotation direction (circular interaction): the
  // two components keep the 2:1 ratio of the rotations (to the ψ fit, < 1 %).
  EXPECT_NEAR(f(0) / f(1), 2.0, 0.02);
  // Torsion stays elastic: T = GJ/L φ.
  EXPECT_NEAR(f(5), 8.1e10 * 2 * I / kL * 1e-3, 1e-6 * std::abs(f(5)));
  // Consistent tangent along the plastic path.
  expect_tangent_matches_differences(law, chord::beam::Vector6d(u * 1.02), 1e-6);
}

}  // namespace
