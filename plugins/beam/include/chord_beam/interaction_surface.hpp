#pragma once
/// \file interaction_surface.hpp
/// Axial–biaxial plastic interaction surface of a section (thesis 3.2.1.1, eq. 3.4–3.6), for
/// the plastic-hinge quartic element (thesis 3.2). Header-only; computed once per section.
///
/// Local axes as in plugins/sections/section_geometry.hpp: y across the depth (web of an
/// I-section), z across the width (flanges). Mz = ∫σ y dA (bending in the x–y plane),
/// My = ∫σ z dA. The surface of eq. 3.4–3.6 is symmetric in the sign of F, My and Mz: exact
/// in form for doubly symmetric sections. A section not balanced about its centroid in a
/// bending direction (plastic neutral axis off the centroid, or unequal extents: a tee about
/// z, a channel about y, an angle, a fibre section of several yield stresses) has an exact
/// interaction that is only centrally symmetric (M(F) for sagging ≠ M(F) for hogging at the
/// same F ≠ 0). For those the plastic moments are still exact (neutral axis at the plastic
/// neutral axis, found by bisection) and f1, f2, ψ are fitted to both branches together
/// (fit_unbalanced_moment, fit_unbalanced_psi): the one even function lies between the
/// branches, so the surface is approximate there by about half their difference (reported
/// by the fit errors); doubly symmetric sections take the original, unchanged path.
///
/// Reconstruction of eq. 3.4–3.6 (the OCR of the thesis is garbled there):
///   (3.4)  Mz = f1(F): reduced plastic moment about z;  My = f2(F): about y;
///          f3(my', mz') = 1: biaxial interaction at F = 0 in non-dimensional moments.
///   (3.5)  φ = f3( My / f2(F), Mz / f1(F) ) = 1 on the surface (the F = 0 biaxial shape is
///          kept at every F, scaled by the reduced plastic moments).
///   (3.6)  f3 = m / ψ(cb),  m = √(my'² + mz'²),  cb = mz'² / m²  ∈ [0, 1],
///          with my' = My/f2(F), mz' = Mz/f1(F). ψ is three cubics over three adjacent
///          intervals of cb ("bending direction"); ψ ≡ 1 is the circle. Using the squared
///          cosine makes ψ(cb) automatically smooth and symmetric about the moment axes.
/// f1 and f2 are even in F; on |F|/Fp ∈ [0, 1] each is three cubics over three intervals,
/// written in Hermite form so that values and slopes are continuous at the two joints (and
/// f'(0) = 0, so also across F = 0). The node values are the exact fully plastic values
/// (so f(0) = Mp exactly and f(Fp) = 0); the node slopes are least-squares fitted to the
/// exact curve and the joints are chosen from a grid, keeping only fits with f'' ≤ 0 on
/// every interval (convexity, thesis 3.2.1.1). ψ is fitted the same way over cb (values exact
/// at the nodes, including cb = 0 and 1, which are 1 at F = 0; slopes least squares; no
/// convexity constraint). The thesis fits ψ at F = 0 only; see InteractionSurfaceOptions for
/// the default extension that fits ψ at several axial levels (needed for 1 % accuracy).
///
/// The exact fully plastic resultants come from the rigid-plastic stress block σ = ±fy on
/// either side of a straight neutral axis, integrated in closed form: rectangles (the I-section
/// is three) are clipped by the half-plane and integrated as polygons; the circular hollow
/// section uses the closed-form circular segment.

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chord/section.hpp>
#include <chord_beam/section_shape.hpp>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace chord::beam {

/// Geometry of a doubly symmetric section as rectangles and annuli about its centroid (the
/// kernel's SectionOutline, which every geometric section plugin gives).
struct PlasticSectionShape {
  SectionOutline outline;

  static PlasticSectionShape rectangle(double b, double d) {
    return {{{{-d / 2, d / 2, -b / 2, b / 2}}, {}}};
  }
  static PlasticSectionShape circular_hollow(double D, double t) {
    return {{{}, {{D / 2, D / 2 - t}}}};
  }
  static PlasticSectionShape i_section(double bf, double tf, double hw, double tw) {
    const double h = hw / 2, top = h + tf;
    return {
        {{{-top, -h, -bf / 2, bf / 2}, {-h, h, -tw / 2, tw / 2}, {h, top, -bf / 2, bf / 2}}, {}}};
  }
};

