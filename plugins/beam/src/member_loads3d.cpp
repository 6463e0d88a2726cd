#include <algorithm>
#include <chord_beam/member_loads3d.hpp>

namespace chord::beam {

namespace {

struct LoadAt3d {
  Eigen::Vector3d p;  ///< global components
  double px = 0.0, py = 0.0, pz = 0.0;
  double measure = 1.0, share1 = 0.5, share2 = 0.5;
};

LoadAt3d load_at(const SpanLoad3d& s, const ChordFrame3d& f, double L) {
  LoadAt3d a;
  const Eigen::Vector3d& v = s.load.value;
  a.p = s.load.local_axes ? Eigen::Vector3d(v.x() * f.x + v.y() * f.y + v.z() * f.z) : v;
  a.px = a.p.dot(f.x);
  a.py = a.p.dot(f.y);
  a.pz = a.p.dot(f.z);
  if (s.load.kind == MemberLoad::Kind::distributed) {
    a.measure = L;
  } else {
    a.share1 = 1.0 - s.load.at;
    a.share2 = s.load.at;
  }
  return a;
}

/// Per-plane weights spread over g = (θ1y, θ1z, θ2y, θ2z, ty, tz).
Vector6d spread(const Eigen::Vector3d& c, double py, double pz) {
  Vector6d g;
  g << py * c(0), pz * c(0), py * c(1), pz * c(1), py * c(2), pz * c(2);
  return g;
}

}  // namespace

ChordFrame3d chord_frame(const Chord3dState& st) {
  ChordFrame3d f;
  f.x = st.x;
  f.length = st.length;
  Eigen::Vector3d y = st.y[0] + st.y[1];
  y -= y.dot(f.x) * f.x;
  if (y.norm() < 1e-8) y = st.y[0] - st.y[0].dot(f.x) * f.x;
  f.y = y.normalized();
  f.z = f.x.cross(f.y);
  return f;
}

Vector6d MemberLoads3d::span_load(const ChordFrame3d& frame,
                                  const Eigen::Ref<const Vector>& value) const {
  Vector6d g = Vector6d::Zero();
  for (const SpanLoad3d& s : loads_) {
    const LoadAt3d a = load_at(s, frame, 1.0);
    g += value[s.load.source] * spread(s.weights, a.py, a.pz);
  }
  return g;
}

void MemberLoads3d::element_response(const Chord3dState& st, const ChordFrame3d& frame,
                                     const MemberLoadScales& scales, double L, const Vector6d& f,
                                     const SpanResponse3d& span, Vector12d& force,
                                     Vector12d& load_rate) {
  force = st.global_force(f);
  Vector6d g_rate = Vector6d::Zero();
  trial_pn_.resize(loads_.size());  // sized once: no allocation per trial
  for (std::size_t i = 0; i < loads_.size(); ++i) {
    const LoadAt3d a = load_at(loads_[i], frame, L);
    const double value = scales.value[loads_[i].load.source];
    trial_pn_[i] = value * Eigen::Vector2d(a.py, a.pz);
    g_rate += scales.rate[loads_[i].load.source] * spread(loads_[i].weights, a.py, a.pz);
  }
  load_rate = -st.global_force(span.force_per_load * g_rate);
  for (std::size_t i = 0; i < loads_.size(); ++i) {
    const SpanLoad3d& s = loads_[i];
    const LoadAt3d a = load_at(s, frame, L);  // recomputed (a few products) rather than stored
    const double value = scales.value[s.load.source], rate = scales.rate[s.load.source];
    for (int node = 0; node < 2; ++node) {
      const double share = (node == 0 ? a.share1 : a.share2) * a.measure;
      force.segment<3>(6 * node) -= value * share * a.p;
      load_rate.segment<3>(6 * node) += rate * share * a.p;
    }
    // eq. ML.3: the chord frame's rotation. Across: ω = x × (u2 − u1)/L'; twist: the ends'
    // mean rotation about x.
    const double Vy = s.weights.dot(Eigen::Vector3d(span.shape(0), span.shape(2), span.shape(4))) +
                      s.imperfection(0);
    const double Vz = s.weights.dot(Eigen::Vector3d(span.shape(1), span.shape(3), span.shape(5))) +
                      s.imperfection(1);
    const Eigen::Vector3d across = a.px * (Vz * frame.y - Vy * frame.z);
    const double twist = Vy * a.pz - Vz * a.py;
    const Eigen::Vector3d on_translation = across.cross(frame.x) / frame.length;
    for (const auto& [factor, target] : {std::pair{value, &force}, std::pair{-rate, &load_rate}}) {
      target->segment<3>(0) += factor * on_translation;
      target->segment<3>(6) -= factor * on_translation;
      target->segment<3>(3) -= factor * 0.5 * twist * frame.x;
      target->segment<3>(9) -= factor * 0.5 * twist * frame.x;
    }
  }
}

}  // namespace chord::beam
