#include <algorithm>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/member_loads2d.hpp>

namespace chord::beam {

namespace {

/// Directions and intensities of one load at chord `st` (eq. ML.1).
struct LoadAt {
  Eigen::Vector2d p;   ///< global components
  double pn = 0.0;     ///< p·n'
  double pe = 0.0;     ///< p·e'
  bool turns = false;  ///< global load: p_n, p_e change with the chord rotation
  double measure = 1.0;
  double share1 = 0.5, share2 = 0.5;
};

LoadAt load_at(const SpanLoad2d& s, const Chord2dState& st, double L) {
  const Eigen::Vector2d e(st.c, st.s), n(-st.s, st.c);
  const Eigen::Vector2d v = s.load.value.head<2>();
  LoadAt a;
  if (s.load.local_axes) {
    a.pe = v.x();
    a.pn = v.y();
    a.p = a.pe * e + a.pn * n;
  } else {
    a.p = v;
    a.pn = v.dot(n);
    a.pe = v.dot(e);
    a.turns = true;
  }
  if (s.load.kind == MemberLoad::Kind::distributed) {
    a.measure = L;
  } else {
    a.share1 = 1.0 - s.load.at;
    a.share2 = s.load.at;
  }
  return a;
}

/// ∂ρ/∂u: ρ the chord rotation (θ = a − ρ, eq. 2.2.b).
Vector6d rotation_gradient(const Chord2dState& st) {
  Vector6d d;
  const double sl = st.s / st.length, cl = st.c / st.length;
  d << sl, -cl, 0.0, -sl, cl, 0.0;
  return d;
}

}  // namespace

Eigen::Vector3d cubic2d_span_weights(double L, const MemberLoad& load) {
  if (load.kind == MemberLoad::Kind::distributed) return {L * L / 12.0, -L * L / 12.0, 0.0};
  const double x = (load.at - 0.5) * L;
  return {cubic2d_shape(L, 1.0, 0.0, x), cubic2d_shape(L, 0.0, 1.0, x), 0.0};
}

Eigen::Vector3d MemberLoads2d::span_load(const Chord2dState& st,
                                         const MemberLoadScales& scales) const {
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
  for (const SpanLoad2d& s : loads_) {
    const LoadAt a = load_at(s, st, 1.0);
    g += scales.value[s.load.source] * a.pn * s.weights;
  }
  return g;
}

void MemberLoads2d::element_response(const Chord2dState& st, const MemberLoadScales& scales,
                                     double L, const Eigen::Vector3d& f, const Eigen::Matrix3d* k,
                                     const SpanResponse2d& span, Vector6d& force,
                                     Matrix6d* stiffness, Vector6d& load_rate) {
  const Vector6d drho = rotation_gradient(st);
  const Eigen::Vector2d e(st.c, st.s), n(-st.s, st.c);
  // Generalized span loads g = Σ s·p_n·c, their rates and gradients over u.
  Eigen::Vector3d g_rate = Eigen::Vector3d::Zero();
  Eigen::Matrix<double, 3, 6> G = Eigen::Matrix<double, 3, 6>::Zero();
  trial_pn_.resize(loads_.size());  // sized once: no allocation per trial
  for (std::size_t i = 0; i < loads_.size(); ++i) {
    const SpanLoad2d& s = loads_[i];
    const LoadAt a = load_at(s, st, L);
    const double value = scales.value[s.load.source], rate = scales.rate[s.load.source];
    trial_pn_[i] = value * a.pn;
    g_rate += rate * a.pn * s.weights;
    if (a.turns) G -= (value * a.pe) * s.weights * drho.transpose();  // ∂p_n/∂u = −p_e ∂ρ/∂u
  }
  // The law's chord forces already hold the span loads (f = f_int − (g1, g2, 0)).
  force = st.T * f;
  load_rate = -st.T * (span.force_per_load * g_rate);
  if (stiffness) {
    *stiffness = st.T * (*k) * st.T.transpose() + st.geometric_stiffness(f);
    *stiffness += st.T * span.force_per_load * G;
  }
  const Eigen::Matrix<double, 1, 6> pt_per_u = G.row(2);
  const double pt_rate = g_rate(2);
  for (std::size_t i = 0; i < loads_.size(); ++i) {
    const SpanLoad2d& s = loads_[i];
    const LoadAt a = load_at(s, st, L);  // recomputed (a few products) rather than stored
    const double value = scales.value[s.load.source], rate = scales.rate[s.load.source];
    // Nodal shares of the resultant (eq. ML.1, first term).
    for (int node = 0; node < 2; ++node) {
      const double share = (node == 0 ? a.share1 : a.share2) * a.measure;
      force.segment<2>(3 * node) -= value * share * a.p;
      load_rate.segment<2>(3 * node) += rate * share * a.p;
      if (stiffness && !a.turns)  // a local load turns with the chord: ∂p/∂ρ = p_e n' − p_n e'
        stiffness->block<2, 6>(3 * node, 0) -=
            (value * share) * (a.pe * n - a.pn * e) * drho.transpose();
    }
    // The chord-rotation term −p_e·V·δψ' (eq. ML.1, last term).
    const double V = s.weights.dot(span.shape) + s.imperfection;
    force += (value * a.pe * V) * drho;
    const double V_per_pt = s.weights.dot(span.shape_per_pt);
    load_rate -= (rate * a.pe * V + value * a.pe * V_per_pt * pt_rate) * drho;
    if (stiffness) {
      const Eigen::Matrix<double, 1, 6> V_per_u =
          s.weights.transpose() * span.shape_per_q * st.T.transpose() + V_per_pt * pt_per_u;
      Eigen::Matrix<double, 1, 6> pe_per_u = Eigen::Matrix<double, 1, 6>::Zero();
      if (a.turns) pe_per_u = a.pn * drho.transpose();  // ∂p_e/∂u = p_n ∂ρ/∂u
      *stiffness += value * drho * (V * pe_per_u + a.pe * V_per_u);
      *stiffness -= (value * a.pe * V) * st.second_derivative(0);  // ∂²ρ/∂u² = −∂²θ/∂u²
    }
  }
}

}  // namespace chord::beam
