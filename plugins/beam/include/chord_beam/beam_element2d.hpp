#pragma once
/// \file beam_element2d.hpp
/// A 2D two-node chord element: the chord transformations of thesis 2.1.2 around a
/// local chord law `Local` (Quartic2d, Cubic2d, ...), implementing chord::Element with
/// total global displacements (thesis 2.3.5.1). `Local` provides
///   ChordResponse2d compute(const Eigen::Vector3d& q, bool want_tangent);
///   void commit();  void revert();
/// and optionally append_report(std::vector<std::pair<std::string, double>>&) const and
///   double deflection(const Eigen::Vector3d& q, double x) const
/// (the committed transverse position from the chord, x ∈ [−L/2, L/2], for drawing).
/// Member loads (member_loads2d.hpp): a law with an internal shape freedom provides
///   void set_span_load(const Eigen::Vector3d& g);  Eigen::Vector3d span_weights(load);
///   double span_imperfection(weights);  compute(q, want_tangent, SpanResponse2d*)
/// (its forces then hold the span loads); any other law is taken as a cubic shape over
/// (θ1, θ2), the span loads subtracted from its forces here.

#include <Eigen/Core>
#include <chord/element.hpp>
#include <chord/errors.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/member_loads2d.hpp>
#include <chord_beam/types.hpp>
#include <cmath>
#include <concepts>
#include <string>
#include <utility>
#include <vector>

namespace chord::beam {

template <class Local>
class BeamElement2d : public Element {
 public:
  BeamElement2d(std::vector<int> nodes, const Chord2d& chord, Local local)
      : nodes_(std::move(nodes)), chord_(chord), local_(std::move(local)) {}

  const std::vector<int>& nodes() const override { return nodes_; }

  void compute(const ElementTrial& trial, ElementResponse& response) override {
    if (trial.total.size() != 6)
      throw SolutionError("2D beam element: expected 6 freedoms (ux uy rz per node)");
    Vector6d force;
    Matrix6d stiffness;
    if (!loads_.empty() && trial.loads) {
      Vector6d rate;
      compute_loaded(trial.total, trial.want_tangent, force,
                     trial.want_tangent ? &stiffness : nullptr, *trial.loads, rate);
      response.load_rate = rate;
    } else {
      if (response.load_rate.size() != 0) response.load_rate.resize(0);
      compute_global(trial.total, trial.want_tangent, force,
                     trial.want_tangent ? &stiffness : nullptr);
    }
    // Into the response's own storage (ElementResponse: it holds this element's last one);
    // without the tangent the stiffness is left as it is (not read).
    response.force = force;
    if (trial.want_tangent) response.stiffness = stiffness;
  }

  /// Global forces (and tangent when `stiffness` is given) at total displacements u:
  /// eq. 2.1 → local law → eq. 2.2 and 2.3. Sets the trial state.
  void compute_global(const Vector6d& u, bool want_tangent, Vector6d& force, Matrix6d* stiffness) {
    const Chord2dState st = chord_.state(u, committed_.rotation);
    const ChordResponse2d local = local_.compute(st.q, want_tangent && stiffness != nullptr);
    force = st.global_force(local.force);
    if (!force.allFinite()) throw SolutionError("2D beam element: forces are not finite");
    if (want_tangent && stiffness) *stiffness = st.global_tangent(local.force, local.tangent);
    trial_ = {st.rotation, st.q, local.force, force};
  }

  /// Global forces, tangent and load rate at total displacements u under the member loads
  /// at `scales` (eq. ML.1). Sets the trial state.
  void compute_loaded(const Vector6d& u, bool want_tangent, Vector6d& force, Matrix6d* stiffness,
                      const MemberLoadScales& scales, Vector6d& load_rate) {
    const Chord2dState st = chord_.state(u, committed_.rotation);
    loads_.set_trial_scales(scales);
    const Eigen::Vector3d g = loads_.span_load(st, scales);
    SpanResponse2d span;
    ChordResponse2d local;
    const bool tangent = want_tangent && stiffness != nullptr;
    if constexpr (has_span_shape) {
      local_.set_span_load(g);
      local = local_.compute(st.q, true, &span);
    } else {  // a cubic shape over (θ1, θ2): the span loads act on the chord rotations
      local = local_.compute(st.q, tangent);
      local.force.template head<2>() -= g.template head<2>();
      span.shape = Eigen::Vector3d(st.q(0), st.q(1), 0.0);
      span.shape_per_q = Eigen::Vector3d(1.0, 1.0, 0.0).asDiagonal();
      span.force_per_load = Eigen::Vector3d(-1.0, -1.0, 0.0).asDiagonal();
    }
    loads_.element_response(st, scales, chord_.length(), local.force,
                            tangent ? &local.tangent : nullptr, span, force,
                            tangent ? stiffness : nullptr, load_rate);
    if (!force.allFinite()) throw SolutionError("2D beam element: forces are not finite");
    trial_ = {st.rotation, st.q, local.force, force};
  }

  /// Member loads: kept with the law's span weights; children of a subdivision get theirs
  /// from stretch().
  bool add_member_load(const MemberLoad& load) override {
    SpanLoad2d s{load, {}, 0.0};
    if constexpr (has_span_shape) {
      s.weights = local_.span_weights(load);
      s.imperfection = local_.span_imperfection(s.weights);
    } else {
      s.weights = cubic2d_span_weights(chord_.length(), load);
    }
    loads_.add(s);
    return true;
  }
  const MemberLoads2d& member_loads() const { return loads_; }
  /// Children of a subdivision: the parent's loads over [a, b] of its length, and its
  /// committed load scales (call before adopt()).
  void take_member_loads(const MemberLoads2d& parent, double a, double b) {
    for (const MemberLoad& load : parent.stretch(a, b)) add_member_load(load);
    if (parent.has_committed_scales())
      loads_.set_committed_scales(parent.committed_value(), parent.committed_rate());
  }
  /// Moment of the member loads in the simply supported span at x (sign of eq. 3.49).
  double span_moment(double x, bool committed = false) const {
    return loads_.empty() ? 0.0 : loads_.span_moment(chord_.length(), x, committed);
  }