namespace plastic {

/// Stress resultants of a fully plastic stress block.
struct Resultants {
  double F = 0.0;
  double My = 0.0;  ///< ∫σ z dA
  double Mz = 0.0;  ///< ∫σ y dA
};

namespace detail {

using Box = SectionOutline::Rectangle;

/// Area and first moments (∫y, ∫z) of the part of a box where ny·y + nz·z ≥ c
/// (Sutherland–Hodgman clip of the box, then the polygon (shoelace) formulas).
inline std::array<double, 3> clipped_box(const Box& b, double ny, double nz, double c) {
  const std::array<std::array<double, 2>, 4> v{
      {{b.y0, b.z0}, {b.y1, b.z0}, {b.y1, b.z1}, {b.y0, b.z1}}};
  std::vector<std::array<double, 2>> poly;
  for (std::size_t i = 0; i < 4; ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % 4];
    const double dp = ny * p[0] + nz * p[1] - c;
    const double dq = ny * q[0] + nz * q[1] - c;
    if (dp >= 0) poly.push_back(p);
    if ((dp >= 0) != (dq >= 0)) {
      const double t = dp / (dp - dq);
      poly.push_back({p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])});
    }
  }
  double a2 = 0, sy6 = 0, sz6 = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const auto& p = poly[i];
    const auto& q = poly[(i + 1) % poly.size()];
    const double cr = p[0] * q[1] - q[0] * p[1];
    a2 += cr;
    sy6 += (p[0] + q[0]) * cr;
    sz6 += (p[1] + q[1]) * cr;
  }
  return {a2 / 2, sy6 / 6, sz6 / 6};
}

/// Area and first moment along n of the part of a disc of radius r where n·x ≥ c.
inline std::array<double, 2> disc_segment(double r, double c) {
  if (c >= r) return {0.0, 0.0};
  if (c <= -r) return {std::numbers::pi * r * r, 0.0};
  const double h = std::sqrt(r * r - c * c);
  return {r * r * std::acos(c / r) - c * h, 2.0 / 3.0 * h * h * h};
}

}  // namespace detail

/// Area of the section.
inline double area(const PlasticSectionShape& s) {
  double a = 0;
  for (const auto& r : s.outline.annuli)
    a += std::numbers::pi * (r.outer_radius * r.outer_radius - r.inner_radius * r.inner_radius);
  for (const auto& b : s.outline.rectangles) a += (b.y1 - b.y0) * (b.z1 - b.z0);
  return a;
}

/// Total first moments {∫y dA, ∫z dA} of the outline (annuli are centred: none).
inline std::array<double, 2> first_moments(const PlasticSectionShape& s) {
  double sy = 0, sz = 0;
  for (const auto& b : s.outline.rectangles) {
    const double a = (b.y1 - b.y0) * (b.z1 - b.z0);
    sy += a * 0.5 * (b.y0 + b.y1);
    sz += a * 0.5 * (b.z0 + b.z1);
  }
  return {sy, sz};
}

/// max of n·x over the section for n = (cos θ, sin θ) in the (y, z) plane.
inline double extent(const PlasticSectionShape& s, double theta) {
  const double ny = std::cos(theta), nz = std::sin(theta);
  double e = -std::numeric_limits<double>::infinity();
  for (const auto& r : s.outline.annuli) e = std::max(e, r.outer_radius);
  for (const auto& b : s.outline.rectangles)
    e = std::max(e, std::max(ny * b.y0, ny * b.y1) + std::max(nz * b.z0, nz * b.z1));
  return e;
}

/// Fully plastic resultants: σ = +fy where n·x > c, −fy where n·x < c, n = (cos θ, sin θ)
/// in the (y, z) plane. Exact (closed form).
inline Resultants stress_block(const PlasticSectionShape& s, double fy, double theta, double c) {
  const double ny = std::cos(theta), nz = std::sin(theta);
  double ap = 0, sy = 0, sz = 0;  // area and first moments of the tension (σ = +fy) part
  for (const auto& r : s.outline.annuli) {
    const auto o = detail::disc_segment(r.outer_radius, c);
    const auto i = detail::disc_segment(r.inner_radius, c);
    ap += o[0] - i[0];
    sy += (o[1] - i[1]) * ny;
    sz += (o[1] - i[1]) * nz;
  }
  for (const auto& b : s.outline.rectangles) {
    const auto r = detail::clipped_box(b, ny, nz, c);
    ap += r[0];
    sy += r[1];
    sz += r[2];
  }
  // ∫σ y = fy (S⁺ − S⁻) = fy (2 S⁺ − S), S the total first moment: 0 about the centroid of
  // an outline of one yield stress (a fibre section's strength-weighted outline about its
  // E-weighted centroid may have S ≠ 0).
  const auto S = first_moments(s);
  return {fy * (2 * ap - area(s)), fy * (2 * sz - S[1]), fy * (2 * sy - S[0])};
}

