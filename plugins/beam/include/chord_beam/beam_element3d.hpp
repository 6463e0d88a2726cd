#pragma once
/// \file beam_element3d.hpp
/// A 3D two-node chord element: the incremental 3D chord system of thesis 2.2.2
/// (chord3d.hpp, eq. 2.9–2.14) around a local chord law `Local` (Quartic3d, Cubic3d, ...),
/// implementing chord::Element with global displacement *increments* from the last
/// committed state (thesis 7.24; ElementTrial::increment). The 3D counterpart of
/// beam_element2d.hpp; usage recipe in docs/derivations/chord3d.md section 9. `Local`
/// provides
///   ChordResponse3d compute(const Vector6d& q, bool want_tangent);
///   void commit();  void revert();
/// and optionally append_report(std::vector<std::pair<std::string, double>>&) const and
///   Eigen::Vector2d deflection(const Vector6d& q, double x) const
/// (the committed transverse position (v along local y, w along local z) from the chord,
/// x ∈ [−L/2, L/2], for drawing).
/// Chord displacements q = (θ1y, θ1z, θ2y, θ2z, Δ, φ), forces (M1y, M1z, M2y, M2z, F, T).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <chord/element.hpp>
#include <chord/errors.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/member_loads2d.hpp>
#include <chord_beam/member_loads3d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_beam/types.hpp>
#include <concepts>
#include <string>
#include <utility>
#include <vector>

namespace chord::beam {

template <class Local>
class BeamElement3d : public Element {
 public:
  BeamElement3d(std::vector<int> nodes, const Chord3d& chord, Local local)
      : nodes_(std::move(nodes)), chord_(chord), local_(std::move(local)) {}

  const std::vector<int>& nodes() const override { return nodes_; }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    if (trial.increment.size() != 12)
      throw SolutionError("3D beam element: expected 12 freedoms (ux uy uz rx ry rz per node)");
    Vector12d force;
    Matrix12d stiffness;
    if (!loads_.empty() && trial.loads) {
      Vector12d rate;
      compute_loaded(trial.increment, trial.want_tangent, force,
                     trial.want_tangent ? &stiffness : nullptr, *trial.loads, rate);
      response.load_rate = rate;
    } else {
      if (response.load_rate.size() != 0) response.load_rate.resize(0);
      compute_increment(trial.increment, trial.want_tangent, force,
                        trial.want_tangent ? &stiffness : nullptr);
    }
    // Into the response's own storage (ElementResponse: it holds this element's last one);
    // without the tangent the stiffness is left as it is (not read).
    response.force = force;
    if (trial.want_tangent) response.stiffness = stiffness;
  }

  /// Global forces (and tangent when `stiffness` is given) at increments u from the
  /// committed state: eq. 2.9–2.11 → local law → eq. 2.13.c and 2.14. Sets the trial.
  void compute_increment(const Vector12d& u, bool want_tangent, Vector12d& force,
                         Matrix12d* stiffness) {
    const bool tangent = want_tangent && stiffness != nullptr;
    const Chord3dState& st = chord_.trial(u, tangent);
    const ChordResponse3d local = local_.compute(st.q, tangent);
    force = st.global_force(local.force);
    if (!force.allFinite()) throw SolutionError("3D beam element: forces are not finite");
    if (tangent) *stiffness = st.global_tangent(local.force, local.tangent);
    trial_ = {st.q, local.force, force};
  }

  /// Member loads at `scales` (member_loads3d.hpp, eq. ML.1–ML.3). Sets the trial.
  void compute_loaded(const Vector12d& u, bool want_tangent, Vector12d& force, Matrix12d* stiffness,
                      const MemberLoadScales& scales, Vector12d& load_rate) {
    const bool tangent = want_tangent && stiffness != nullptr;
    const Chord3dState& st = chord_.trial(u, tangent);
    loads_.set_trial_scales(scales);
    const ChordResponse3d local = loaded_response(st, scales, tangent, force, load_rate);
    if (!force.allFinite()) throw SolutionError("3D beam element: forces are not finite");
    if (tangent) *stiffness = st.global_tangent(local.force, local.tangent);
    trial_ = {st.q, local.force, force};
  }

