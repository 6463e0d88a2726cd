#pragma once
/// \file fibre_yield.hpp
/// First yield of a section of several materials (fibre and reinforced-concrete sections) for
/// the subdivision check of quartic_spread (thesis 3.4.2.1). The thesis checks σ = |F|/A +
/// |M|c/I against the one yield stress of a steel section; a fibre section has a material per
/// fibre, and concrete has no yield stress: it cracks in tension and turns nonlinear
/// gradually in compression. So here each fibre is checked against its own material's
/// elastic limit, with the elastic strain the quartic implies there,
///   ε(y, z) = F/(E·A) − y·Mz/(E·Iz) − z·My/(E·Iy),   σ = E_f·ε
/// (E·A, E·Iz, E·Iy the section's E-weighted rigidities about its E-weighted centroid, E_f
/// the fibre's initial modulus), and a fibre yields when σ reaches its first-yield stress in
/// that sense (tension or compression). The first-yield stresses of a material come from a
/// monotonic probe of a virgin copy (first_yield_stresses): the stress where the secant
/// modulus σ/ε has fallen to first_yield_secant · E0, 95 %, given as the elastic stress E0·ε
/// at that strain. That is 1.05 fy for bilinear steel (the strain where the stress has fallen
/// 5 % below the elastic line), about fy for Menegotto–Pinto steel, the tensile strength for
/// concrete (cracking: the secant drops at once), and 0.2 fc in compression for the
/// Kent–Scott–Park/Mander parabolas (secant E0(1 − η/2), η = ε/εc0, E0 = 2fc/εc0: η = 0.1,
/// true stress 0.19 fc): where a linear section stops being a fair model. A law that stays
/// linear to the probe's limit (elastic) never yields.

#include <chord_beam/section_shape.hpp>
#include <algorithm>
#include <array>
#include <chord/material.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace chord::cubic {

/// Secant fraction of E0 that marks first yield of a fibre's material.
inline constexpr double first_yield_secant = 0.95;

/// {tension, compression} first-yield stresses of a material as elastic stresses E0·ε_y (both
/// > 0; +∞ when the law stays linear up to a strain of ±5 %), ε_y the strain where the secant
/// σ/ε of a monotonic probe of a fresh copy has fallen to first_yield_secant · E0: trial
/// strains from the virgin state (each measured from it, nothing committed), scanned in steps
/// of 1e-5 and refined by bisection.
inline std::array<double, 2> first_yield_stresses(const UniaxialMaterial& material) {
  std::array<double, 2> out{std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::infinity()};
  const double E0 = material.young_modulus();
  if (!(E0 > 0.0)) return out;
  const std::unique_ptr<UniaxialMaterial> m = material.fresh_copy();
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    auto departed = [&](double e) {
      const double s = m->trial(sign * e).stress;
      m->revert();
      return !(sign * s >= first_yield_secant * E0 * e);
    };
    constexpr double step = 1e-5, limit = 0.05;
    double lo = 0.0;
    for (double e = step; e <= limit + 0.5 * step; e += step) {
      if (departed(e)) {
        double hi = e;
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (departed(mid) ? hi : lo) = mid;
        }
        out[static_cast<std::size_t>(side)] = E0 * lo;
        break;
      }
      lo = e;
    }
  }
  return out;
}

/// One fibre of the check: position from the E-weighted centroid, initial modulus and
/// first-yield stresses (> 0) in tension and compression.
struct FibreLimit {
  double y = 0.0, z = 0.0, E = 0.0, tension = 0.0, compression = 0.0;
};

/// The per-fibre first-yield check (see the file comment).
struct FibreYieldCheck {
  double EA = 0.0, EIz = 0.0, EIy = 0.0;  ///< E-weighted rigidities (EIy: 3D only)
  std::vector<FibreLimit> fibres;

  bool empty() const { return fibres.empty(); }

  /// Largest σ/(first-yield stress) over the fibres for section forces F (tension > 0), Mz
  /// (conjugate to κv) and My (to κw; 0 in 2D).
  double utilisation(double F, double Mz, double My = 0.0) const {
    const double e0 = F / EA, kz = Mz / EIz, ky = EIy > 0.0 ? My / EIy : 0.0;
    double worst = 0.0;
    for (const FibreLimit& f : fibres) {
      const double sigma = f.E * (e0 - f.y * kz - f.z * ky);
      worst = std::max(worst, sigma >= 0.0 ? sigma / f.tension : -sigma / f.compression);
    }
    return worst;
  }
};

}  // namespace chord::cubic
