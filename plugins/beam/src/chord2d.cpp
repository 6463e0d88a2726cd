#include <chord/errors.hpp>
#include <chord_beam/chord2d.hpp>
#include <cmath>
#include <stdexcept>

namespace chord::beam {

namespace {

// Row of u carrying the chord vector component: X' = X + u2 − u1 (rows 0, 3), Y' (rows 1, 4).
constexpr int kRow[2][2] = {{0, 3}, {1, 4}};
constexpr double kSign[2] = {-1.0, 1.0};

// Scatter a symmetric 2x2 second derivative over (X', Y') into the 6x6 over u (eq. 2.3.b, d).
Matrix6d scatter(double xx, double xy, double yy) {
  const double h[2][2] = {{xx, xy}, {xy, yy}};
  Matrix6d g = Matrix6d::Zero();
  for (int a = 0; a < 2; ++a)
    for (int b = 0; b < 2; ++b)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) g(kRow[a][i], kRow[b][j]) = kSign[i] * kSign[j] * h[a][b];
  return g;
}

}  // namespace

Matrix6d Chord2dState::second_derivative(int k) const {
  if (k == 2)  // ∂²L'/∂(X',Y')² (eq. 2.3.d)
    return scatter(s * s / length, -c * s / length, c * c / length);
  // θ = a − ρ: minus ∂²ρ/∂(X',Y')², ρ = atan2(Y', X') (eq. 2.3.b)
  const double l2 = length * length;
  return scatter(-2.0 * c * s / l2, (c * c - s * s) / l2, 2.0 * c * s / l2);
}

Vector6d Chord2dState::global_force(const Eigen::Vector3d& f) const { return T * f; }

Matrix6d Chord2dState::geometric_stiffness(const Eigen::Vector3d& f) const {
  // θ1 and θ2 share the same second derivative (eq. 2.3.b):
  //   (f1 + f2) ∂²θ/∂u² + F ∂²L'/∂u²,
  // formed entry by entry as (f1 + f2)·S0 + F·S2 with the two scattered matrices of
  // second_derivative(0) and (2) not built (the same operations on the same numbers; the
  // entries outside their pattern are (f1 + f2)·0 + F·0).
  const double l2 = length * length;
  const double h0[2][2] = {{-2.0 * c * s / l2, (c * c - s * s) / l2},
                           {(c * c - s * s) / l2, 2.0 * c * s / l2}};
  const double h2[2][2] = {{s * s / length, -c * s / length}, {-c * s / length, c * c / length}};
  const double a = f(0) + f(1), b = f(2);
  Matrix6d g = Matrix6d::Constant(a * 0.0 + b * 0.0);
  for (int row = 0; row < 2; ++row)
    for (int col = 0; col < 2; ++col)
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) {
          const double sign = kSign[i] * kSign[j];
          g(kRow[row][i], kRow[col][j]) = a * (sign * h0[row][col]) + b * (sign * h2[row][col]);
        }
  return g;
}

Matrix6d Chord2dState::global_tangent(const Eigen::Vector3d& f, const Eigen::Matrix3d& k) const {
  return T * k * T.transpose() + geometric_stiffness(f);  // eq. 2.3.a
}

Chord2d::Chord2d(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2)
    : d0_(x2 - x1), length_(d0_.norm()), angle_(std::atan2(d0_.y(), d0_.x())) {
  if (!(length_ > 0.0) || !std::isfinite(length_))
    throw std::invalid_argument("the element's end nodes coincide (zero chord length)");
}

Chord2d::Chord2d(const Eigen::Vector2d& x1, const Eigen::Vector2d& x2, double misfit)
    : Chord2d(x1, x2) {
  misfit_ = misfit;
  if (!(length_ + misfit_ > 0.0) || !std::isfinite(misfit_))
    throw std::invalid_argument("chord misfit leaves no length");
}

Chord2dState Chord2d::state(const Vector6d& u, double reference_rotation) const {
  if (!u.allFinite() || !std::isfinite(reference_rotation))
    throw SolutionError("2D chord: displacements are not finite");
  const Eigen::Vector2d du(u(3) - u(0), u(4) - u(1));
  const Eigen::Vector2d d = d0_ + du;  // (X', Y') of eq. 2.1
  Chord2dState st;
  st.length = d.norm();
  if (!(st.length > 1e-12 * length_))
    throw SolutionError("2D chord: the element chord has collapsed to zero length");
  st.c = d.x() / st.length;
  st.s = d.y() / st.length;
  // ρ tracked from the reference (eq. 2.1 with the "+nπ" chosen continuously).
  // Reference chord vector R(ρ_ref)·(X, Y): exactly (X, Y) when ρ_ref = 0.
  const double cr = std::cos(reference_rotation), sr = std::sin(reference_rotation);
  const double ex = cr * d0_.x() - sr * d0_.y(), ey = sr * d0_.x() + cr * d0_.y();
  st.rotation = reference_rotation + std::atan2(ex * d.y() - ey * d.x(), ex * d.x() + ey * d.y());
  // Δ = L' − L written without cancellation: (L'² − L²)/(L' + L).
  const double delta = du.dot(2.0 * d0_ + du) / (st.length + length_);
  st.q = Eigen::Vector3d(u(2) - st.rotation, u(5) - st.rotation, delta - misfit_);
  // T = ∂(θ1, θ2, Δ)/∂u (eq. 2.2.b): ∂ρ/∂u = (s, −c, 0, −s, c, 0)/L'.
  const double sl = st.s / st.length, cl = st.c / st.length;
  st.T.col(0) << -sl, cl, 1.0, sl, -cl, 0.0;
  st.T.col(1) << -sl, cl, 0.0, sl, -cl, 1.0;
  st.T.col(2) << -st.c, -st.s, 0.0, st.c, st.s, 0.0;
  return st;
}

}  // namespace chord::beam