/// Neutral-axis offset c of zero axial force for normal direction θ: 0 when the section is
/// balanced about its centroid in that direction (|F(c = 0)| ≤ 1e-12 Fp, every doubly
/// symmetric shape), otherwise found by bisection (the plastic neutral axis of an
/// unsymmetric shape, e.g. a tee bent about local z, is not through the centroid).
inline double plastic_neutral_axis(const PlasticSectionShape& s, double fy, double theta) {
  const double Fp = fy * area(s);
  if (std::abs(stress_block(s, fy, theta, 0.0).F) <= 1e-12 * Fp) return 0.0;
  const double lo = -extent(s, theta + std::numbers::pi), hi = extent(s, theta);
  double a = lo, b = hi;  // F(c) falls from +Fp at lo to −Fp at hi
  for (int k = 0; k < 200 && b - a > 1e-15 * (std::abs(a) + std::abs(b)); ++k) {
    const double mid = 0.5 * (a + b);
    (stress_block(s, fy, theta, mid).F > 0 ? a : b) = mid;
  }
  return 0.5 * (a + b);
}

/// Whether the section is symmetric for bending with neutral-axis normal θ in the sense the
/// surface of eq. 3.4–3.6 assumes: plastic neutral axis through the centroid and equal
/// extents on both sides (then M(F) is even in F).
inline bool balanced(const PlasticSectionShape& s, double fy, double theta) {
  const double e1 = extent(s, theta), e2 = extent(s, theta + std::numbers::pi);
  return plastic_neutral_axis(s, fy, theta) == 0.0 && std::abs(e1 - e2) <= 1e-12 * (e1 + e2);
}

/// Exact plastic moments at F = 0 (neutral axis at the plastic neutral axis).
inline double plastic_moment_z(const PlasticSectionShape& s, double fy) {
  return stress_block(s, fy, 0.0, plastic_neutral_axis(s, fy, 0.0)).Mz;
}
inline double plastic_moment_y(const PlasticSectionShape& s, double fy) {
  const double theta = std::numbers::pi / 2;
  return stress_block(s, fy, theta, plastic_neutral_axis(s, fy, theta)).My;
}

}  // namespace plastic

/// Three cubics over [x0, x1], [x1, x2], [x2, x3] in Hermite form (values v, slopes s at the
/// nodes): C¹ by construction.
struct PiecewiseCubic {
  std::array<double, 4> x{}, v{}, s{};

  /// Interval index and local coordinate; x outside [x0, x3] is clamped to the end interval
  /// (the cubic is extrapolated).
  int interval(double t) const { return t < x[1] ? 0 : (t < x[2] ? 1 : 2); }

  /// Hermite basis weights of (v_i, s_i, v_{i+1}, s_{i+1}) for derivative order `order`.
  static std::array<double, 4> basis(double t, double h, int order) {
    switch (order) {
      case 0:
        return {2 * t * t * t - 3 * t * t + 1, h * (t * t * t - 2 * t * t + t),
                -2 * t * t * t + 3 * t * t, h * (t * t * t - t * t)};
      case 1:
        return {(6 * t * t - 6 * t) / h, 3 * t * t - 4 * t + 1, (-6 * t * t + 6 * t) / h,
                3 * t * t - 2 * t};
      default:
        return {(12 * t - 6) / (h * h), (6 * t - 4) / h, (-12 * t + 6) / (h * h), (6 * t - 2) / h};
    }
  }

  double eval(double t, int order = 0) const {
    const int i = interval(t);
    const double h = x[i + 1] - x[i];
    const auto w = basis((t - x[i]) / h, h, order);
    return w[0] * v[i] + w[1] * s[i] + w[2] * v[i + 1] + w[3] * s[i + 1];
  }
  double operator()(double t) const { return eval(t, 0); }
  double derivative(double t) const { return eval(t, 1); }
  double second_derivative(double t) const { return eval(t, 2); }
};

namespace plastic::detail {

struct Sample {
  double x, y;
};

/// Least-squares fit of the node slopes (values fixed at `v`) of a PiecewiseCubic to samples;
/// slopes flagged in `fixed` keep the value in `s0`.
inline PiecewiseCubic fit_slopes(const std::array<double, 4>& x, const std::array<double, 4>& v,
                                 const std::array<double, 4>& s0, const std::array<bool, 4>& fixed,
                                 const std::vector<Sample>& samples) {
  PiecewiseCubic pc{x, v, s0};
  std::array<int, 4> col{-1, -1, -1, -1};
  int n = 0;
  for (int k = 0; k < 4; ++k)
    if (!fixed[static_cast<std::size_t>(k)]) col[static_cast<std::size_t>(k)] = n++;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(samples.size()), n);
  Eigen::VectorXd r(static_cast<Eigen::Index>(samples.size()));
  for (std::size_t j = 0; j < samples.size(); ++j) {
    const double t = samples[j].x;
    const int i = pc.interval(t);
    const auto ui = static_cast<std::size_t>(i);
    const double h = x[ui + 1] - x[ui];
    const auto w = PiecewiseCubic::basis((t - x[ui]) / h, h, 0);
    const auto je = static_cast<Eigen::Index>(j);
    double rest = samples[j].y - w[0] * v[ui] - w[2] * v[ui + 1];
    for (std::size_t k = 0; k < 2; ++k) {
      const std::size_t node = ui + k;
      const double wk = w[1 + 2 * k];
      if (col[node] >= 0)
        A(je, col[node]) += wk;
      else
        rest -= wk * s0[node];
    }
    r(je) = rest;
  }
  const Eigen::VectorXd sol = A.colPivHouseholderQr().solve(r);
  for (std::size_t k = 0; k < 4; ++k)
    if (col[k] >= 0) pc.s[k] = sol(col[k]);
  return pc;
}

