// The 3D quartic element with distributed plasticity (thesis 3.4.2 in space; plugins/cubic/
// spread_element3d.hpp): the extreme-fibre yield check under biaxial bending against a closed
// form, and the mesh refinement's state transfer in 3D: the refined element set (3D cubics at
// the yielded ends, a 3D quartic between) must be in equilibrium at the last converged state
// before the step is re-applied. The 2D counterparts are in test_spread_element.cpp.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_cubic/spread_element3d.hpp>
#include <chord_test/fake_refinement_context.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "spread_test_support.hpp"

namespace {

using chord::Vector;
using chord::beam::Vector12d;
using chord::cubic::SpreadElement3d;
using chord::cubic::SpreadSection3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;

using spread_test::kB;
using spread_test::kD;
using spread_test::kE;
using spread_test::kFy;

// The steel rectangle of spread_test_support.hpp.
std::shared_ptr<const SpreadSection3d> rectangle_section() {
  const chord::sections::GeometricSection section = spread_test::steel_rectangle();
  auto s = std::make_shared<SpreadSection3d>();
  const chord::ElasticResultants r = section.elastic();
  s->elastic = {r.E * r.A, r.E * r.Iy, r.E * r.Iz, r.G * r.J};
  s->area = r.A;
  s->inertia_y = r.Iy;
  s->inertia_z = r.Iz;
  s->outline = chord::outline_of(section);
  s->yield_stress = kFy;
  s->points = section.monitoring_points(3, 20);
  s->material = section.material();
  return s;
}

struct Member {
  Eigen::Vector3d x1, x2, orientation;
  std::unique_ptr<SpreadElement3d> element;
};

Member member(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
              const Eigen::Vector3d& orientation, const std::vector<double>& ratios,
              std::array<double, 3> imp_y = {0, 0, 0}, std::array<double, 3> imp_z = {0, 0, 0},
              double front_cell = 0.0) {
  const chord::beam::Chord3d chord(x1, x2, orientation);
  const double L = chord.initial_length();
  const auto section = rectangle_section();
  return {x1, x2, orientation,
          std::make_unique<SpreadElement3d>(
              std::vector<int>{0, 1}, chord,
              chord::beam::Quartic3d(section->elastic, L,
                                     chord::beam::quartic3d_imperfection(L, imp_y, imp_z)),
              x1, orientation, section, chord::cubic::potential_cubics(ratios), true,
              chord::beam::GeometricRefinement{}, front_cell)};
}

// A trial at global displacement increments u from the committed state.
void trial(chord::Element& e, const Vector12d& u) {
  const Vector t = u;
  chord::ElementResponse r;
  e.compute({t, t, nullptr, true}, r);
}

// Uniform biaxial bending of a straight member along global x (local y = Y, z = Z), end
// rotations ∓ about Z and ± about Y: the quartic reproduces constant curvature in each plane,
// κv = (θ2y − θ1y)/L and κw = (θ2z − θ1z)/L, so Mz = E·Iz·κv, My = E·Iy·κw everywhere and the
// worst corner's stress is E·(|κv|·d/2 + |κw|·b/2) (plus F/A, driven to zero here).
TEST(SpreadElement3d, BiaxialYieldCheckAtTheCornersMatchesUniformBending) {
  const double L = 4000.0;
  Member m = member({0, 0, 0}, {L, 0, 0}, {0, 1, 0}, {1, 1, 1, 1});
  SpreadElement3d& e = *m.element;
  // Half the yield stress from each plane at utilisation u.
  auto bend = [&](double u) {
    const double tv = 0.5 * u * kFy * L / (kE * kD), tw = 0.5 * u * kFy * L / (kE * kB);
    Vector12d d = Vector12d::Zero();
    d(5) = -tv, d(11) = tv;            // rz: slopes θ1y = −tv, θ2y = tv
    d(4) = tw, d(10) = -tw;            // ry = −θz: slopes θ1z = −tw, θ2z = tw
    for (int it = 0; it < 20; ++it) {  // end 2 moved axially to cancel the bowing's tension
      trial(e, d);
      d(6) -= e.trial_chord_force()(4) * L / e.local().section().EA;
    }
    trial(e, d);
    EXPECT_LT(std::abs(e.trial_chord_force()(4)), 1e-6 * kFy * kB * kD);
    const Vector6& q = e.trial_chord_displacement();
    return kE * (std::abs(q(2) - q(0)) / L * kD / 2 + std::abs(q(3) - q(1)) / L * kB / 2) / kFy;
  };
  const double expected = bend(0.98);
  EXPECT_NEAR(expected, 0.98, 1e-3) << "the slopes are the rotations (small angles)";
  for (const auto& c : e.cells())
    EXPECT_NEAR(spread_test::cell_utilisation(e, c), expected, 1e-6 * expected);
  chord_test::FakeRefinementContext ctx;
  ctx.dim = 3;
  ctx.position = {m.x1, m.x2};
  ctx.displacement = {Vector::Zero(6), Vector::Zero(6)};
  EXPECT_TRUE(e.refine(ctx).elements.empty()) << "elastic: no refinement";
  bend(1.02);
  const chord::Refinement r = e.refine(ctx);
  ASSERT_EQ(r.elements.size(), 4u) << "every potential cubic yields";
  for (const auto& c : r.elements) EXPECT_EQ(c.type, "cubic");
}

// The section's extreme-fibre stress on a ring: |F|/A + R·|(Mz/Iz, My/Iy)|.
TEST(SpreadElement3d, RingExtremeFibreStressIsTheResultantMomentsStress) {
  SpreadSection3d s;
  s.area = 1000.0;
  s.inertia_y = s.inertia_z = 2.0e6;
  s.outline.annuli.push_back({50.0, 45.0});
  EXPECT_NEAR(s.extreme_fibre_stress(-1.0e5, 3.0e6, 4.0e6), 100.0 + 50.0 * 5.0e6 / 2.0e6, 1e-9);
}

// State transfer (3.4.2.2 in 3D): an inclined, imperfect (both planes) beam-column, both ends
// held against rotation, end 2 swayed in both local planes, shortened and twisted: double
// curvature in both planes under compression (bending 0.31 fy per plane at the ends, axial
// 0.25 fy; elastic at the last equilibrium, the trial at 1.3 times yields near the ends only).
// The children adopt the last equilibrium from the parent's deflected shape (positions with
// eq. 2.19 in both planes, end triads reset onto their chords, the twist shared linearly).
// Tolerances as in the 2D test: forces within 1 % of the axial force (the geometry is
// transferred to second order; what remains is the short cubics' shear (M1 + M2)/l, which
// magnifies their small moment differences: measured 0.52–0.66 % of F), moments within 1.5
// times the parent's own discretisation error (its curvature moment against eq. 3.49, the
// larger plane's; 2.4 % of the end moments here): measured 0.18–0.38 times it. Without the
// children's imperfection tilt in the end triads (Quartic3dSubdivision::child_state) the
// cubics' end slopes are off by the mean imperfection slope (~4e-3) and the moments by ~7 times
// the end moments.
TEST(SpreadElement3d, RefinedElementsAreInEquilibriumAtTheLastEquilibrium) {
  const Eigen::Vector3d x1(0, 0, 0), x2(3000, 2000, 1500), orient(0, 0, 1);
  Member m =
      member(x1, x2, orient, {1, 2, 3, 2, 1, 1, 2, 3, 2, 1}, {3.0, 4.0, 3.0}, {-2.0, -2.5, -2.0});
  SpreadElement3d& e = *m.element;
  const double L = (x2 - x1).norm();
  const Eigen::Vector3d e0 = (x2 - x1) / L;
  const Eigen::Vector3d ya = (orient - orient.dot(e0) * e0).normalized(), za = e0.cross(ya);
  // Sway δ per plane for end moments 6EIδ/L² giving 0.3 fy: δv = 0.3·fy·L²/(6E·d/2).
  const double dv = 0.31 * kFy * L * L / (3.0 * kE * kD), dw = 0.31 * kFy * L * L / (3.0 * kE * kB);
  const double shorten = -0.25 * kFy / kE * L, twist = 0.002;
  Vector12d committed = Vector12d::Zero();
  committed.segment<3>(6) = shorten * e0 + dv * ya + dw * za;
  committed.segment<3>(9) = twist * e0;
  trial(e, committed);
  e.commit();
  const Vector12d parent = e.committed_global_force();
  trial(e, 0.3 * committed);  // increments from the last equilibrium: 1.3 times in total
  chord_test::FakeRefinementContext ctx;
  ctx.dim = 3;
  ctx.position = {x1, x2};
  ctx.displacement = {committed.head<6>(), committed.tail<6>()};
  const chord::Refinement r = e.refine(ctx);
  spread_test::expect_cubics_at_the_ends_only(r);
  if (HasFatalFailure()) return;

  const Vector6& qc = e.committed_chord_displacement();
  const Vector6& fc = e.committed_chord_force();
  const Eigen::Vector2d t = e.local().committed_t();
  const auto& sec = e.local().section();
  const auto& imp = e.local().imperfection();
  const double error = std::max(
      spread_test::moment_error(L, sec.EIz, {fc(0), fc(2), fc(4)}, {qc(0), qc(2), t(0)}, imp.y),
      spread_test::moment_error(L, sec.EIy, {fc(1), fc(3), fc(4)}, {qc(1), qc(3), t(1)}, imp.z));
  const double M = parent.segment<3>(3).norm() + parent.segment<3>(9).norm();
  const double F = std::abs(fc(4));
  ASSERT_GT(F, 0.0);
  ASSERT_GT(error, 0.0);
  EXPECT_LT(error, 0.05 * M) << "a parent shape the quartic represents well";
  const auto sums = spread_test::nodal_sums<SpreadElement3d, 6>(r);
  for (const auto& [node, f] : sums) {
    Vector6 expected = Vector6::Zero();
    if (node == 0) expected = parent.head<6>();
    if (node == 1) expected = parent.tail<6>();
    EXPECT_LT((f.head<3>() - expected.head<3>()).norm(), 0.01 * F) << "node " << node;
    EXPECT_LT((f.tail<3>() - expected.tail<3>()).norm(), 1.5 * error + 1e-6 * M) << "node " << node;
  }
  // The new nodes lie on the parent's imperfect initial shape (within the imperfection).
  for (std::size_t n = 2; n < ctx.position.size(); ++n) {
    const Eigen::Vector3d p = ctx.position[n] - x1;
    EXPECT_LT((p - p.dot(e0) * e0).norm(), 5.0) << "node " << n;
  }
}

// Antisymmetric bending in the x–z plane (θ1z = θ2z = θ) of a member of length L: the
// extreme-fibre utilisation is 3(θ/θy)|1 − 2x/L| with θy = fy·L/(2E·b/2). Committed 0.3θy,
// trial `trial_theta`·θy; the element's refinement there, `ctx` holding the committed state.
chord::Refinement refine_in_antisymmetric_bending(SpreadElement3d& e, double L, double trial_theta,
                                                  chord_test::FakeRefinementContext& ctx) {
  const double theta_y = kFy * L / (kE * kB);
  Vector12d u = Vector12d::Zero();
  u(4) = u(10) = -0.3 * theta_y;  // ry = −θz
  trial(e, u);
  e.commit();
  ctx.dim = 3;
  ctx.position = {{0, 0, 0}, {L, 0, 0}};
  ctx.displacement = {u.head<6>(), u.tail<6>()};
  trial(e, u * ((trial_theta - 0.3) / 0.3));  // the increment from the committed state
  return e.refine(ctx);
}

// The quartic children check only the potential cubics left to them, in their own length.
TEST(SpreadElement3d, QuarticChildrenRememberTheirSections) {
  const double L = 4000.0;
  Member m = member({0, 0, 0}, {L, 0, 0}, {0, 1, 0}, {1, 1, 1, 1, 1, 1, 1, 1});
  // Trial 0.4θy: only the end potential cubics' outer Gauss sections reach 1.
  chord_test::FakeRefinementContext ctx;
  const chord::Refinement r = refine_in_antisymmetric_bending(*m.element, L, 0.4, ctx);
  spread_test::expect_middle_keeps_six_cells<SpreadElement3d>(r);
}

// The same bending with the splitting toward the yield front (front cell L/32, as the 2D
// SpreadElement.PartlyYieldedEndCellsSplitTowardTheFront), the trial at 0.38θy: utilisation
// 1.16 at x = 0.013L, 1.02 at 0.069L, 0.98 at 0.087L (with the bowing's tension), the front
// near 0.08L. The end cells [0, L/8] split into a cubic [0, L/16], a cubic [L/16, 3L/32] (it
// holds the front at the smallest width) and a potential cubic left to the quartic between.
TEST(SpreadElement3d, PartlyYieldedEndCellsSplitTowardTheFront) {
  const double L = 4000.0;
  Member m = member({0, 0, 0}, {L, 0, 0}, {0, 1, 0}, {1, 1, 1, 1, 1, 1, 1, 1}, {0, 0, 0}, {0, 0, 0},
                    L / 32.0);
  chord_test::FakeRefinementContext ctx;
  const chord::Refinement r = refine_in_antisymmetric_bending(*m.element, L, 0.38, ctx);
  spread_test::expect_end_cells_split_toward_the_front<SpreadElement3d>(r, ctx.position, L, 1e-6);
}

}  // namespace
