// Interaction surface of the plastic-hinge element (thesis 3.2.1.1, eq. 3.4–3.6).
#include <gtest/gtest.h>

#include <chord_beam/interaction_surface.hpp>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace {

using chord::beam::InteractionSurface;
using chord::beam::PlasticSectionShape;
namespace plastic = chord::beam::plastic;

constexpr double kFy = 275.0;

struct Case {
  std::string name;
  PlasticSectionShape shape;
  double Mpy, Mpz;  // exact closed-form plastic moments
};

std::vector<Case> cases() {
  const double b = 0.1, d = 0.3;
  const double D = 0.3, t = 0.01;
  const double bf = 0.2, tf = 0.015, hw = 0.37, tw = 0.009;
  const double chs = kFy * (D * D * D - std::pow(D - 2 * t, 3)) / 6.0;
  return {
      {"rectangle", PlasticSectionShape::rectangle(b, d), kFy * d * b * b / 4, kFy * b * d * d / 4},
      {"circular_hollow", PlasticSectionShape::circular_hollow(D, t), chs, chs},
      {"i_section", PlasticSectionShape::i_section(bf, tf, hw, tw),
       kFy * (2 * tf * bf * bf / 4 + hw * tw * tw / 4), kFy * (bf * tf * (hw + tf) + tw * hw * hw / 4)},
  };
}

TEST(InteractionSurface, PlasticMomentsAreExact) {
  for (const auto& c : cases()) {
    const auto s = InteractionSurface::fit(c.shape, kFy);
    EXPECT_NEAR(s.f1(0.0), c.Mpz, 1e-12 * c.Mpz) << c.name;
    EXPECT_NEAR(s.f2(0.0), c.Mpy, 1e-12 * c.Mpy) << c.name;
    EXPECT_NEAR(s.squash_load(), kFy * plastic::area(c.shape), 1e-12 * s.squash_load());
    EXPECT_NEAR(s.f1(s.squash_load()), 0.0, 1e-12 * c.Mpz) << c.name;
    EXPECT_NEAR(s.f2(-s.squash_load()), 0.0, 1e-12 * c.Mpy) << c.name;
  }
}

TEST(InteractionSurface, ReducedMomentsAreC1AndConvex) {
  for (const auto& c : cases()) {
    const auto s = InteractionSurface::fit(c.shape, kFy);
    std::vector<const chord::beam::PiecewiseCubic*> curves{&s.f1_curve(), &s.f2_curve()};
    for (std::size_t k = 0; k < s.psi_levels().size(); ++k) curves.push_back(&s.psi_curve(k));
    for (const auto* curve : curves) {
      for (int j = 1; j <= 2; ++j) {
        const double x = curve->x[static_cast<std::size_t>(j)];
        const double eps = 1e-12;
        EXPECT_NEAR((*curve)(x - eps), (*curve)(x + eps), 1e-9) << c.name;
        EXPECT_NEAR(curve->derivative(x - eps), curve->derivative(x + eps), 1e-9) << c.name;
      }
    }
    // Slope continuity across F = 0: f is even with f'(0) = 0.
    EXPECT_EQ(s.f1_curve().derivative(0.0), 0.0) << c.name;
    EXPECT_EQ(s.f2_curve().derivative(0.0), 0.0) << c.name;
    EXPECT_NEAR(s.f1_derivative(-1e-12 * s.squash_load()), s.f1_derivative(1e-12 * s.squash_load()),
                1e-9 * s.plastic_moment_z() / s.squash_load());
    for (int k = 0; k <= 2000; ++k) {
      const double F = s.squash_load() * (-1.0 + k / 1000.0) * 0.9999999;
      EXPECT_LE(s.f1_second_derivative(F), 1e-12 * s.plastic_moment_z()) << c.name << " F " << F;
      EXPECT_LE(s.f2_second_derivative(F), 1e-12 * s.plastic_moment_y()) << c.name << " F " << F;
    }
  }
}