inline double max_error(const PiecewiseCubic& pc, const std::vector<Sample>& samples) {
  double e = 0;
  for (const auto& s : samples) e = std::max(e, std::abs(pc(s.x) - s.y));
  return e;
}

inline bool concave(const PiecewiseCubic& pc) {
  for (std::size_t i = 0; i < 3; ++i) {
    const double h = pc.x[i + 1] - pc.x[i];
    const auto w0 = PiecewiseCubic::basis(0.0, h, 2), w1 = PiecewiseCubic::basis(1.0, h, 2);
    const double a = w0[0] * pc.v[i] + w0[1] * pc.s[i] + w0[2] * pc.v[i + 1] + w0[3] * pc.s[i + 1];
    const double b = w1[0] * pc.v[i] + w1[1] * pc.s[i] + w1[2] * pc.v[i + 1] + w1[3] * pc.s[i + 1];
    if (a > 1e-12 || b > 1e-12) return false;  // f'' is linear on each interval
  }
  return true;
}

/// The best of the fits with two interior nodes: nodes 0 < grid[i] < grid[j] < 1 taking the
/// values `first`, values[i], values[j], `last`, their slopes least squares but those flagged
/// in `fixed` (kept at `s0`); the one of least largest error over `samples`, among the concave
/// ones only when `concave_only` (the reduced moments f of eq. 3.4). `*error`: that error,
/// infinity when no fit qualifies.
inline PiecewiseCubic best_node_pair_fit(const std::vector<double>& grid,
                                         const std::vector<double>& values, double first,
                                         double last, const std::array<double, 4>& s0,
                                         const std::array<bool, 4>& fixed,
                                         const std::vector<Sample>& samples, bool concave_only,
                                         double* error) {
  PiecewiseCubic best;
  double best_err = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < grid.size(); ++i)
    for (std::size_t j = i + 1; j < grid.size(); ++j) {
      const auto pc = fit_slopes({0.0, grid[i], grid[j], 1.0}, {first, values[i], values[j], last},
                                 s0, fixed, samples);
      if (concave_only && !concave(pc)) continue;
      const double e = max_error(pc, samples);
      if (e < best_err) {
        best_err = e;
        best = pc;
      }
    }
  *error = best_err;
  return best;
}

