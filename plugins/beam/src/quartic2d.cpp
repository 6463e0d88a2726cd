#include <Eigen/LU>
#include <chord/errors.hpp>
#include <chord_beam/quartic2d.hpp>
#include <cmath>
#include <stdexcept>

namespace chord::beam {

namespace {

// L·ε − Δ = L/210 · qᵀ S (q + 2qⁱ) over (θ1, θ2, τ = t/L) (eq. 2.20, 2D):
// S = [[8, 2.5, −8], [2.5, 8, 8], [−8, 8, 512]].
constexpr double kS[3][3] = {{8.0, 2.5, -8.0}, {2.5, 8.0, 8.0}, {-8.0, 8.0, 512.0}};

}  // namespace

double quartic2d_shape(double L, const QuarticShape2d& shape, double x) {
  // eq. 2.16.b (2D) with ξ = x/L.
  const double xi = x / L, xi2 = xi * xi;
  const double sum = shape.theta1 + shape.theta2, diff = shape.theta1 - shape.theta2;
  return shape.t - 0.25 * sum * L * xi + (0.5 * diff * L - 8.0 * shape.t) * xi2 +
         sum * L * xi2 * xi + (-2.0 * diff * L + 16.0 * shape.t) * xi2 * xi2;
}

QuarticShape2d quartic2d_imperfection(double L, const std::array<double, 3>& offsets) {
  // v(0) = offset at 0.5L gives t; the offsets at 0.25L, 0.75L (x = ∓L/4) give θ1, θ2.
  QuarticShape2d shape{0.0, 0.0, offsets[1]};
  const double x[2] = {-0.25 * L, 0.25 * L};
  Eigen::Matrix2d a;
  Eigen::Vector2d b;
  for (int r = 0; r < 2; ++r) {
    a(r, 0) = quartic2d_shape(L, {1.0, 0.0, 0.0}, x[r]);
    a(r, 1) = quartic2d_shape(L, {0.0, 1.0, 0.0}, x[r]);
    b(r) = offsets[r == 0 ? 0 : 2] - quartic2d_shape(L, {0.0, 0.0, shape.t}, x[r]);
  }
  const Eigen::Vector2d theta = a.inverse() * b;
  shape.theta1 = theta(0);
  shape.theta2 = theta(1);
  return shape;
}

Eigen::Matrix2d quartic2d_bending_stiffness(double EI, double L, double F) {
  // Perfect and straight: ∂ε/∂(θ1, θ2, t) = 0, so k = Kb + F·L·∂²ε (eq. 2.28), condensed.
  const Quartic2d element({1.0, EI}, L);
  const Quartic2d::Matrix4d k = element.bending_stiffness() + (F * L) * element.strain_hessian();
  const Eigen::Vector2d kt(k(0, 3), k(1, 3));
  return k.topLeftCorner<2, 2>() - kt * kt.transpose() / k(3, 3);
}

Quartic2d::Quartic2d(BeamSection2d section, double L, QuarticShape2d imperfection)
    : section_(section), length_(L), imperfection_(imperfection) {
  if (!(section.EA > 0.0) || !(section.EI > 0.0) || !(L > 0.0))
    throw std::invalid_argument("quartic element: EA, EI and L must be > 0");
  bending_stiffness_ = make_bending_stiffness();
  strain_hessian_ = make_strain_hessian();
}

double Quartic2d::axial_strain(const Vector4d& q4) const {
  const double v[3] = {q4(0), q4(1), q4(3) / length_};
  const double w[3] = {v[0] + 2.0 * imperfection_.theta1, v[1] + 2.0 * imperfection_.theta2,
                       v[2] + 2.0 * imperfection_.t / length_};
  double beta = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) beta += v[i] * kS[i][j] * w[j];
  return q4(2) / length_ + beta / 210.0;  // eq. 2.20
}

Quartic2d::Vector4d Quartic2d::strain_gradient(const Vector4d& q4) const {
  // ∂ε/∂(θ1, θ2, τ) = 2 S qᵃ / 210, qᵃ = q + qⁱ; ∂ε/∂t = ∂ε/∂τ / L; ∂ε/∂Δ = 1/L.
  const double a[3] = {q4(0) + imperfection_.theta1, q4(1) + imperfection_.theta2,
                       (q4(3) + imperfection_.t) / length_};
  double g[3];
  for (int i = 0; i < 3; ++i) g[i] = (kS[i][0] * a[0] + kS[i][1] * a[1] + kS[i][2] * a[2]) / 105.0;
  return {g[0], g[1], 1.0 / length_, g[2] / length_};
}

Quartic2d::Matrix4d Quartic2d::make_strain_hessian() const {
  const int idx[3] = {0, 1, 3};
  const double scale[3] = {1.0, 1.0, 1.0 / length_};
  Matrix4d h = Matrix4d::Zero();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) h(idx[i], idx[j]) = kS[i][j] * scale[i] * scale[j] / 105.0;
  return h;
}

Quartic2d::Matrix4d Quartic2d::make_bending_stiffness() const {
  // EI/L [[7.2, −1.2, −25.6/L], [−1.2, 7.2, 25.6/L], [−25.6/L, 25.6/L, 204.8/L²]] (eq. 2.28.b).
  const double k = section_.EI / length_, l = length_;
  Matrix4d kb = Matrix4d::Zero();
  kb(0, 0) = kb(1, 1) = 7.2 * k;
  kb(0, 1) = kb(1, 0) = -1.2 * k;
  kb(0, 3) = kb(3, 0) = -25.6 * k / l;
  kb(1, 3) = kb(3, 1) = 25.6 * k / l;
  kb(3, 3) = 204.8 * k / (l * l);
  return kb;
}

