// 3D chord system with incremental large rotations (thesis 2.2.2, Appendix A.1).
// Derivation, signs and checks: docs/derivations/chord3d.md.

#include <Eigen/Geometry>
#include <chord/errors.hpp>
#include <chord_beam/chord3d.hpp>
#include <cmath>
#include <stdexcept>

namespace chord::beam {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d skew(const Vector3d& w) {
  Matrix3d s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

// Coefficient functions of s = |ω|² (r = |ω|), with first and second s-derivatives:
// c[0] = cos r, c[1] = sin r / r, c[2] = (1 − cos r)/r², c[3] = (r − sin r)/r³.
// Power series c[m] = Σ_n (−1)ⁿ sⁿ/(2n + m)! for s < 1 (no cancellation), closed forms
// and the recurrences c[1]' = (c[0] − c[1])/(2s), c[2]' = (c[1] − 2c[2])/(2s) otherwise.
struct Coefficients {
  double c[4];
  double d1[3];
  double d2[3];
};

Coefficients coefficients(double s) {
  Coefficients k{};
  if (s < 1.0) {
    constexpr int kTerms = 14;  // s^14/28! < 1e-29
    double pw[kTerms];          // sⁿ
    pw[0] = 1.0;
    for (int n = 1; n < kTerms; ++n) pw[n] = pw[n - 1] * s;
    const double factorial[4] = {1.0, 1.0, 2.0, 6.0};
    for (int m = 0; m < 4; ++m) {
      double a = 1.0 / factorial[m];  // a_n = (−1)ⁿ/(2n + m)!
      double f = 0.0, f1 = 0.0, f2 = 0.0;
      for (int n = 0; n < kTerms; ++n) {
        const double t0 = a * pw[n];
        const double t1 = n >= 1 ? n * a * pw[n - 1] : 0.0;
        const double t2 = n >= 2 ? n * (n - 1) * a * pw[n - 2] : 0.0;
        // The terms decrease (s < 1): once each is below 2⁻⁶⁰ of its sum, adding it and all
        // that follow leaves the sums unchanged to the last bit.
        constexpr double negligible = 0x1p-60;
        if (n >= 3 && std::abs(t0) <= negligible * std::abs(f) &&
            std::abs(t1) <= negligible * std::abs(f1) && std::abs(t2) <= negligible * std::abs(f2))
          break;
        f += t0;
        f1 += t1;
        f2 += t2;
        a = -a / ((2.0 * n + m + 1.0) * (2.0 * n + m + 2.0));
      }
      k.c[m] = f;
      if (m < 3) {
        k.d1[m] = f1;
        k.d2[m] = f2;
      }
    }
    return k;
  }
  const double r = std::sqrt(s), cr = std::cos(r), sr = std::sin(r);
  k.c[0] = cr;
  k.c[1] = sr / r;
  k.c[2] = (1.0 - cr) / s;
  k.c[3] = (1.0 - k.c[1]) / s;
  k.d1[0] = -0.5 * k.c[1];
  k.d1[1] = (k.c[0] - k.c[1]) / (2.0 * s);
  k.d1[2] = (k.c[1] - 2.0 * k.c[2]) / (2.0 * s);
  k.d2[0] = -0.5 * k.d1[1];
  k.d2[1] = (k.d1[0] - 3.0 * k.d1[1]) / (2.0 * s);
  k.d2[2] = (k.d1[1] - 4.0 * k.d1[2]) / (2.0 * s);
  return k;
}

// Every chord displacement depends on two groups of three variables only (eq. 2.10): θ of
// end e on the chord c = c0 + u2 − u1 and on ω_e, φ on ω1 and ω2, Δ on c. So the derivatives
// are formed in those six local variables (a, b) and scattered into the 12 increments once,
// contracted with the chord forces (geometric_stiffness, global_tangent).

using Vector6l = Eigen::Matrix<double, 6, 1>;
using Matrix6l = Eigen::Matrix<double, 6, 6>;
using Matrix9d = Eigen::Matrix<double, 9, 9>;

// A scalar of two groups of three variables with its gradient and Hessian.
struct Scalar {
  double v = 0.0;
  Vector6l g = Vector6l::Zero();
  Matrix6l h = Matrix6l::Zero();
};

Scalar operator-(const Scalar& a) { return {-a.v, -a.g, -a.h}; }
Scalar operator+(const Scalar& a, const Scalar& b) { return {a.v + b.v, a.g + b.g, a.h + b.h}; }
Scalar operator-(const Scalar& a, const Scalar& b) { return {a.v - b.v, a.g - b.g, a.h - b.h}; }

// atan2(a, b) by the chain rule: ∂/∂a = b/r², ∂/∂b = −a/r², ∂²/∂a² = −2ab/r⁴,
// ∂²/∂b² = 2ab/r⁴, ∂²/∂a∂b = (a² − b²)/r⁴, r² = a² + b².
Scalar atan2(const Scalar& a, const Scalar& b, bool second) {
  const double r2 = a.v * a.v + b.v * b.v;
  if (!(r2 > 0.0)) throw SolutionError("3D chord: undefined chord angle (degenerate end vectors)");
  Scalar out;
  out.v = std::atan2(a.v, b.v);
  const double fa = b.v / r2, fb = -a.v / r2;
  out.g = fa * a.g + fb * b.g;
  if (second) {
    const double r4 = r2 * r2;
    const double faa = -2.0 * a.v * b.v / r4, fab = (a.v * a.v - b.v * b.v) / r4;
    out.h = fa * a.h + fb * b.h + faa * (a.g * a.g.transpose() - b.g * b.g.transpose()) +
            fab * (a.g * b.g.transpose() + b.g * a.g.transpose());
  }
  return out;
}

// A 3-vector of three variables: value, Jacobian, and Σ_a b_a ∂²v_a/∂w∂w for any b.
struct ChordField {  // x = c/L' of the chord c (cf. eq. A.3, A.7)
  Vector3d v;
  Matrix3d j;  // P/L', P = I − xxᵀ
  Matrix3d p;
  double length;
  // ∂²x_a/∂c_b∂c_d = −(x_b P_ad + x_d P_ab + x_a P_bd)/L'², contracted with b.
  Matrix3d contract(const Vector3d& b) const {
    const Vector3d pb = p * b;
    return -(v * pb.transpose() + pb * v.transpose() + v.dot(b) * p) / (length * length);
  }
};

ChordField chord_field(const Vector3d& c, double length) {
  ChordField f;
  f.v = c / length;
  f.p = Matrix3d::Identity() - f.v * f.v.transpose();
  f.j = f.p / length;
  f.length = length;
  return f;
}

// The rotation of one end: ω, its coefficient functions and ωωᵀ, shared by its vectors.
struct EndRotation {
  Vector3d w;
  Coefficients k;
};

// v0 rotated by ω (eq. 2.9.a with the exact rotation), as rotate_vector, keeping the terms of
// its Hessian: ∂²v_a/∂ω∂ω = 2 g_a I + 4 h_a ωωᵀ + 2(ω m_aᵀ + m_a ωᵀ) + c2 (v0 e_aᵀ + e_a v0ᵀ).
struct RotatedField {
  Vector3d v, v0, g, h;
  Matrix3d j, m;
  const EndRotation* r = nullptr;
  // Σ_a b_a ∂²v_a/∂ω∂ω = 2(b·g) I + 4(b·h) ωωᵀ + 2(ω (mᵀb)ᵀ + (mᵀb) ωᵀ) + c2 (b v0ᵀ + v0 bᵀ).
  Matrix3d contract(const Vector3d& b) const {
    const Vector3d& w = r->w;
    const Vector3d mb = m.transpose() * b;
    Matrix3d out = (4.0 * b.dot(h)) * (w * w.transpose()) +
                   2.0 * (w * mb.transpose() + mb * w.transpose()) +
                   r->k.c[2] * (b * v0.transpose() + v0 * b.transpose());
    out.diagonal().array() += 2.0 * b.dot(g);
    return out;
  }
};

RotatedField rotated_field(const EndRotation& r, const Vector3d& v0, bool second) {
  const Coefficients& k = r.k;
  const Vector3d& w = r.w;
  const double wv = w.dot(v0);
  const Vector3d wxv = w.cross(v0);
  const Matrix3d sv = skew(v0);
  RotatedField f;
  f.r = &r;
  f.v0 = v0;
  f.v = k.c[0] * v0 + k.c[1] * wxv + k.c[2] * wv * w;
  f.g = k.d1[0] * v0 + k.d1[1] * wxv + k.d1[2] * wv * w;
  Matrix3d a = -k.c[1] * sv + k.c[2] * (w * v0.transpose());
  a.diagonal().array() += k.c[2] * wv;
  f.j = 2.0 * f.g * w.transpose() + a;
  if (second) {
    f.h = k.d2[0] * v0 + k.d2[1] * wxv + k.d2[2] * wv * w;
    f.m = -k.d1[1] * sv + k.d1[2] * (w * v0.transpose());
    f.m.diagonal().array() += k.d1[2] * wv;
  }
  return f;
}

// x·r over (c, ω).
Scalar dot(const ChordField& x, const RotatedField& r, bool second) {
  Scalar out;
  out.v = x.v.dot(r.v);
  out.g << x.j.transpose() * r.v, r.j.transpose() * x.v;
  if (second) {
    const Matrix3d cross = x.j.transpose() * r.j;
    out.h << x.contract(r.v), cross, cross.transpose(), r.contract(x.v);
  }
  return out;
}

// a·b over (ω1, ω2), a carried by end 1, b by end 2.
Scalar dot(const RotatedField& a, const RotatedField& b, bool second) {
  Scalar out;
  out.v = a.v.dot(b.v);
  out.g << a.j.transpose() * b.v, b.j.transpose() * a.v;
  if (second) {
    const Matrix3d cross = a.j.transpose() * b.j;
    out.h << a.contract(b.v), cross, cross.transpose(), b.contract(a.v);
  }
  return out;
}

// Σ_k f_k ∂²q_k/∂r∂r over the reduced variables r = (c, ω1, ω2).
Matrix9d reduced_geometric_stiffness(const Chord3dState& st, const Vector6d& f) {
  Matrix9d m = Matrix9d::Zero();
  for (int e = 0; e < 2; ++e) {
    const Matrix6l h =
        f(2 * e) * st.theta_hessian[2 * e] + f(2 * e + 1) * st.theta_hessian[2 * e + 1];
    const int w = 3 + 3 * e;
    m.topLeftCorner<3, 3>() += h.topLeftCorner<3, 3>();
    m.block<3, 3>(0, w) += h.topRightCorner<3, 3>();
    m.block<3, 3>(w, 0) += h.bottomLeftCorner<3, 3>();
    m.block<3, 3>(w, w) += h.bottomRightCorner<3, 3>();
  }
  m.topLeftCorner<3, 3>() += f(Chord3dIndex::delta) * st.delta_hessian;
  m.bottomRightCorner<6, 6>() += f(Chord3dIndex::twist) * st.twist_hessian;
  return m;
}

// ∂r/∂u: c = c0 + u2 − u1, ω1 = u(3..5), ω2 = u(9..11). K = Sᵀ M S.
Matrix12d scatter(const Matrix9d& m) {
  // Rows and columns of u: u1 (−c), ω1, u2 (+c), ω2.
  constexpr int at[4] = {0, 3, 6, 9};
  constexpr int from[4] = {0, 3, 0, 6};
  constexpr double sign[4] = {-1.0, 1.0, 1.0, 1.0};
  Matrix12d k;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      k.block<3, 3>(at[i], at[j]) = (sign[i] * sign[j]) * m.block<3, 3>(from[i], from[j]);
  return k;
}

}  // namespace

Eigen::Matrix3d rotation_matrix(const Eigen::Vector3d& omega) {
  const Coefficients k = coefficients(omega.squaredNorm());
  return k.c[0] * Matrix3d::Identity() + k.c[1] * skew(omega) + k.c[2] * omega * omega.transpose();
}

Eigen::Matrix3d rotation_tangent(const Eigen::Vector3d& omega) {
  const Coefficients k = coefficients(omega.squaredNorm());
  const Matrix3d s = skew(omega);
  return Matrix3d::Identity() + k.c[2] * s + k.c[3] * s * s;
}

RotatedVector rotate_vector(const Eigen::Vector3d& omega, const Eigen::Vector3d& v0,
                            bool want_hessian) {
  // v = c0 v0 + c1 ω×v0 + c2 (ω·v0) ω, c_m = c_m(ω·ω).
  const Coefficients k = coefficients(omega.squaredNorm());
  const double wv = omega.dot(v0);
  const Vector3d wxv = omega.cross(v0);
  const Matrix3d sv = skew(v0);
  RotatedVector r;
  r.value = k.c[0] * v0 + k.c[1] * wxv + k.c[2] * wv * omega;
  // ∂v/∂ω = 2 g ωᵀ + A, g = Σ c_m' (terms), A = −c1 skew(v0) + c2 (ω v0ᵀ + (ω·v0) I).
  const Vector3d g = k.d1[0] * v0 + k.d1[1] * wxv + k.d1[2] * wv * omega;
  const Matrix3d a = -k.c[1] * sv + k.c[2] * (omega * v0.transpose() + wv * Matrix3d::Identity());
  r.jacobian = 2.0 * g * omega.transpose() + a;
  if (want_hessian) {
    // ∂²v_a/∂ω∂ω = 2 g_a I + 4 h_a ωωᵀ + 2(ω m_aᵀ + m_a ωᵀ) + c2 (v0 e_aᵀ + e_a v0ᵀ),
    // h = Σ c_m'' (terms), m_a = row a of −c1' skew(v0) + c2' (ω v0ᵀ + (ω·v0) I).
    const Vector3d h = k.d2[0] * v0 + k.d2[1] * wxv + k.d2[2] * wv * omega;
    const Matrix3d m =
        -k.d1[1] * sv + k.d1[2] * (omega * v0.transpose() + wv * Matrix3d::Identity());
    const Matrix3d ww = omega * omega.transpose();
    for (int i = 0; i < 3; ++i) {
      const Vector3d mi = m.row(i).transpose();
      Matrix3d hv = 2.0 * g(i) * Matrix3d::Identity() + 4.0 * h(i) * ww +
                    2.0 * (omega * mi.transpose() + mi * omega.transpose());
      hv.row(i) += k.c[2] * v0.transpose();
      hv.col(i) += k.c[2] * v0;
      r.hessian[i] = hv;
    }
  }
  return r;
}

Vector12d Chord3dState::global_force(const Vector6d& f) const { return T * f; }

Matrix12d Chord3dState::second_derivative(int k) const {
  if (!has_second_derivatives)
    throw std::logic_error("3D chord: the second derivatives G were not computed");
  Vector6d f = Vector6d::Zero();
  f(k) = 1.0;
  return scatter(reduced_geometric_stiffness(*this, f));
}

Matrix12d Chord3dState::geometric_stiffness(const Vector6d& f) const {
  if (!has_second_derivatives)
    throw std::logic_error("3D chord: geometric stiffness needs the second derivatives G");
  return scatter(reduced_geometric_stiffness(*this, f));
}

Matrix12d Chord3dState::global_tangent(const Vector6d& f, const Matrix6d& k) const {
  // eq. 2.14 in the reduced variables (c, ω1, ω2): A = ∂q/∂r (the rows of T at u2, ω1, ω2),
  // A k Aᵀ + Σ f_k ∂²q_k/∂r², then K = Sᵀ (…) S.
  if (!has_second_derivatives)
    throw std::logic_error("3D chord: geometric stiffness needs the second derivatives G");
  Eigen::Matrix<double, 9, 6> a;
  a << T.middleRows<3>(6), T.middleRows<3>(3), T.middleRows<3>(9);
  // (Coefficient-based products: at these sizes Eigen would otherwise take its blocked GEMM.)
  const Eigen::Matrix<double, 6, 9> ka = k.lazyProduct(a.transpose());
  Matrix9d m = reduced_geometric_stiffness(*this, f);
  m.noalias() += a.lazyProduct(ka);
  return scatter(m);
}

Chord3d::Chord3d(const Eigen::Vector3d& x1, const Eigen::Vector3d& x2,
                 const Eigen::Vector3d& orientation)
    : c0_(x2 - x1) {
  initial_length_ = l0_ = c0_.norm();
  if (!(initial_length_ > 0.0) || !std::isfinite(initial_length_))
    throw std::invalid_argument("the element's end nodes coincide (zero chord length)");
  x0_ = c0_ / l0_;
  const Vector3d yv = orientation - orientation.dot(x0_) * x0_;
  if (!orientation.allFinite() || !(yv.norm() > 1e-8 * orientation.norm()))
    throw std::invalid_argument(
        "the element orientation vector is zero or parallel to the element chord");
  const Vector3d y = yv.normalized();
  y0_ = {y, y};
  z0_ = {x0_.cross(y), x0_.cross(y)};
}

Chord3dState Chord3d::evaluate(const Vector12d& u, bool second) const {
  Chord3dState st;
  evaluate(u, second, st);
  return st;
}

void Chord3d::evaluate(const Vector12d& u, bool second, Chord3dState& st) const {
  if (!u.allFinite()) throw SolutionError("3D chord: displacement increments are not finite");
  st.has_second_derivatives = second;
  const Vector3d du = u.segment<3>(6) - u.segment<3>(0);
  st.chord = c0_ + du;  // eq. 2.9.b
  st.length = st.chord.norm();
  if (!(st.length > 1e-12 * initial_length_))
    throw SolutionError("3D chord: the element chord has collapsed to zero length");
  const ChordField x = chord_field(st.chord, st.length);
  st.x = x.v;
  st.T.setZero();

  const EndRotation rot[2] = {{u.segment<3>(3), coefficients(u.segment<3>(3).squaredNorm())},
                              {u.segment<3>(9), coefficients(u.segment<3>(9).squaredNorm())}};
  std::array<RotatedField, 2> y, z;
  for (int e = 0; e < 2; ++e) {
    // End vectors rotated by the end's increment (eq. 2.9.a).
    const RotatedField t = rotated_field(rot[e], x0_, second);
    y[e] = rotated_field(rot[e], y0_[e], second);
    z[e] = rotated_field(rot[e], z0_[e], second);
    st.t[e] = t.v;
    st.y[e] = y[e].v;
    st.z[e] = z[e].v;
    // δθy = atan2(−x·y_i, x·t_i), δθz = atan2(−x·z_i, x·t_i): eq. 2.10.a (δθ ≈ −x·y_i,
    // −x·z_i) made exact for a rotation in one local plane. Variables (c, ω_e).
    const Scalar xt = dot(x, t, second);
    const Scalar th[2] = {atan2(-dot(x, y[e], second), xt, second),
                          atan2(-dot(x, z[e], second), xt, second)};
    for (int i = 0; i < 2; ++i) {
      const int k = 2 * e + i;
      st.dq(k) = th[i].v;
      st.T.col(k).segment<3>(0) = -th[i].g.head<3>();
      st.T.col(k).segment<3>(6) = th[i].g.head<3>();
      st.T.col(k).segment<3>(3 + 6 * e) = th[i].g.tail<3>();
      if (second) st.theta_hessian[static_cast<std::size_t>(k)] = th[i].h;
    }
  }
  // Twist (eq. 2.10.c): the fictitious vectors e = R2·y10, f = R2·z10 (end 1's committed
  // y, z carried by end 2's increment) against end 1's own y1 = R1·y10, z1 = R1·z10:
  // δφ = atan2(z1·e − y1·f, y1·e + z1·f), the angle of R1ᵀR2 about x0 (exact for twist).
  // Variables (ω1, ω2).
  {
    const RotatedField e = rotated_field(rot[1], y0_[0], second);
    const RotatedField f = rotated_field(rot[1], z0_[0], second);
    const Scalar phi = atan2(dot(z[0], e, second) - dot(y[0], f, second),
                             dot(y[0], e, second) + dot(z[0], f, second), second);
    st.dq(Chord3dIndex::twist) = phi.v;
    st.T.col(Chord3dIndex::twist).segment<3>(3) = phi.g.head<3>();
    st.T.col(Chord3dIndex::twist).segment<3>(9) = phi.g.tail<3>();
    if (second) st.twist_hessian = phi.h;
  }
  // δΔ = L' − L0 = (2 c0·du + du·du)/(L' + L0) without cancellation (eq. 2.10.a); over c:
  // gradient x, Hessian P/L'.
  st.dq(Chord3dIndex::delta) = du.dot(2.0 * c0_ + du) / (st.length + l0_);
  st.T.col(Chord3dIndex::delta).segment<3>(0) = -x.v;
  st.T.col(Chord3dIndex::delta).segment<3>(6) = x.v;
  if (second) {
    st.delta_hessian = x.j;
  } else {
    for (auto& h : st.theta_hessian) h.setZero();
    st.twist_hessian.setZero();
    st.delta_hessian.setZero();
  }
  st.q = q0_ + st.dq;  // eq. 2.11
  if (!st.q.allFinite() || !st.T.allFinite())
    throw SolutionError("3D chord: chord displacements are not finite");
}

const Chord3dState& Chord3d::trial(const Vector12d& u, bool second) {
  has_trial_ = false;
  evaluate(u, second, trial_);
  has_trial_ = true;
  return trial_;
}

void Chord3d::commit() {
  if (!has_trial_) return;
  // Reset (eq. 2.12): rotate each end's (t, y, z) by the smallest rotation taking t onto
  // the chord x, removing the bending rotations now held in q0; then re-orthonormalise.
  const Vector3d x = trial_.x;
  for (int e = 0; e < 2; ++e) {
    const Vector3d k = trial_.t[e].cross(x);
    const double c = trial_.t[e].dot(x);
    // (An end turned by a half turn from the chord has no smallest rotation: then the
    // plain projection of y normal to x, the thesis's Gram-Schmidt form, is used.)
    Vector3d y = trial_.y[e];
    if (c > -1.0 + 1e-12) {
      const Matrix3d sk = skew(k);
      y = (Matrix3d::Identity() + sk + sk * sk / (1.0 + c)) * y;
    }
    if (!((y - y.dot(x) * x).norm() > 1e-8)) y = trial_.z[e].cross(x);  // y along x
    y = (y - y.dot(x) * x).normalized();
    y0_[e] = y;
    z0_[e] = x.cross(y);
  }
  x0_ = x;
  c0_ = trial_.chord;
  l0_ = trial_.length;
  q0_ = trial_.q;
  has_trial_ = false;
}

void Chord3d::set_committed(const Eigen::Vector3d& chord, const std::array<Eigen::Vector3d, 2>& y,
                            const Vector6d& q) {
  c0_ = chord;
  l0_ = chord.norm();
  x0_ = chord / l0_;
  for (int e = 0; e < 2; ++e) {
    y0_[e] = (y[e] - y[e].dot(x0_) * x0_).normalized();
    z0_[e] = x0_.cross(y0_[e]);
  }
  q0_ = q;
  has_trial_ = false;
}

}  // namespace chord::beam