  /// Member loads: kept with the law's span weights (a law without a span shape: cubic).
  bool add_member_load(const MemberLoad& load) override {
    SpanLoad3d s{load, {}, Eigen::Vector2d::Zero()};
    if constexpr (has_span_shape) {
      s.weights = local_.span_weights(load);
      s.imperfection = local_.span_imperfection(s.weights);
    } else {
      s.weights = cubic2d_span_weights(chord_.initial_length(), load);
    }
    loads_.add(s);
    return true;
  }
  const MemberLoads3d& member_loads() const { return loads_; }
  /// Children of a subdivision: the parent's loads over [a, b] and its committed scales.
  void take_member_loads(const MemberLoads3d& parent, double a, double b) {
    for (const MemberLoad& load : parent.stretch(a, b)) add_member_load(load);
    if (parent.has_committed_scales())
      loads_.set_committed_scales(parent.committed_value(), parent.committed_rate());
  }
  /// Span moments of the member loads (about local z, about local y) at x, trial.
  Eigen::Vector2d span_moment(double x, bool committed = false) const {
    return loads_.empty() ? Eigen::Vector2d::Zero()
                          : loads_.span_moment(chord_.initial_length(), x, committed);
  }

  /// Accepts the last trial (the kernel evaluates the converged state last): the chord
  /// resets its end vectors (eq. 2.12), the local law keeps its internal state.
  void commit() override {
    chord_.commit();
    local_.commit();
    loads_.commit();
    committed_ = trial_;
  }
  void revert() override {
    chord_.revert();
    local_.revert();
    loads_.revert();
    trial_ = committed_;
  }

  /// The local law's events (plastic-hinge laws: hinges formed and closed).
  std::vector<std::string> take_events() override {
    if constexpr (requires(Local & l) { l.take_events(); })
      return local_.take_events();
    else
      return {};
  }

  /// Committed chord forces "M1y", "M1z", "M2y", "M2z", "F", "T", the local law's own
  /// entries (quartic: "ty", "tz"), and the global end forces "Fx1" … "Mz2" (moments are
  /// conjugate to the rotation-vector increments of the last step: semi-tangential,
  /// eq. 2.8).
  ElementReport report() const override {
    static constexpr const char* chord_names[6] = {"M1y", "M1z", "M2y", "M2z", "F", "T"};
    static constexpr const char* global_names[12] = {"Fx1", "Fy1", "Fz1", "Mx1", "My1", "Mz1",
                                                     "Fx2", "Fy2", "Fz2", "Mx2", "My2", "Mz2"};
    ElementReport out;
    out.reserve(24);  // one allocation: these, the law's and a derived element's few
    for (int i = 0; i < 6; ++i) out.emplace_back(chord_names[i], committed_.chord_force(i));
    if constexpr (requires(const Local& l, ElementReport& r) { l.append_report(r); })
      local_.append_report(out);
    for (int i = 0; i < 12; ++i) out.emplace_back(global_names[i], committed_.global_force(i));
    return out;
  }

  /// The committed deflected shape: points along the committed chord (eq. 2.9.b, 2.12)
  /// offset by the local law's deflection() along the local y and z (the mean of the two
  /// ends' committed axes, normal to the chord); straight (empty) when the law has none.
  std::vector<Eigen::Vector3d> deflected_shape(const Eigen::Vector3d& first_end,
                                               int segments) const override {
    if constexpr (requires(const Local& l, const Vector6d& q) {
                    { l.deflection(q, 0.0) } -> std::convertible_to<Eigen::Vector2d>;
                  }) {
      const double L = chord_.initial_length();
      const Eigen::Vector3d& chord = chord_.committed_chord();
      const Eigen::Vector3d x = chord_.committed_x();
      Eigen::Vector3d y = chord_.committed_y(0) + chord_.committed_y(1);
      y -= y.dot(x) * x;
      y = y.norm() > 1e-6 ? y.normalized() : chord_.committed_y(0);
      const Eigen::Vector3d z = x.cross(y);
      std::vector<Eigen::Vector3d> points;
      points.reserve(static_cast<std::size_t>(segments) + 1);
      for (int i = 0; i <= segments; ++i) {
        const double xi = static_cast<double>(i) / segments;
        const Eigen::Vector2d vw = local_.deflection(committed_.q, (xi - 0.5) * L);
        points.push_back(first_end + xi * chord + vw(0) * y + vw(1) * z);
      }
      return points;
    } else {
      return {};
    }
  }