/// Bisection for the root of a monotone function on [lo, hi] (g(lo), g(hi) of opposite sign).
template <class G>
double bisect(G g, double lo, double hi) {
  const double glo = g(lo);
  for (int k = 0; k < 200 && hi - lo > 1e-15 * (std::abs(lo) + std::abs(hi)); ++k) {
    const double mid = 0.5 * (lo + hi);
    if ((g(mid) > 0) == (glo > 0))
      lo = mid;
    else
      hi = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace plastic::detail

/// Fitting options. `psi_levels` are the axial levels |F|/Fp (first 0, increasing, < 1) at
/// which the biaxial function ψ is fitted. {0} is the thesis (eq. 3.5: the F = 0 biaxial shape
/// at every F). The exact interaction of rectangles and I-sections changes shape with F (the
/// thesis form is off by up to ≈4 % and ≈11 % there), so the default, an extension, fits ψ at
/// several levels and blends them C¹ in |F| (cubic Hermite, three-point slopes, zero slope at
/// F = 0 and beyond the last level, where ψ is held constant).
struct InteractionSurfaceOptions {
  std::vector<double> psi_levels{0.0, 0.2, 0.4, 0.55, 0.7, 0.8, 0.88, 0.94, 0.98};
  static InteractionSurfaceOptions thesis() { return {{0.0}}; }
};

/// Axial–biaxial interaction surface φ(F, My, Mz) (thesis eq. 3.4–3.6; see the file comment).
class InteractionSurface {
 public:
  /// Fits the surface to the exact fully plastic interaction of `shape` with yield stress fy.
  static InteractionSurface fit(const PlasticSectionShape& shape, double fy,
                                const InteractionSurfaceOptions& options = {}) {
    using namespace plastic;
    if (!(fy > 0)) throw std::invalid_argument("interaction surface: fy must be positive");
    InteractionSurface is;
    is.Fp_ = fy * area(shape);
    is.Mpy_ = plastic::plastic_moment_y(shape, fy);
    is.Mpz_ = plastic::plastic_moment_z(shape, fy);
    if (!(is.Fp_ > 0 && is.Mpy_ > 0 && is.Mpz_ > 0))
      throw std::invalid_argument("interaction surface: degenerate section");
    is.f1_ = fit_reduced_moment(shape, fy, 0.0, is.Fp_, is.Mpz_, &is.f1_error_);
    is.f2_ = fit_reduced_moment(shape, fy, std::numbers::pi / 2, is.Fp_, is.Mpy_, &is.f2_error_);
    const auto& lv = options.psi_levels;
    if (lv.empty() || lv.front() != 0.0 || lv.back() >= 1.0 ||
        !std::is_sorted(lv.begin(), lv.end()) ||
        std::adjacent_find(lv.begin(), lv.end()) != lv.end())
      throw std::invalid_argument("interaction surface: psi_levels must rise from 0 to below 1");
    is.levels_ = lv;
    for (double p : lv) {
      double e = 0;
      is.psis_.push_back(fit_psi(shape, fy, is, p, &e));
      is.psi_error_ = std::max(is.psi_error_, e);
    }
    return is;
  }

  double squash_load() const { return Fp_; }
  double plastic_moment_y() const { return Mpy_; }
  double plastic_moment_z() const { return Mpz_; }

  /// Reduced plastic moment about z, f1(F) (eq. 3.4); 0 for |F| ≥ Fp.
  double f1(double F) const { return Mpz_ * reduced(f1_, F / Fp_); }
  /// Reduced plastic moment about y, f2(F) (eq. 3.4); 0 for |F| ≥ Fp.
  double f2(double F) const { return Mpy_ * reduced(f2_, F / Fp_); }
  double f1_derivative(double F) const { return Mpz_ / Fp_ * reduced_slope(f1_, F / Fp_); }
  double f2_derivative(double F) const { return Mpy_ / Fp_ * reduced_slope(f2_, F / Fp_); }
  double f1_second_derivative(double F) const {
    return Mpz_ / (Fp_ * Fp_) * f1_.second_derivative(std::min(std::abs(F / Fp_), 1.0));
  }
  double f2_second_derivative(double F) const {
    return Mpy_ / (Fp_ * Fp_) * f2_.second_derivative(std::min(std::abs(F / Fp_), 1.0));
  }
  /// ψ(cb) of eq. 3.6 at axial force F, cb ∈ [0, 1] (independent of F with thesis options).
  double psi(double cb, double F = 0.0) const { return psi_all(cb, F)[0]; }
  /// {ψ, ∂ψ/∂cb, ∂ψ/∂F}.
  std::array<double, 3> psi_all(double cb, double F) const {
    const double c = std::clamp(cb, 0.0, 1.0);
    const double p = F / Fp_, a = std::min(std::abs(p), 1.0);
    std::vector<double> v, d;
    for (const auto& pc : psis_) {
      v.push_back(pc(c));
      d.push_back(pc.derivative(c));
    }
    const auto bv = blend(a, v), bd = blend(a, d);
    return {bv[0], bd[0], (p < 0 ? -bv[1] : bv[1]) / Fp_};
  }

  /// Normalized curves: f1(F)/Mpz and f2(F)/Mpy against |F|/Fp ∈ [0, 1], and ψ against cb.
  const PiecewiseCubic& f1_curve() const { return f1_; }
  const PiecewiseCubic& f2_curve() const { return f2_; }
  /// ψ fitted at axial level psi_levels()[k].
  const PiecewiseCubic& psi_curve(std::size_t k = 0) const { return psis_.at(k); }
  const std::vector<double>& psi_levels() const { return levels_; }
  /// Largest deviation of each fitted curve from its exact samples (normalized).
  double f1_fit_error() const { return f1_error_; }
  double f2_fit_error() const { return f2_error_; }
  double psi_fit_error() const { return psi_error_; }

  /// φ = f3(My/f2(F), Mz/f1(F)) (eq. 3.5, 3.6): < 1 inside, = 1 on the surface. φ is
  /// homogeneous of degree 1 in the moments; φ(F, 0, 0) = 0 for |F| < Fp. For |F| ≥ Fp it
  /// returns |F|/Fp when both moments vanish and +∞ otherwise.
  double value(double F, double My, double Mz) const {
    const double a = std::abs(F / Fp_);
    if (a >= 1.0) return (My == 0.0 && Mz == 0.0) ? a : std::numeric_limits<double>::infinity();
    const double my = My / f2(F), mz = Mz / f1(F);
    const double m = std::hypot(my, mz);
    if (m == 0.0) return 0.0;
    return m / psi(mz * mz / (m * m), F);
  }

  /// ∂φ/∂(F, My, Mz): the hinge normal N of eq. 3.2. Zero at zero moments (the cone apex of
  /// φ in the moments), (sign F / Fp, 0, 0) on the axial tips |F| ≥ Fp.
  Eigen::Vector3d gradient(double F, double My, double Mz) const {
    const double p = F / Fp_, a = std::abs(p);
    if (a >= 1.0) return {p > 0 ? 1.0 / Fp_ : -1.0 / Fp_, 0.0, 0.0};
    const double g1 = f1(F), g2 = f2(F);
    const double my = My / g2, mz = Mz / g1;
    const double m2 = my * my + mz * mz;
    if (m2 == 0.0) return Eigen::Vector3d::Zero();
    const double m = std::sqrt(m2), cb = mz * mz / m2;
    const auto pa = psi_all(cb, F);
    const double ps = pa[0], dps = pa[1];
    // φ = m/ψ(cb): ∂φ/∂m' = (m'/m)/ψ − (m ψ'/ψ²) ∂cb/∂m'.
    const double dcb_dmz = 2 * mz * my * my / (m2 * m2);
    const double dcb_dmy = -2 * mz * mz * my / (m2 * m2);
    const double k = m * dps / (ps * ps);
    const double dphi_dmz = mz / (m * ps) - k * dcb_dmz;
    const double dphi_dmy = my / (m * ps) - k * dcb_dmy;
    // m' = M/f(F): ∂m'/∂M = 1/f, ∂m'/∂F = −m' f'(F)/f.
    const double dF = -dphi_dmz * mz * f1_derivative(F) / g1 -
                      dphi_dmy * my * f2_derivative(F) / g2 - m * pa[2] / (ps * ps);
    return {dF, dphi_dmy / g2, dphi_dmz / g1};
  }

  /// Radial ratio ρ: (F, My, Mz)/ρ lies on the surface (the gauge of the fitted surface;
  /// < 1 inside, = 1 on, > 1 outside, along the ray from the origin).
  double radial_ratio(double F, double My, double Mz) const {
    const double a = std::abs(F / Fp_);
    if (My == 0.0 && Mz == 0.0) return a;
    // φ(X/λ) decreases with λ: outside (or past the axial tip) for λ ≤ |F|/Fp.
    auto outside = [&](double lam) { return !(value(F / lam, My / lam, Mz / lam) < 1.0); };
    double lo = a, hi = std::max(1.0, 2 * a);
    while (outside(hi)) hi *= 2;
    for (int k = 0; k < 200 && hi - lo > 1e-15 * hi; ++k) {
      const double mid = 0.5 * (lo + hi);
      (outside(mid) ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  }

 private:
  static double reduced(const PiecewiseCubic& c, double p) {
    const double a = std::abs(p);
    return a >= 1.0 ? 0.0 : c(a);
  }
  static double reduced_slope(const PiecewiseCubic& c, double p) {
    const double a = std::abs(p);
    if (a >= 1.0) return 0.0;
    return p < 0 ? -c.derivative(a) : c.derivative(a);
  }

  /// The reduced moment f of eq. 3.4 through the grid values `gv` (f = 1 at p = 0, 0 at
  /// p = 1; end slopes 0 and `s3`), the best concave one (the surface must stay convex).
  static PiecewiseCubic concave_reduced_moment_fit(
      const std::vector<double>& grid, const std::vector<double>& gv, double s3,
      const std::vector<plastic::detail::Sample>& samples, double* error) {
    double e = 0.0;
    PiecewiseCubic best = plastic::detail::best_node_pair_fit(
        grid, gv, 1.0, 0.0, {0.0, 0.0, 0.0, s3}, {true, false, false, true}, samples, true, &e);
    if (!std::isfinite(e))
      throw std::runtime_error("interaction surface: no convex fit of the reduced moment");
    *error = e;
    return best;
  }

  /// f(|F|/Fp)/Mp for bending with neutral-axis normal θ (0: about z, π/2: about y).
  static PiecewiseCubic fit_reduced_moment(const PlasticSectionShape& s, double fy, double theta,
                                           double Fp, double Mp, double* error) {
    using namespace plastic;
    if (!balanced(s, fy, theta)) return fit_unbalanced_moment(s, fy, theta, Fp, Mp, error);
    const double rho = extent(s, theta);
    auto moment = [&](const Resultants& r) { return theta == 0.0 ? r.Mz : r.My; };
    // Exact samples: the neutral axis swept from the centroid (p = 0) to the edge (p = 1).
    std::vector<detail::Sample> samples;
    constexpr int n = 600;
    for (int k = 0; k <= n; ++k) {
      const auto r = stress_block(s, fy, theta, -rho * k / n);
      samples.push_back({r.F / Fp, moment(r) / Mp});
    }
    auto exact_at = [&](double p) {
      const double c = detail::bisect(
          [&](double cc) { return stress_block(s, fy, theta, cc).F / Fp - p; }, -rho, 0.0);
      return moment(stress_block(s, fy, theta, c)) / Mp;
    };
    // Exact end slopes: dM/dF = −c at the neutral-axis offset (normality), so 0 at p = 0
    // and −ρ Fp/Mp at p = 1.
    const double s3 = -rho * Fp / Mp;
    std::vector<double> grid, gv;
    for (int k = 1; k < 40; ++k) {
      grid.push_back(k / 40.0);
      gv.push_back(exact_at(k / 40.0));
    }
    return concave_reduced_moment_fit(grid, gv, s3, samples, error);
  }

  /// f(|F|/Fp)/Mp for a section not balanced about its centroid in direction θ (a tee about
  /// z, a channel about y; see the file comment): the exact M(F) of the direction's two
  /// branches — tension growing from the plastic neutral axis c0 (F > 0) and compression
  /// growing (F < 0) — differ, while eq. 3.4 has one even f. The fit takes both branches'
  /// samples against |F|, node values the mean of the branches, end slope the mean of the two
  /// tips' exact slopes (dM/d|F| = −(distance of the last fibre)), so f lies between the two
  /// branches: exact at F = 0 (f(0) = Mp) and at |F| = Fp, approximate between (the error is
  /// reported by f1_fit_error/f2_fit_error).
  static PiecewiseCubic fit_unbalanced_moment(const PlasticSectionShape& s, double fy, double theta,
                                              double Fp, double Mp, double* error) {
    using namespace plastic;
    const double c0 = plastic_neutral_axis(s, fy, theta);
    const double lo = -extent(s, theta + std::numbers::pi), hi = extent(s, theta);
    auto moment = [&](const Resultants& r) { return std::abs(theta == 0.0 ? r.Mz : r.My); };
    std::vector<detail::Sample> samples;
    constexpr int n = 600;
    for (int k = 0; k <= n; ++k) {
      for (const double end : {lo, hi}) {
        const auto r = stress_block(s, fy, theta, c0 + (end - c0) * k / n);
        samples.push_back({std::abs(r.F) / Fp, moment(r) / Mp});
      }
    }
    auto branch_at = [&](double p, double end) {  // |F| = p Fp on the branch towards `end`
      const double sign = end < c0 ? 1.0 : -1.0;
      const double c = detail::bisect(
          [&](double cc) { return sign * stress_block(s, fy, theta, cc).F / Fp - p; },
          std::min(c0, end), std::max(c0, end));
      return moment(stress_block(s, fy, theta, c)) / Mp;
    };
    const double s3 = -0.5 * (hi - lo) * Fp / Mp;
    std::vector<double> grid, gv;
    for (int k = 1; k < 40; ++k) {
      grid.push_back(k / 40.0);
      gv.push_back(0.5 * (branch_at(k / 40.0, lo) + branch_at(k / 40.0, hi)));
    }
    return concave_reduced_moment_fit(grid, gv, s3, samples, error);
  }

  /// ψ(cb) at F = 0: the exact biaxial interaction, neutral axis through the centroid.
  /// ψ at axial level p = |F|/Fp: the exact interaction at that F, moments normalized by the
  /// fitted f2(F), f1(F).
  static PiecewiseCubic fit_psi(const PlasticSectionShape& s, double fy,
                                const InteractionSurface& is, double p, double* error) {
    using namespace plastic;
    if (!balanced(s, fy, 0.0) || !balanced(s, fy, std::numbers::pi / 2))
      return fit_unbalanced_psi(s, fy, is, p, error);
    const double F = p * is.Fp_, my0 = is.f2(F), mz0 = is.f1(F);
    auto point = [&](double theta) {
      const double rho = extent(s, theta);
      const double c =
          p == 0.0 ? 0.0
                   : detail::bisect(
                         [&](double cc) { return stress_block(s, fy, theta, cc).F / is.Fp_ - p; },
                         -rho, 0.0);
      const auto r = stress_block(s, fy, theta, c);
      const double my = r.My / my0, mz = r.Mz / mz0;
      const double m2 = my * my + mz * mz;
      return detail::Sample{mz * mz / m2, std::sqrt(m2)};
    };
    std::vector<detail::Sample> samples;
    const int n = p == 0.0 ? 1800 : 360;
    for (int k = 0; k <= n; ++k) samples.push_back(point(std::numbers::pi / 2 * k / n));
    auto exact_at = [&](double cb) {
      const double th =
          detail::bisect([&](double t) { return point(t).x - cb; }, 0.0, std::numbers::pi / 2);
      return point(th).y;
    };
    const std::vector<double> grid{0.01, 0.02, 0.05, 0.1,  0.15, 0.2,   0.25, 0.3,  0.35,
                                   0.4,  0.45, 0.5,  0.55, 0.6,  0.65,  0.7,  0.75, 0.8,
                                   0.85, 0.9,  0.95, 0.98, 0.99, 0.995, 0.998};
    std::vector<double> gv;
    for (double g : grid) gv.push_back(exact_at(g));
    const double v0 = samples.back().y, v1 = samples.front().y;  // cb = 0 (θ = π/2), cb = 1
    return detail::best_node_pair_fit(grid, gv, v0, v1, {0.0, 0.0, 0.0, 0.0},
                                      {false, false, false, false}, samples, false, error);
  }

  /// ψ at axial level p for a section unbalanced in some direction: the exact interaction
  /// over all four quadrants of the moment plane (which differ), folded into cb ∈ [0, 1]
  /// against the fitted f1, f2; node values the mean over the four quadrant branches, slopes
  /// least squares, so ψ lies among the branches.
  static PiecewiseCubic fit_unbalanced_psi(const PlasticSectionShape& s, double fy,
                                           const InteractionSurface& is, double p, double* error) {
    using namespace plastic;
    auto point = [&](double theta, double sign) {
      const double F = sign * p * is.Fp_;
      const double lo = -extent(s, theta + std::numbers::pi), hi = extent(s, theta);
      const double c =
          detail::bisect([&](double cc) { return stress_block(s, fy, theta, cc).F - F; }, lo, hi);
      const auto r = stress_block(s, fy, theta, c);
      const double my = r.My / is.f2(F), mz = r.Mz / is.f1(F);
      const double m2 = my * my + mz * mz;
      return detail::Sample{mz * mz / m2, std::sqrt(m2)};
    };
    // F < 0 needs no samples of its own: the interaction is centrally symmetric, so the
    // quadrants at −F are those at +F turned by π.
    std::vector<detail::Sample> samples;
    const int n = 720;
    const std::vector<double> signs{1.0};
    for (const double sg : signs)
      for (int k = 0; k < n; ++k) samples.push_back(point(2 * std::numbers::pi * k / n, sg));
    // Mean over the quadrant branches of the exact value at cb (cb(θ) monotone in each).
    auto mean_at = [&](double cb) {
      double sum = 0;
      int count = 0;
      for (const double sg : signs)
        for (int q = 0; q < 4; ++q) {
          const double a = q * std::numbers::pi / 2, b = a + std::numbers::pi / 2;
          const double th = detail::bisect([&](double t) { return point(t, sg).x - cb; }, a, b);
          sum += point(th, sg).y;
          ++count;
        }
      return sum / count;
    };
    auto mean_axis = [&](double theta0) {  // cb = 1 at θ = 0, π; cb = 0 at θ = ±π/2
      double sum = 0;
      int count = 0;
      for (const double sg : signs)
        for (const double th : {theta0, theta0 + std::numbers::pi}) {
          sum += point(th, sg).y;
          ++count;
        }
      return sum / count;
    };
    const std::vector<double> grid{0.01, 0.02, 0.05, 0.1, 0.15, 0.2,  0.25, 0.3,
                                   0.35, 0.4,  0.45, 0.5, 0.55, 0.6,  0.65, 0.7,
                                   0.75, 0.8,  0.85, 0.9, 0.95, 0.98, 0.99};
    std::vector<double> gv;
    for (double g : grid) gv.push_back(mean_at(g));
    const double v0 = mean_axis(std::numbers::pi / 2), v1 = mean_axis(0.0);
    return detail::best_node_pair_fit(grid, gv, v0, v1, {0.0, 0.0, 0.0, 0.0},
                                      {false, false, false, false}, samples, false, error);
  }

  double Fp_ = 0, Mpy_ = 0, Mpz_ = 0;
  /// C¹ blend across the levels: {value, d/da} at a = |F|/Fp of the level values y.
  std::array<double, 2> blend(double a, const std::vector<double>& y) const {
    const std::size_t n = levels_.size();
    if (n == 1 || a >= levels_.back()) return {y.back(), 0.0};
    std::size_t k = 0;
    while (a >= levels_[k + 1]) ++k;
    auto slope = [&](std::size_t j) {  // three-point slope; 0 at both ends
      if (j == 0 || j + 1 == n) return 0.0;
      const double h0 = levels_[j] - levels_[j - 1], h1 = levels_[j + 1] - levels_[j];
      const double d0 = (y[j] - y[j - 1]) / h0, d1 = (y[j + 1] - y[j]) / h1;
      return (h1 * d0 + h0 * d1) / (h0 + h1);
    };
    const double h = levels_[k + 1] - levels_[k], t = (a - levels_[k]) / h;
    const auto w = PiecewiseCubic::basis(t, h, 0), w1 = PiecewiseCubic::basis(t, h, 1);
    const double s0 = slope(k), s1 = slope(k + 1);
    return {w[0] * y[k] + w[1] * s0 + w[2] * y[k + 1] + w[3] * s1,
            w1[0] * y[k] + w1[1] * s0 + w1[2] * y[k + 1] + w1[3] * s1};
  }

  PiecewiseCubic f1_, f2_;
  std::vector<double> levels_;
  std::vector<PiecewiseCubic> psis_;
  double f1_error_ = 0, f2_error_ = 0, psi_error_ = 0;
};

}  // namespace chord::beam
