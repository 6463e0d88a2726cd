// The quartic element with distributed plasticity (thesis 3.4.2; plugins/cubic/
// spread_element2d.hpp): the potential cubics of a pattern, the extreme-fibre yield check
// against a closed form, and the mesh refinement's state transfer: the refined element set
// must be in equilibrium at the last converged state before the step is re-applied.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/quartic2d_subdivision.hpp>
#include <chord_cubic/spread_element2d.hpp>
#include <chord_test/fake_refinement_context.hpp>
#include <cmath>
#include <memory>
#include <vector>

#include "spread_test_support.hpp"

namespace {

using chord::Vector;
using chord::cubic::SpreadElement2d;
using chord::cubic::SpreadSection;
using spread_test::kB;
using spread_test::kD;
using spread_test::kE;
using spread_test::kFy;

// The steel rectangle of spread_test_support.hpp; L = 4000 mm.
constexpr double kL = 4000.0;

std::shared_ptr<const SpreadSection> rectangle_section(int layers = 20) {
  const chord::sections::GeometricSection section = spread_test::steel_rectangle();
  auto s = std::make_shared<SpreadSection>();
  const chord::ElasticResultants r = section.elastic();
  s->elastic = {r.E * r.A, r.E * r.Iz};
  s->area = r.A;
  s->inertia = r.Iz;
  s->extreme_fibre = 0.5 * kD;
  s->yield_stress = kFy;
  s->points = section.monitoring_points(2, layers);
  s->material = section.material();
  return s;
}

std::unique_ptr<SpreadElement2d> member(const std::vector<double>& ratios,
                                        std::array<double, 3> imperfection = {0, 0, 0},
                                        double front_cell = 0.0) {
  const chord::beam::Chord2d chord({0.0, 0.0}, {kL, 0.0});
  const auto section = rectangle_section();
  return std::make_unique<SpreadElement2d>(
      std::vector<int>{0, 1}, chord,
      chord::beam::Quartic2d(section->elastic, kL,
                             chord::beam::quartic2d_imperfection(kL, imperfection)),
      Eigen::Vector2d(0.0, 0.0), section, chord::cubic::potential_cubics(ratios), true,
      chord::beam::GeometricRefinement{}, front_cell);
}

Vector total(const chord::beam::Vector6d& u) { return u; }

void trial(SpreadElement2d& e, const chord::beam::Vector6d& u) {
  const Vector t = total(u), zero = Vector::Zero(6);
  chord::ElementResponse r;
  e.compute({t, zero, nullptr, true}, r);
}

TEST(SpreadElement, PotentialCubicsFollowTheLengthRatios) {
  const auto cells = chord::cubic::potential_cubics({1, 2, 3, 2, 1, 1, 2, 3, 2, 1});
  ASSERT_EQ(cells.size(), 10u);
  EXPECT_DOUBLE_EQ(cells[0].a, 0.0);
  EXPECT_NEAR(cells[0].b, 1.0 / 18.0, 1e-15);
  EXPECT_NEAR(cells[4].b, 0.5, 1e-15);
  EXPECT_DOUBLE_EQ(cells[9].b, 1.0);
  for (std::size_t k = 1; k < cells.size(); ++k) EXPECT_DOUBLE_EQ(cells[k].a, cells[k - 1].b);
}

// Splitting toward the yield front (spread_pattern.hpp): a utilisation falling linearly from
// 1.6 at end 1 to 0 at mid-length (the front at x = 0.1875). The first potential cubic [0, 0.5]
// yields at its first Gauss section (x = 0.106, u = 1.26) and not at its second (0.394, 0.34).
// Down to 0.125: [0, 0.25] still holds the front (Gauss sections 0.053 and 0.197: 1.43, 0.97)
// and splits into [0, 0.125] (both yield) and [0.125, 0.25] (front again, at the smallest width:
// yielded); its two parts both yield, so it stays one yielded cell; [0.25, 0.5] (0.303, 0.447:
// 0.63, 0.17) stays a potential cubic. Without the splitting the whole [0, 0.5] yields
// (thesis 3.4.2).
TEST(SpreadPattern, APartlyYieldedCellSplitsTowardTheYieldFront) {
  const auto cells = chord::cubic::potential_cubics({1, 1});
  auto section = [](double x) { return std::max(0.0, 1.6 * (1.0 - 2.0 * x)); };
  const chord::cubic::YieldedCells thesis = chord::cubic::yielded_cells(cells, section);
  ASSERT_EQ(thesis.cells.size(), 2u);
  EXPECT_TRUE(thesis.yielded[0]);
  EXPECT_FALSE(thesis.yielded[1]);
  EXPECT_NEAR(thesis.worst, 1.6 * (1.0 - (1.0 - 1.0 / std::sqrt(3.0)) * 0.5), 1e-12);

  const chord::cubic::YieldedCells split = chord::cubic::yielded_cells(cells, section, 0.125);
  ASSERT_EQ(split.cells.size(), 3u);
  EXPECT_DOUBLE_EQ(split.cells[0].a, 0.0);
  EXPECT_DOUBLE_EQ(split.cells[0].b, 0.25);
  EXPECT_DOUBLE_EQ(split.cells[1].a, 0.25);
  EXPECT_DOUBLE_EQ(split.cells[1].b, 0.5);
  EXPECT_DOUBLE_EQ(split.cells[2].b, 1.0);
  EXPECT_EQ(split.yielded, (std::vector<bool>{true, false, false}));
  EXPECT_DOUBLE_EQ(split.worst, thesis.worst) << "the worst of the pattern's own cells";

  // Finer: [0.125, 0.25] splits too, into [0.125, 0.1875] (its Gauss sections 0.138, 0.174:
  // 1.16, 1.04) and [0.1875, 0.25] (0.201, 0.237: 0.96, 0.84), the front between them.
  const chord::cubic::YieldedCells fine = chord::cubic::yielded_cells(cells, section, 0.0625);
  ASSERT_EQ(fine.cells.size(), 5u);
  EXPECT_DOUBLE_EQ(fine.cells[0].b, 0.125);
  EXPECT_DOUBLE_EQ(fine.cells[1].b, 0.1875);
  EXPECT_DOUBLE_EQ(fine.cells[2].b, 0.25);
  EXPECT_EQ(fine.yielded, (std::vector<bool>{true, true, false, false, false}));

  // The replacement (fig. 3.15): a cubic over [0, 0.25], one elastic quartic over the rest
  // that keeps checking [0.25, 0.5] and [0.5, 1] (in fractions of its own length).
  const auto pieces = chord::cubic::spread_pieces(split.cells, split.yielded);
  ASSERT_EQ(pieces.size(), 2u);
  EXPECT_TRUE(pieces[0].cubic);
  EXPECT_DOUBLE_EQ(pieces[0].b, 0.25);
  EXPECT_FALSE(pieces[1].cubic);
  ASSERT_EQ(pieces[1].cells.size(), 2u);
  EXPECT_NEAR(pieces[1].cells[0].b, 1.0 / 3.0, 1e-15);
}

// A cell whose two Gauss sections both yield is not split; one that yields only at its own
// Gauss section (a narrow peak no half's Gauss sections see) yields whole, as without the
// splitting (no yielded part would be left to insert).
TEST(SpreadPattern, OnlyACellHoldingTheFrontSplits) {
  const auto cells = chord::cubic::potential_cubics({1});
  const double g = 0.5 * (1.0 - 1.0 / std::sqrt(3.0));
  const chord::cubic::YieldedCells both = chord::cubic::yielded_cells(
      cells, [](double) { return 1.1; }, 0.01);
  ASSERT_EQ(both.cells.size(), 1u);
  EXPECT_TRUE(both.yielded[0]);
  const chord::cubic::YieldedCells narrow = chord::cubic::yielded_cells(
      cells, [g](double x) { return std::abs(x - g) < 1e-3 ? 1.1 : 0.5; }, 0.01);
  ASSERT_EQ(narrow.cells.size(), 1u);
  EXPECT_DOUBLE_EQ(narrow.cells[0].b, 1.0);
  EXPECT_TRUE(narrow.yielded[0]);
  const chord::cubic::YieldedCells none = chord::cubic::yielded_cells(
      cells, [](double) { return 0.9; }, 0.01);
  EXPECT_FALSE(none.any());
}

// Pure uniform bending of a straight member, end rotations ∓θ: M = (EI/L)·2θ exactly (the
// quartic reproduces constant curvature), so the extreme-fibre stress is M·c/I = E·c·2θ/L
// at every section: yield exactly when θ reaches fy·L/(2·E·c).
TEST(SpreadElement, YieldCheckAtTheExtremeFibreMatchesUniformBending) {
  auto e = member({1, 1, 1, 1});
  const double theta_y = kFy * kL / (2.0 * kE * 0.5 * kD);
  chord::beam::Vector6d u;
  // End 2 moved axially to cancel the bowing's tension (F = 0, so M is the only stress).
  auto bend = [&](double theta) {
    u << 0, 0, -theta, 0, 0, theta;
    for (int it = 0; it < 20; ++it) {
      trial(*e, u);
      u(3) -= e->trial_chord_force()(2) * kL / e->local().section().EA;
    }
    trial(*e, u);
    ASSERT_LT(std::abs(e->trial_chord_force()(2)), 1e-6 * kFy * kB * kD);
  };
  bend(0.98 * theta_y);
  for (const auto& c : e->cells()) EXPECT_NEAR(spread_test::cell_utilisation(*e, c), 0.98, 1e-6);
  chord_test::FakeRefinementContext ctx;
  ctx.position = {{0, 0, 0}, {kL, 0, 0}};
  ctx.displacement = {Vector::Zero(3), Vector::Zero(3)};
  EXPECT_TRUE(e->refine(ctx).elements.empty()) << "elastic: no refinement";
  bend(1.02 * theta_y);
  EXPECT_EQ(e->refine(ctx).elements.size(), 4u) << "every potential cubic yields";
}

// State transfer (3.4.2.2): an imperfect beam-column bent in double curvature under axial
// compression, with the yielded zones at its ends. The children (cubic at the ends, quartic
// between) adopt the last equilibrium from the nodes the parent's deflected shape gives
// (eq. 2.19). Out of balance at the new nodes must be small against the member's forces, and
// the end forces must be the parent's. Tolerance: the children read the curvature of the
// parent's displacement field, EI·v''(x), which for the single displacement-based quartic
// differs from its equilibrium moment (eq. 3.49) by a few per cent under this axial force;
// the moment out of balance is asked to stay within 1.5 times the parent's largest such
// difference (the children's own shapes add a little), and the forces within 1 % of F. The
// re-application of the step removes it (3.4.2.2).
TEST(SpreadElement, RefinedElementsAreInEquilibriumAtTheLastEquilibrium) {
  auto e = member({1, 2, 3, 2, 1, 1, 2, 3, 2, 1}, {3.0, 4.0, 3.0});
  const double theta_y = kFy * kL / (2.0 * kE * 0.5 * kD);
  chord::beam::Vector6d committed, now;
  // Sway-like double curvature with shortening: end 2 moved down, both ends fixed in rotation.
  // End moments 6EIδ/L² give a bending utilisation 3δ/(Lθy) = 0.6 and the axial stress 0.25fy:
  // elastic at the last equilibrium; the trial (1.3 times) yields near the ends only.
  const double sway = -0.6 * theta_y * kL / 3.0, shorten = -0.25 * kFy / kE * kL;
  committed << 0, 0, 0, shorten, sway, 0;
  now = 1.3 * committed;
  trial(*e, committed);
  e->commit();
  const chord::beam::Vector6d parent = e->committed_global_force();
  trial(*e, now);
  chord_test::FakeRefinementContext ctx;
  ctx.position = {{0, 0, 0}, {kL, 0, 0}};
  ctx.displacement = {committed.head<3>(), committed.tail<3>()};
  const chord::Refinement r = e->refine(ctx);
  spread_test::expect_cubics_at_the_ends_only(r);
  if (HasFatalFailure()) return;

  const double M = std::max(std::abs(parent(2)), std::abs(parent(5)));
  const double F = std::abs(parent(3));
  ASSERT_GT(M, 0.0);
  ASSERT_GT(F, 0.0);
  // The parent's own discretisation error in the moment: its curvature moment EI·v''(x)
  // against the equilibrium moment of eq. 3.49 (the quartic is displacement-based).
  const auto& q = e->local();
  const Eigen::Vector3d qc = e->committed_chord_displacement();
  const double error = spread_test::moment_error(kL, q.section().EI, e->committed_chord_force(),
                                                 {qc(0), qc(1), q.committed_t()}, q.imperfection());
  ASSERT_GT(error, 0.0);
  EXPECT_LT(error, 0.05 * M) << "a parent shape the quartic represents well";
  const auto sums = spread_test::nodal_sums<SpreadElement2d, 3>(r);
  for (const auto& [node, f] : sums) {
    Eigen::Vector3d expected = Eigen::Vector3d::Zero();
    if (node == 0) expected = parent.head<3>();
    if (node == 1) expected = parent.tail<3>();
    EXPECT_NEAR(f(0), expected(0), 0.01 * F) << "node " << node;
    EXPECT_NEAR(f(1), expected(1), 0.01 * F) << "node " << node;
    EXPECT_NEAR(f(2), expected(2), 1.5 * error) << "node " << node;
  }
  // The new nodes lie on the deflected shape and carry its rotation.
  for (std::size_t n = 2; n < ctx.position.size(); ++n)
    EXPECT_LT(std::abs(ctx.position[n].y()), 5.0) << "on the imperfect initial shape";
}

// Antisymmetric bending (θ1 = θ2 = θ): M = 6EIθ/L at the ends, linear, zero at mid-length;
// the extreme-fibre utilisation is 3(θ/θy)|1 − 2x/L|. Committed θ = 0.3θy (elastic), trial
// 0.4θy; the element's refinement there, `ctx` holding the committed state.
chord::Refinement refine_in_antisymmetric_bending(SpreadElement2d& e,
                                                  chord_test::FakeRefinementContext& ctx) {
  const double theta_y = kFy * kL / (2.0 * kE * 0.5 * kD);
  chord::beam::Vector6d u;
  u << 0, 0, 0.4 * theta_y, 0, 0, 0.4 * theta_y;
  const chord::beam::Vector6d c = u * (0.3 / 0.4);
  trial(e, c);
  e.commit();
  trial(e, u);
  ctx.position = {{0, 0, 0}, {kL, 0, 0}};
  ctx.displacement = {c.head<3>(), c.tail<3>()};
  return e.refine(ctx);
}

// The quartic children check only the potential cubics left to them, in their own length.
TEST(SpreadElement, QuarticChildrenRememberTheirSections) {
  // Only the end potential cubics' outer Gauss sections (x = 0.026L) reach 1.
  auto e = member({1, 1, 1, 1, 1, 1, 1, 1});
  chord_test::FakeRefinementContext ctx;
  const chord::Refinement r = refine_in_antisymmetric_bending(*e, ctx);
  spread_test::expect_middle_keeps_six_cells<SpreadElement2d>(r);
}

// The element splits a potential cubic toward the yield front when asked (front_cell L/32):
// the antisymmetric bending above, utilisation 1.2|1 − 2x/L|, front at x = L/12. The end cell
// [0, L/8] yields at its outer Gauss section only; its half [0, L/16] yields at both (cubic);
// [L/16, L/8] holds the front and splits into [L/16, 3L/32] (0.0691L, 0.0871L: 1.03, 0.99 —
// front, smallest width: cubic) and [3L/32, L/8] (elastic: a potential cubic of the quartic
// between). Symmetric at end 2: cubic, cubic, quartic, cubic, cubic.
TEST(SpreadElement, PartlyYieldedEndCellsSplitTowardTheFront) {
  auto e = member({1, 1, 1, 1, 1, 1, 1, 1}, {0, 0, 0}, kL / 32.0);
  chord_test::FakeRefinementContext ctx;
  const chord::Refinement r = refine_in_antisymmetric_bending(*e, ctx);
  spread_test::expect_end_cells_split_toward_the_front<SpreadElement2d>(r, ctx.position, kL, 1e-9);
}

}  // namespace