  /// Take a committed state directly (an element created by subdivision, thesis 3.4): the
  /// chord's (Chord3d::set_committed) and the local law's at the total chord displacements
  /// q (`Local::adopt(q)`).
  void adopt(const Eigen::Vector3d& chord, const std::array<Eigen::Vector3d, 2>& y,
             const Vector6d& q) {
    chord_.set_committed(chord, y, q);
    const Chord3dState st = chord_.evaluate(Vector12d::Zero(), false);
    if (!loads_.empty() && loads_.has_committed_scales()) {
      const Vector value = loads_.committed_value(), rate = loads_.committed_rate();
      const MemberLoadScales scales{value, rate};
      if constexpr (has_span_shape) local_.set_span_load(loads_.span_load(chord_frame(st), value));
      local_.adopt(q);
      Vector12d force, load_rate;
      const ChordResponse3d local = loaded_response(st, scales, false, force, load_rate);
      local_.commit();
      loads_.commit();
      committed_ = trial_ = {q, local.force, force};
      return;
    }
    const ChordResponse3d local = local_.adopt(q);
    committed_ = trial_ = {q, local.force, st.global_force(local.force)};
  }

  /// Checkpoints: the chord (end vectors), the local law's state and the snapshots.
  bool save_state(StateWriter& out) const override {
    out(*this);
    return true;
  }
  void load_state(StateReader& in) override { in(*this); }
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.chord_, self.local_, self.trial_, self.committed_);
    if (!self.loads_.empty()) ar(self.loads_);
  }

  const Chord3d& chord() const { return chord_; }
  const Local& local() const { return local_; }
  Local& local() { return local_; }
  const Vector6d& committed_chord_displacement() const { return committed_.q; }
  /// Chord displacements and forces of the last trial (the committed ones after commit()).
  const Vector6d& trial_chord_displacement() const { return trial_.q; }
  const Vector6d& trial_chord_force() const { return trial_.chord_force; }
  const Vector6d& committed_chord_force() const { return committed_.chord_force; }
  const Vector12d& committed_global_force() const { return committed_.global_force; }

 private:
  struct Snapshot {
    Vector6d q = Vector6d::Zero();
    Vector6d chord_force = Vector6d::Zero();
    Vector12d global_force = Vector12d::Zero();
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.q, self.chord_force, self.global_force);
    }
  };

  static constexpr bool has_span_shape =
      requires(Local & l, const Vector6d& g, const MemberLoad& m) {
    l.set_span_load(g);
    l.span_weights(m);
  };

  /// The law under the span loads at `st` and the global forces with the loads.
  ChordResponse3d loaded_response(const Chord3dState& st, const MemberLoadScales& scales,
                                  bool want_tangent, Vector12d& force, Vector12d& load_rate) {
    const ChordFrame3d frame = chord_frame(st);
    const Vector6d g = loads_.span_load(frame, scales.value);
    SpanResponse3d span;
    ChordResponse3d local;
    if constexpr (has_span_shape) {
      local_.set_span_load(g);
      local = local_.compute(st.q, true, &span);
    } else {  // a cubic shape: the span loads act on the chord rotations
      local = local_.compute(st.q, want_tangent);
      local.force.template head<4>() -= g.template head<4>();
      span.shape.head<4>() = st.q.head<4>();
      span.force_per_load.topLeftCorner<4, 4>() = -Eigen::Matrix4d::Identity();
    }
    loads_.element_response(st, frame, scales, chord_.initial_length(), local.force, span, force,
                            load_rate);
    return local;
  }

  std::vector<int> nodes_;
  Chord3d chord_;
  Local local_;
  MemberLoads3d loads_;
  Snapshot trial_;
  Snapshot committed_;
};

}  // namespace chord::beam