Quartic2d::Vector4d Quartic2d::forces(const Vector4d& q4) const {
  // Virtual work of U = ½EA·L·ε² + ½EI∫v''²: f = Kb·q + F·L·∂ε/∂q, F = EA·ε (eq. 2.25).
  const double F = section_.EA * axial_strain(q4);
  Vector4d f = bending_stiffness() * q4 + (F * length_) * strain_gradient(q4);
  f(2) = F;  // exact: F·L·(1/L)
  return f;
}

Quartic2d::Matrix4d Quartic2d::tangent(const Vector4d& q4) const {
  // eq. 2.28.a: Kb + F·L·∂²ε + EA·L·(∂ε)(∂ε)ᵀ.
  const double F = section_.EA * axial_strain(q4);
  const Vector4d e = strain_gradient(q4);
  return bending_stiffness() + (F * length_) * strain_hessian() +
         (section_.EA * length_) * e * e.transpose();
}

double Quartic2d::solve_t(const Eigen::Vector3d& q) const {
  // Newton on T(t) = 0 (eq. 2.26) from the committed t, halving steps that grow |T|.
  const Matrix4d& kb = bending_stiffness();
  const Matrix4d& h = strain_hessian();
  Vector4d q4(q(0), q(1), q(2), committed_t_);
  auto residual = [&](const Vector4d& x, double* slope) {
    const double F = section_.EA * axial_strain(x);
    const Vector4d e = strain_gradient(x);
    if (slope) *slope = kb(3, 3) + F * length_ * h(3, 3) + section_.EA * length_ * e(3) * e(3);
    const double T = kb.row(3).dot(x) + F * length_ * e(3);
    return loaded_ ? T - span_load_(2) : T;  // member loads: T = pt
  };
  const double scale = std::abs(imperfection_.t) +
                       length_ * (std::abs(q(0)) + std::abs(q(1)) + std::abs(imperfection_.theta1) +
                                  std::abs(imperfection_.theta2));
  double slope = 0.0;
  double r = residual(q4, &slope);
  for (int it = 0; it < QuarticIteration::max_iterations; ++it) {
    if (!std::isfinite(r) || !std::isfinite(slope) || slope == 0.0) break;
    double step = -r / slope;
    // Converged when the full Newton step is small; taking it brings t to round-off.
    if (std::abs(step) <= 1e-10 * (scale + std::abs(q4(3))) + 1e-15 * length_) {
      q4(3) += step;
      if (std::isfinite(q4(3))) return q4(3);
      break;
    }
    Vector4d trial = q4;
    trial(3) += step;
    double r_new = residual(trial, &slope);
    for (int k = 0; k < QuarticIteration::max_halvings && !(std::abs(r_new) <= std::abs(r)); ++k) {
      step *= 0.5;
      trial(3) = q4(3) + step;
      r_new = residual(trial, &slope);
    }
    q4 = trial;
    r = r_new;
  }
  throw SolutionError("quartic element: the mid-side displacement t did not converge (eq. 2.26)");
}

Eigen::Vector3d Quartic2d::span_weights(const MemberLoad& load) const {
  const double L = length_;
  if (load.kind == MemberLoad::Kind::distributed)
    return {L * L / 60.0, -L * L / 60.0, 8.0 * L / 15.0};
  const double x = (load.at - 0.5) * L;
  return {quartic2d_shape(L, {1.0, 0.0, 0.0}, x), quartic2d_shape(L, {0.0, 1.0, 0.0}, x),
          quartic2d_shape(L, {0.0, 0.0, 1.0}, x)};
}

ChordResponse2d Quartic2d::evaluate(const Eigen::Vector3d& q, bool want_tangent,
                                    SpanResponse2d* span) const {
  if (!q.allFinite()) throw SolutionError("quartic element: chord displacements are not finite");
  const double t = solve_t(q);
  const Vector4d q4(q(0), q(1), q(2), t);
  ChordResponse2d out;
  out.midside = t;
  out.force = forces(q4).head<3>();
  if (loaded_) out.force.head<2>() -= span_load_.head<2>();
  if (want_tangent) {
    // Static condensation of t (eq. 2.29).
    const Matrix4d k = tangent(q4);
    if (!(std::abs(k(3, 3)) > 1e-14 * bending_stiffness()(3, 3)))
      throw SolutionError("quartic element: singular mid-side stiffness in condensation");
    out.tangent = k.topLeftCorner<3, 3>() - k.block<3, 1>(0, 3) * k.block<1, 3>(3, 0) / k(3, 3);
    if (span) {  // t(q, pt): ∂t/∂q = −k_tq/k_tt, ∂t/∂pt = 1/k_tt
      span->shape = Eigen::Vector3d(q(0), q(1), t);
      span->shape_per_q.setZero();
      span->shape_per_q(0, 0) = span->shape_per_q(1, 1) = 1.0;
      span->shape_per_q.row(2) = -k.block<1, 3>(3, 0) / k(3, 3);
      span->shape_per_pt = Eigen::Vector3d(0.0, 0.0, 1.0 / k(3, 3));
      span->force_per_load.setZero();
      span->force_per_load(0, 0) = span->force_per_load(1, 1) = -1.0;
      span->force_per_load.col(2) = k.block<3, 1>(0, 3) / k(3, 3);
    }
  }
  return out;
}

ChordResponse2d Quartic2d::compute(const Eigen::Vector3d& q, bool want_tangent,
                                   SpanResponse2d* span) {
  ChordResponse2d out = evaluate(q, want_tangent, span);
  trial_t_ = out.midside;
  return out;
}

}  // namespace chord::beam
