// Moment–curvature of a reinforced-concrete section under constant axial load: chord (the
// rc_rectangular fibres, integrated by the cubic element's Gauss section with one material
// per fibre) against an independent strain-compatibility integration written here (its own
// strips of core and cover concrete and its own bars, the same concrete_steel laws), to 0.1 %.

#include <gtest/gtest.h>

#ifdef CHORD_HAVE_CONCRETE_STEEL

#include <chord/params.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include <chord_cubic/cubic_plastic.hpp>
#include "flow_yaml.hpp"
#include <chord_sections/rc_sections.hpp>

namespace {

using chord::UniaxialMaterial;

chord::ParamSet params(const chord::ParamSchema& schema, const std::string& yaml) {
  return chord::validate(schema, "material 'm'", sections_test::flow_yaml(yaml));
}

// Cover: Kent–Scott–Park concrete; core: Mander confined concrete; bars: Menegotto–Pinto.
std::unique_ptr<UniaxialMaterial> law(const std::string& name) {
  using namespace chord::concrete_steel;
  if (name == "cover")
    return make_concrete(params(concrete_schema(), "{fc: -30, eps_c0: -0.002, eps_cu: -0.0035}"));
  if (name == "core")
    return make_confined_concrete(params(confined_concrete_schema(),
                                         "{fc: -30, Ec: 27400, fcc: -39, eps_cu: -0.015, ft: 3}"));
  if (name == "steel")
    return make_menegotto_pinto(params(menegotto_pinto_schema(), "{fy: 420, E: 200000, b: 0.01}"));
  return nullptr;
}

class Context : public chord::SectionContext {
 public:
  std::unique_ptr<UniaxialMaterial> material(const std::string& name) const override {
    return law(name);
  }
};

constexpr double kB = 300, kH = 500, kCover = 40, kBar = 20;
constexpr double kP = -0.2 * 30 * kB * kH;  // N: constant axial compression, 0.2 fc Ag

/// Axial force and moment (conjugate to κ: M = −∫σ y) of a section at (ε0, κ), and
/// ∂F/∂ε0; `commit` accepts the state.
struct SectionLaw {
  std::function<std::array<double, 3>(double eps0, double kappa)> trial;
  std::function<void()> commit;
};

/// Moments along κ = k·dκ (k = 1..n) at axial force P: Newton on ε0 at each κ, from the
/// committed state of the last step.
std::vector<double> moment_curvature(SectionLaw s, double dk, int n) {
  std::vector<double> M;
  double eps = 0.0;
  for (int k = 1; k <= n; ++k) {
    const double kappa = k * dk;
    std::array<double, 3> r{};
    for (int it = 0; it < 100; ++it) {
      r = s.trial(eps, kappa);
      const double g = r[0] - kP;
      if (std::abs(g) <= 1e-9 * std::abs(kP)) break;
      eps -= g / r[2];
    }
    EXPECT_NEAR(r[0], kP, 1e-6 * std::abs(kP)) << "no equilibrium at step " << k;
    s.commit();
    M.push_back(r[1]);
  }
  return M;
}

/// chord: the rc_rectangular section's 2D monitoring points through GaussSection<2>.
SectionLaw chord_law(const chord::Section& section) {
  auto owned = std::make_shared<std::vector<std::unique_ptr<UniaxialMaterial>>>();
  std::vector<const UniaxialMaterial*> protos;
  for (int k = 0; k < section.material_count(); ++k) {
    owned->push_back(section.point_material(k));
    protos.push_back(owned->back().get());
  }
  auto g = std::make_shared<chord::cubic::GaussSection<2>>(section.monitoring_points(2, 0), protos);
  return {[g, owned](double e, double k) {
            Eigen::Matrix2d D;
            const Eigen::Vector2d S = g->trial(Eigen::Vector2d(e, k), &D);
            return std::array<double, 3>{S(0), S(1), D(0, 0)};
          },
          [g] { g->commit(); }};
}

}  // namespace