// "Within 1 %": for a point X of the exact fully plastic surface, in normalized coordinates
// (F/Fp, My/Mpy, Mz/Mpz), the fitted surface crosses the ray through X at ρ X with
// |ρ − 1| ≤ 0.01 (relative radial distance).
double max_radial_error(const Case& c, const InteractionSurface& s, bool check) {
  double worst = 0.0, worst_theta = 0.0, worst_p = 0.0, worst_phi = 0.0;
  for (int i = 0; i <= 90; ++i) {
    const double theta = std::numbers::pi / 2 * i / 90.0;
    const double rho = plastic::extent(c.shape, theta);
    for (int k = 0; k <= 49; ++k) {
      const auto r = plastic::stress_block(c.shape, kFy, theta, -rho * k / 50.0);
      const double err = std::abs(s.radial_ratio(r.F, r.My, r.Mz) - 1.0);
      if (std::abs(r.F) <= 0.95 * s.squash_load())
        worst_phi = std::max(worst_phi, std::abs(s.value(r.F, r.My, r.Mz) - 1.0));
      if (err > worst) {
        worst = err;
        worst_theta = theta * 180 / std::numbers::pi;
        worst_p = r.F / s.squash_load();
      }
      if (check) {
        EXPECT_LE(err, 0.01) << c.name << " theta " << theta << " F/Fp " << r.F / s.squash_load();
      }
    }
  }
  std::printf("%s (%s): max radial error %.4f%% (NA angle %.0f deg, F/Fp %.3f); max |phi-1| "
              "(moment error at fixed F, |F|/Fp <= 0.95) %.4f%%; curve fit errors f1 %.2e f2 %.2e psi %.2e\n",
              c.name.c_str(), check ? "default" : "thesis", 100 * worst, worst_theta, worst_p,
              100 * worst_phi,
              s.f1_fit_error(), s.f2_fit_error(), s.psi_fit_error());
  return worst;
}

// The thesis form (ψ fitted at F = 0 only) is exact on the F = 0 plane and on the uniaxial
// curves, but not in between for rectangles and I-sections: reported, bounded loosely.
TEST(InteractionSurface, ThesisFormErrorIsReported) {
  for (const auto& c : cases()) {
    const auto s =
        InteractionSurface::fit(c.shape, kFy, chord::beam::InteractionSurfaceOptions::thesis());
    EXPECT_LE(max_radial_error(c, s, false), 0.15) << c.name;
  }
}

TEST(InteractionSurface, FitWithinOnePercentOfExactSurface) {
  for (const auto& c : cases()) {
    const auto s = InteractionSurface::fit(c.shape, kFy);
    max_radial_error(c, s, true);
  }
}

TEST(InteractionSurface, ValueAndGradient) {
  for (const auto& c : cases())
    for (const double level : {0.3, -0.62, 0.9}) {
      const auto s = InteractionSurface::fit(c.shape, kFy);
      const double F = level * s.squash_load();
      // Put the point on the surface by radial scaling of the moments (φ is degree 1 in them).
      const double phi0 = s.value(F, 0.4 * s.f2(F), -0.8 * s.f1(F));
      const double my = 0.4 * s.f2(F) / phi0, mz = -0.8 * s.f1(F) / phi0;
      EXPECT_NEAR(s.value(F, my, mz), 1.0, 1e-12);
      EXPECT_NEAR(s.value(F, 0.5 * my, 0.5 * mz), 0.5, 1e-12);
      const auto g = s.gradient(F, my, mz);
      const double hF = 1e-7 * s.squash_load(), hMy = 1e-7 * s.plastic_moment_y(),
                   hMz = 1e-7 * s.plastic_moment_z();
      const double gF = (s.value(F + hF, my, mz) - s.value(F - hF, my, mz)) / (2 * hF);
      const double gy = (s.value(F, my + hMy, mz) - s.value(F, my - hMy, mz)) / (2 * hMy);
      const double gz = (s.value(F, my, mz + hMz) - s.value(F, my, mz - hMz)) / (2 * hMz);
      EXPECT_NEAR(g(0), gF, 1e-5 * g.norm() * s.plastic_moment_z() / s.squash_load()) << c.name;
      EXPECT_NEAR(g(1), gy, 1e-5 * std::abs(g(1)) + 1e-9 * g.norm()) << c.name;
      EXPECT_NEAR(g(2), gz, 1e-5 * std::abs(g(2)) + 1e-9 * g.norm()) << c.name;
      EXPECT_NEAR(s.radial_ratio(F, my, mz), 1.0, 1e-10) << c.name;
      EXPECT_NEAR(s.radial_ratio(0.5 * F, 0.5 * my, 0.5 * mz), 0.5, 1e-10) << c.name;
    }
}

}  // namespace