  void commit() override {
    local_.commit();
    loads_.commit();
    committed_ = trial_;
  }
  void revert() override {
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

  /// Committed chord forces "M1", "M2", "F", the local law's own entries (quartic: "t"),
  /// and the global end forces "Fx1", "Fy1", "Mz1", "Fx2", "Fy2", "Mz2".
  ElementReport report() const override {
    ElementReport out;
    out.reserve(16);  // one allocation: these, the law's and a derived element's few
    out.emplace_back("M1", committed_.chord_force(0));
    out.emplace_back("M2", committed_.chord_force(1));
    out.emplace_back("F", committed_.chord_force(2));
    if constexpr (requires(const Local& l, ElementReport& r) { l.append_report(r); })
      local_.append_report(out);
    const char* names[6] = {"Fx1", "Fy1", "Mz1", "Fx2", "Fy2", "Mz2"};
    for (int i = 0; i < 6; ++i) out.emplace_back(names[i], committed_.global_force(i));
    return out;
  }

  /// Take the state at total displacements u as the committed one (an element created by
  /// subdivision, thesis 3.4): `Local` provides adopt(q) setting its committed state at
  /// chord displacements q; `reference_rotation` guides the chord rotation's branch.
  void adopt(const Vector6d& u, double reference_rotation) {
    if (!loads_.empty() && loads_.has_committed_scales()) {
      // Under member loads: the loaded state at the parent's committed scales.
      const Vector value = loads_.committed_value(), rate = loads_.committed_rate();
      const MemberLoadScales scales{value, rate};
      const Chord2dState st = chord_.state(u, reference_rotation);
      if constexpr (has_span_shape) local_.set_span_load(loads_.span_load(st, scales));
      local_.adopt(st.q);
      // The same state again (no increment from it), for the forces with the loads.
      Vector6d force, load_rate;
      committed_.rotation = reference_rotation;
      compute_loaded(u, false, force, nullptr, scales, load_rate);
      local_.commit();
      loads_.commit();
      committed_ = trial_;
      return;
    }
    const Chord2dState st = chord_.state(u, reference_rotation);
    const ChordResponse2d local = local_.adopt(st.q);
    const Vector6d force = st.global_force(local.force);
    committed_ = trial_ = {st.rotation, st.q, local.force, force};
  }

  /// The committed deflected shape: points along the current chord (direction ψ + ρ, length
  /// L + Δ, eq. 2.1) offset normally by the local law's deflection(); straight (empty) when
  /// the law has none.
  std::vector<Eigen::Vector3d> deflected_shape(const Eigen::Vector3d& first_end,
                                               int segments) const override {
    if constexpr (requires(const Local& l, const Eigen::Vector3d& q) {
                    { l.deflection(q, 0.0) } -> std::convertible_to<double>;
                  }) {
      const double L = chord_.length();
      const double current = L + committed_.q(2);
      const double angle = chord_.angle() + committed_.rotation;
      const Eigen::Vector3d along(std::cos(angle), std::sin(angle), 0.0);
      const Eigen::Vector3d normal(-along.y(), along.x(), 0.0);
      std::vector<Eigen::Vector3d> points;
      points.reserve(static_cast<std::size_t>(segments) + 1);
      for (int i = 0; i <= segments; ++i) {
        const double xi = static_cast<double>(i) / segments;
        points.push_back(first_end + xi * current * along +
                         local_.deflection(committed_.q, (xi - 0.5) * L) * normal);
      }
      return points;
    } else {
      return {};
    }
  }

  /// Checkpoints: the local law's state (its static io()) and the chord snapshots.
  bool save_state(StateWriter& out) const override {
    out(*this);
    return true;
  }
  void load_state(StateReader& in) override { in(*this); }
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.local_, self.trial_, self.committed_);
    if (!self.loads_.empty()) ar(self.loads_);
  }

  const Chord2d& chord() const { return chord_; }
  const Local& local() const { return local_; }
  Local& local() { return local_; }
  double trial_rotation() const { return trial_.rotation; }
  const Eigen::Vector3d& trial_chord_force() const { return trial_.chord_force; }
  const Eigen::Vector3d& trial_chord_displacement() const { return trial_.q; }
  double committed_rotation() const { return committed_.rotation; }
  const Eigen::Vector3d& committed_chord_displacement() const { return committed_.q; }
  const Eigen::Vector3d& committed_chord_force() const { return committed_.chord_force; }
  const Vector6d& committed_global_force() const { return committed_.global_force; }

 private:
  struct Snapshot {
    double rotation = 0.0;
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    Eigen::Vector3d chord_force = Eigen::Vector3d::Zero();
    Vector6d global_force = Vector6d::Zero();
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.rotation, self.q, self.chord_force, self.global_force);
    }
  };

  static constexpr bool has_span_shape =
      requires(Local & l, const Eigen::Vector3d& g, const MemberLoad& m) {
    l.set_span_load(g);
    l.span_weights(m);
  };

  std::vector<int> nodes_;
  Chord2d chord_;
  Local local_;
  MemberLoads2d loads_;
  Snapshot trial_;
  Snapshot committed_;
};

}  // namespace chord::beam