TEST(RcMomentCurvature, ChordAgreesWithAnIndependentIntegrationToOnePerMille) {
  const auto section = chord::sections::make_rc_rectangular(
      Context{}, chord::validate(chord::sections::rc_rectangular_schema(), "section 'col'",
                                 sections_test::flow_yaml(
                                     "{width: 300, depth: 500, cover: 40, core_material: core, "
                                     "cover_material: cover, steel: steel, top: {bars: 3, "
                                     "diameter: 20}, bottom: {bars: 3, diameter: 20}, "
                                     "core_divisions: [105, 1], cover_divisions: 10}")));

  // Independent: 4000 strips over the depth, each split into core (|y| < h/2 − c, width
  // b − 2c) and cover concrete, and the two layers of three bars at y = ±(h/2 − c); each
  // strip and bar its own copy of the law, strain ε0 − y κ at its centre.
  struct Ref {
    std::vector<double> y, a, committed, trial;
    std::vector<std::unique_ptr<UniaxialMaterial>> m;
  };
  auto ref = std::make_shared<Ref>();
  {
    const int n = 4000;
    const double dy = kH / n, yc = kH / 2 - kCover;
    auto add = [&](double y, double a, const std::string& name) {
      ref->y.push_back(y);
      ref->a.push_back(a);
      ref->m.push_back(law(name));
    };
    for (int i = 0; i < n; ++i) {
      const double y = -kH / 2 + (i + 0.5) * dy;
      const double core_width = std::abs(y) < yc ? kB - 2 * kCover : 0.0;
      if (core_width > 0) add(y, core_width * dy, "core");
      add(y, (kB - core_width) * dy, "cover");
    }
    const double ab = std::numbers::pi * kBar * kBar / 4;
    add(yc, 3 * ab, "steel");
    add(-yc, 3 * ab, "steel");
    ref->committed.assign(ref->y.size(), 0.0);
    ref->trial = ref->committed;
  }
  SectionLaw reference{[ref](double e, double k) {
                         std::array<double, 3> out{0, 0, 0};
                         for (std::size_t i = 0; i < ref->y.size(); ++i) {
                           ref->trial[i] = e - ref->y[i] * k;
                           const auto r = ref->m[i]->trial(ref->trial[i] - ref->committed[i]);
                           out[0] += ref->a[i] * r.stress;
                           out[1] -= ref->a[i] * r.stress * ref->y[i];
                           out[2] += ref->a[i] * r.tangent;
                         }
                         return out;
                       },
                       [ref] {
                         for (auto& m : ref->m) m->commit();
                         ref->committed = ref->trial;
                       }};

  // Curvature to 6e-5 /mm (extreme-fibre strains of about -0.012 and +0.018: the cover
  // crushed, the core past its peak, the bars well into hardening), 120 steps.
  const double dk = 5e-7;
  const int steps = 120;
  const std::vector<double> Mc = moment_curvature(chord_law(*section), dk, steps);
  const std::vector<double> Mr = moment_curvature(reference, dk, steps);
  double worst = 0, peak_c = 0, peak_r = 0;
  for (int k = 0; k < steps; ++k) {
    worst = std::max(worst, std::abs(Mc[k] - Mr[k]) / std::abs(Mr[k]));
    peak_c = std::max(peak_c, Mc[k]);
    peak_r = std::max(peak_r, Mr[k]);
  }
  std::printf(
      "RC moment-curvature: %zu chord fibres (2D layers), peak M %.6g vs %.6g N mm, "
      "largest difference %.3e of M\n",
      section->monitoring_points(2, 0).size(), peak_c, peak_r, worst);
  // 0.1 %: chord's layers (105 in the core, 10 in each 40 mm cover) against 4000 strips; the
  // midpoint rule's error falls as the square of the layer thickness, about 1e-4 here.
  EXPECT_LE(worst, 1e-3);
  EXPECT_NEAR(peak_c, peak_r, 1e-3 * peak_r);
  // The curve is not trivial: the bars yield (peak near the flexural strength of the
  // section, about 3.4e8 N mm, far above its cracking moment of about 0.4e8).
  EXPECT_GT(peak_r, 2.0e8);
}

#endif  // CHORD_HAVE_CONCRETE_STEEL
