#pragma once
/// \file hinge_law.hpp
/// The plastic-hinge quartic chord law (thesis 3.2): rigid–perfectly plastic hinges at the
/// two ends of the elastic quartic, governed by the axial–biaxial interaction surface of
/// the section (interaction_surface.hpp). The elastic quartic sees the elastic chord
/// displacements qe = q − qp (eq. 3.7); the plastic ones qp grow by the associated flow rule
/// δqp = Σ_h N_h b_h (eq. 3.2) at plastic hinges. Everything is computed from the last
/// equilibrium state (3.2.4.1), so a trial never changes the committed state.
///
/// One increment δq of chord displacements (from the committed q) is applied as:
///  1. hinges plastic at the start (and not suppressed, 3.2.4.3) flow: b from eq. 3.11–3.12
///     with the normals and elastic tangent at the start, plus D⁻¹(φ − 1) for a hinge that
///     starts outside the surface (after its suppressed step); a negative b is elastic
///     unloading (the hinge turns rigid, b of the other recomputed; if the other's flow
///     would then load it past the surface, the other hinge sets are tried); then the stress
///     states are corrected back to the surface by b ← b + D⁻¹(φ − 1) (eq. 3.13–3.16). A
///     rest of the increment at rounding level is applied elastically;
///  2. sub-increments: the step is applied once, then split into n pieces from the change of
///     the normalized stress states and normals (eq. 3.17–3.19);
///  3. a rigid hinge that ends outside the surface scales the piece back by a reduction
///     factor r found by safeguarded quadratic (inverse) interpolation until φ ∈ [1, 1 + 10⁻⁶]
///     (3.2.2.2); the hinge turns plastic and the rest (1 − r) of the piece is applied;
///  4. full axial plasticity (3.2.2.4): a path reaching the axial capacity ±Fp is scaled back
///     to it; at the tip the stress state does not change while the plastic increment lies
///     within the cone of boundary normals (eq. 3.20–3.24); otherwise the element is partly
///     unloaded onto the surface next to the tip, in the direction of the rotations, and the
///     increment proceeds as in 1–3.
/// The chord tangent (eq. 3.25–3.30) is k = ke − ke N D⁻¹ Nᵀ ke over the hinges plastic at
/// the trial; at full axial plasticity it is zero except the torsional GJ/L (eq. 3.31).
///
/// Dimension traits (`Plane` / `Space` below) say which chord forces each hinge's interaction
/// uses; the elastic law (`Quartic2d`, `Quartic3d`) provides `evaluate` (const), `compute`,
/// `commit`, `revert`.

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <chord/errors.hpp>
#include <chord_beam/interaction_surface.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace chord::quartic_hinge {

/// 2D: chord freedoms (θ1, θ2, Δ); hinge h bends about local z with moment M_h.
struct Plane {
  static constexpr int n = 3;
  using Vec = Eigen::Vector3d;
  using Mat = Eigen::Matrix3d;
  using Elastic = beam::Quartic2d;
  using Response = beam::ChordResponse2d;
  using Span = beam::SpanResponse2d;
  static constexpr int axial = 2;
  static constexpr int twist = -1;
  static constexpr std::array<int, 2> mz{0, 1};    ///< moment about local z (x–y plane)
  static constexpr std::array<int, 2> my{-1, -1};  ///< moment about local y (none in 2D)
};

/// 3D: chord freedoms (θ1y, θ1z, θ2y, θ2z, Δ, φ) of chord3d.hpp. θ·y/M·y bend the local x–y
/// plane (moment about local z, the surface's Mz); θ·z/M·z the x–z plane (about y, My).
struct Space {
  static constexpr int n = 6;
  using Vec = beam::Vector6d;
  using Mat = beam::Matrix6d;
  using Elastic = beam::Quartic3d;
  using Response = beam::ChordResponse3d;
  using Span = beam::SpanResponse3d;
  static constexpr int axial = 4;
  static constexpr int twist = 5;
  static constexpr std::array<int, 2> mz{0, 2};
  static constexpr std::array<int, 2> my{1, 3};
};

/// State of a hinge end.
enum class HingeState { rigid = 0, plastic = 1 };

/// Options of the hinge law.
struct HingeOptions {
  /// Per end: −1 never suppressed; 0 suppressed (held rigid) in steps with an even number of
  /// committed steps so far, 1 in odd ones (thesis 3.2.4.3, alternating with the neighbour).
  std::array<int, 2> suppression{-1, -1};
  double surface_tolerance = 1e-6;  ///< φ ∈ [1, 1 + tol] accepted (3.2.2.2)
  int max_sub_increments = 100;     ///< cap on n of eq. 3.17
};

template <class D>
class HingeLaw {
 public:
  using Vec = typename D::Vec;
  using Mat = typename D::Mat;
  using Elastic = typename D::Elastic;
  using Response = typename D::Response;

  HingeLaw(Elastic elastic, std::shared_ptr<const beam::InteractionSurface> surface,
           HingeOptions options = {})
      : elastic_(std::move(elastic)), surface_(std::move(surface)), options_(options) {
    const auto r = elastic_.evaluate(Vec::Zero(), true);
    committed_.force = r.force;
    committed_.ke = r.tangent;
    trial_ = committed_;
  }

  /// The law of a child of a split (3.4.1.2): `elastic` the quartic over the child's span,
  /// this law's interaction surface and options with `suppression` for the child's ends.
  HingeLaw child_law(Elastic elastic, std::array<int, 2> suppression) const {
    HingeOptions o = options_;
    o.suppression = suppression;
    return HingeLaw(std::move(elastic), surface_, o);
  }

  /// Chord forces and tangent at total chord displacements q (from the committed state).
  /// Member loads: the elastic quartic carries the span loads, so the hinges see the end
  /// moments they make. `span` gets the elastic quartic's sensitivities at qe: exact
  /// while the ends are rigid, an approximation of the tangent while hinges flow.
  Response compute(const Vec& q, bool want_tangent = true, typename D::Span* span = nullptr) {
    if (!q.allFinite()) throw SolutionError("quartic_hinge: chord displacements are not finite");
    State s = committed_;
    advance(s, q - committed_.total());
    // Final evaluation keeps the elastic law's trial (mid-side displacements) at qe.
    const auto r = elastic_.compute(s.qe, true, span);
    s.force = r.force;
    s.ke = r.tangent;
    trial_ = s;
    Response out;
    out.force = s.force;
    if (want_tangent) out.tangent = chord_tangent(s);
    return out;
  }

  template <class G>
  void set_span_load(const G& g) {
    elastic_.set_span_load(g);
  }
  template <class L>
  auto span_weights(const L& load) const {
    return elastic_.span_weights(load);
  }
  template <class W>
  auto span_imperfection(const W& weights) const {
    return elastic_.span_imperfection(weights);
  }

  void commit() {
    for (int h = 0; h < 2; ++h) {
      const bool was = committed_.plastic[h], is = trial_.plastic[h];
      if (is != was)
        events_.push_back(std::string(is ? "P.H.F." : "P.H.C.") + " plastic hinge " +
                          (is ? "formed" : "closed") + " at end " + std::to_string(h + 1) +
                          describe_hinge(trial_, h));
    }
    if (trial_.axial != committed_.axial)
      events_.push_back(trial_.axial != 0 ? std::string("full axial plasticity (") +
                                                (trial_.axial > 0 ? "tension" : "compression") + ")"
                                          : std::string("unloaded from full axial plasticity"));
    committed_ = trial_;
    ++committed_.steps;
    trial_ = committed_;
    elastic_.commit();
  }
  void revert() {
    trial_ = committed_;
    elastic_.revert();
  }

  std::vector<std::string> take_events() { return std::exchange(events_, {}); }

  /// Checkpoints: the elastic quartic's state and the hinge states, committed and trial.
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.elastic_, self.committed_, self.trial_);
  }

  /// Committed hinge states, interaction values and plastic chord displacements.
  void append_report(std::vector<std::pair<std::string, double>>& out) const {
    elastic_.append_report(out);
    for (int h = 0; h < 2; ++h) {
      const std::string e = std::to_string(h + 1);
      out.emplace_back("hinge" + e, committed_.plastic[h] ? 1.0 : 0.0);
      out.emplace_back("phi" + e, interaction(committed_.force, h));
    }
    out.emplace_back("axial_plastic", committed_.axial);
    static const char* names2[] = {"theta_p1", "theta_p2", "delta_p"};
    static const char* names3[] = {"theta_p1y", "theta_p1z", "theta_p2y",
                                   "theta_p2z", "delta_p",   "twist_p"};
    for (int i = 0; i < D::n; ++i)
      out.emplace_back(D::n == 3 ? names2[i] : names3[i], committed_.qp(i));
  }

  /// Plastic state of an element created by subdivision (thesis 3.4.1.2): plastic chord
  /// displacements, hinge states and the parent's step count (for the alternation of
  /// suppressed hinges). Call before adopt().
  void set_plastic_state(const Vec& qp, std::array<bool, 2> plastic, long steps) {
    committed_.qp = qp;
    committed_.plastic = plastic;
    committed_.steps = steps;
    trial_ = committed_;
  }
  /// Committed state at total chord displacements q with the plastic state as set.
  Response adopt(const Vec& q) {
    State s = committed_;
    s.qe = q - s.qp;
    const auto r = elastic_.compute(s.qe, true);
    s.force = r.force;
    s.ke = r.tangent;
    elastic_.commit();
    committed_ = trial_ = s;
    Response out;
    out.force = s.force;
    out.tangent = chord_tangent(s);
    return out;
  }

  /// Committed deflected shape for drawing: the elastic quartic's (the hinges are kinks at
  /// the ends, so the elastic chord displacements qe shape the span).
  auto deflection(const Vec& /*q*/, double x) const {
    return elastic_.deflection(committed_.qe, x);
  }

  // ---- inspection (tests, subdivision)
  std::shared_ptr<const beam::InteractionSurface> surface_pointer() const { return surface_; }
  const HingeOptions& options() const { return options_; }
  long committed_steps() const { return committed_.steps; }
  const Vec& trial_force() const { return trial_.force; }
  const Vec& trial_elastic_displacement() const { return trial_.qe; }
  const Vec& committed_elastic_displacement() const { return committed_.qe; }
  std::array<bool, 2> committed_hinges() const { return committed_.plastic; }
  bool committed_plastic(int h) const { return committed_.plastic[h]; }
  bool trial_plastic(int h) const { return trial_.plastic[h]; }
  /// No hinge has formed, at the trial or before, and no plastic deformation: the law is the
  /// elastic quartic's (geometric refinement applies, docs/geometric-refinement.md).
  bool hinge_free() const {
    return !trial_.plastic[0] && !trial_.plastic[1] && !committed_.plastic[0] &&
           !committed_.plastic[1] && trial_.qp.isZero(0.0) && committed_.qp.isZero(0.0);
  }
  int committed_axial() const { return committed_.axial; }
  const Vec& committed_plastic_displacement() const { return committed_.qp; }
  const Vec& trial_plastic_displacement() const { return trial_.qp; }
  const Vec& committed_force() const { return committed_.force; }
  const Elastic& elastic() const { return elastic_; }
  const beam::InteractionSurface& surface() const { return *surface_; }
  /// Interaction value φ of end h (eq. 3.1) for chord forces f.
  double interaction(const Vec& f, int h) const {
    return surface_->value(f(D::axial), my(f, h), mz(f, h));
  }

 private:
  struct State {
    Vec qe = Vec::Zero();     ///< elastic chord displacements (eq. 3.7)
    Vec qp = Vec::Zero();     ///< plastic chord displacements (eq. 3.2, accumulated)
    Vec force = Vec::Zero();  ///< chord forces at qe
    Mat ke = Mat::Zero();     ///< elastic chord tangent at qe
    std::array<bool, 2> plastic{false, false};
    /// Flow normals N0 of the last piece (constant within a sub-increment, 3.2.2.3), one
    /// column per end; zero for ends that did not flow.
    Eigen::Matrix<double, D::n, 2> flow = Eigen::Matrix<double, D::n, 2>::Zero();
    int axial = 0;   ///< ±1 at full axial plasticity ±Fp (3.2.2.4)
    long steps = 0;  ///< committed steps (for the alternation of suppressed hinges)
    Vec total() const { return qe + qp; }
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.qe, self.qp, self.force, self.ke, self.plastic, self.flow, self.axial, self.steps);
    }
  };

  static double my(const Vec& f, int h) { return D::my[h] < 0 ? 0.0 : f(D::my[h]); }
  static double mz(const Vec& f, int h) { return f(D::mz[h]); }

  /// End h's normal N_h = ∂φ_h/∂f over the chord forces (eq. 3.2).
  Vec normal(const Vec& f, int h) const {
    const Eigen::Vector3d g = surface_->gradient(f(D::axial), my(f, h), mz(f, h));
    Vec n = Vec::Zero();
    n(D::axial) = g(0);
    if (D::my[h] >= 0) n(D::my[h]) = g(1);
    n(D::mz[h]) = g(2);
    return n;
  }

  bool suppressed(const State& s, int h) const {
    return options_.suppression[h] >= 0 && (s.steps % 2) == options_.suppression[h];
  }
  std::vector<int> active(const State& s) const {
    std::vector<int> a;
    for (int h = 0; h < 2; ++h)
      if (s.plastic[h] && !suppressed(s, h)) a.push_back(h);
    return a;
  }

  bool beyond_axial_capacity(const Vec& f) const {
    return std::abs(f(D::axial)) >= surface_->squash_load();
  }

  void evaluate(State& s) const {
    const auto r = elastic_.evaluate(s.qe, true);
    s.force = r.force;
    s.ke = r.tangent;
  }

  /// Normal matrix of the hinges in `hs` at forces f.
  Eigen::Matrix<double, D::n, Eigen::Dynamic> normals(const Vec& f,
                                                      const std::vector<int>& hs) const {
    Eigen::Matrix<double, D::n, Eigen::Dynamic> N(D::n, static_cast<Eigen::Index>(hs.size()));
    for (std::size_t k = 0; k < hs.size(); ++k)
      N.col(static_cast<Eigen::Index>(k)) = normal(f, hs[k]);
    return N;
  }

  /// Result of one piece with constant normals.
  enum class Outcome { ok, beyond_capacity };

  using Normals = Eigen::Matrix<double, D::n, Eigen::Dynamic>;

  /// How far end h starts outside the surface, when noticeably (a hinge that was suppressed
  /// in the last step, 3.2.4.3, or an element just split): φ − 1 above the tolerance, else 0.
  double start_excess(const State& s, int h) const {
    const double e = interaction(s.force, h) - 1.0;
    return e > options_.surface_tolerance ? e : 0.0;
  }

  /// Flow magnitudes b of the hinges `act` for dq from s with the normals N0 at s: eq. 3.12,
  /// b = D⁻¹ N0ᵀ ke δq, plus the first correction of eq. 3.13–3.16 for a hinge that starts
  /// outside the surface, D⁻¹ (φ − 1). Without that term such a hinge, activated again after
  /// its suppressed step, would be judged unloading (b < 0) by an increment too small to bring
  /// it back inside and close outside the surface.
  Eigen::VectorXd flow_magnitudes(const State& s, const Vec& dq, const std::vector<int>& act,
                                  const Normals& N0) const {
    Eigen::VectorXd rhs = N0.transpose() * s.ke * dq;
    for (std::size_t k = 0; k < act.size(); ++k)
      rhs(static_cast<Eigen::Index>(k)) += start_excess(s, act[k]);
    return (N0.transpose() * s.ke * N0).fullPivLu().solve(rhs);
  }

  /// True when the hinges of `candidates` left out of `act` unload: the linearized φ at the
  /// end of dq, with the hinges `act` flowing by b, stays within the tolerance of the surface.
  bool others_unload(const State& s, const Vec& dq, const std::vector<int>& candidates,
                     const std::vector<int>& act, const Normals& N0,
                     const Eigen::VectorXd& b) const {
    Vec dqe = dq;
    if (!act.empty()) dqe -= N0 * b;
    for (int h : candidates)
      if (std::find(act.begin(), act.end(), h) == act.end() &&
          interaction(s.force, h) + normal(s.force, h).dot(s.ke * dqe) >
              1.0 + options_.surface_tolerance)
        return false;
    return true;
  }

  /// The hinges that flow in dq from s, their normals N0 and flow magnitudes b (eq. 3.11–3.12).
  /// The thesis's rule first: a hinge with negative b unloads (turns rigid) and b of the other
  /// is recomputed. When the other's flow would then load the unloaded hinge past the surface,
  /// the rule is inconsistent; the other sets (one hinge, none) are tried, the first with b ≥ 0
  /// and the left-out hinges unloading is taken (the thesis's choice is kept when none is).
  std::vector<int> flowing_hinges(const State& s, const Vec& dq, Normals& N0,
                                  Eigen::VectorXd& b) const {
    const std::vector<int> candidates = active(s);
    std::vector<int> act = candidates;
    while (!act.empty()) {
      N0 = normals(s.force, act);
      b = flow_magnitudes(s, dq, act, N0);
      Eigen::Index worst = 0;
      if (b.minCoeff(&worst) >= 0.0) break;
      act.erase(act.begin() + worst);
    }
    if (act.size() == candidates.size() || others_unload(s, dq, candidates, act, N0, b)) return act;
    const std::vector<std::vector<int>> options =
        candidates.size() == 2 ? std::vector<std::vector<int>>{{candidates[0]}, {candidates[1]}, {}}
                               : std::vector<std::vector<int>>{{}};
    for (const auto& trial : options) {
      if (trial == act) continue;
      Normals Nt = normals(s.force, trial);
      Eigen::VectorXd bt;
      if (!trial.empty()) {
        bt = flow_magnitudes(s, dq, trial, Nt);
        if (bt.minCoeff() < 0.0) continue;
      }
      if (others_unload(s, dq, candidates, trial, Nt, bt)) {
        N0 = Nt;
        b = bt;
        return trial;
      }
    }
    return act;
  }

  /// Apply dq from s with the normals of s (steps 1 of the file comment). On success `t` is
  /// the end state (hinges that unloaded are rigid in it).
  Outcome plastic_piece(const State& s, const Vec& dq, State& t) const {
    t = s;
    Eigen::VectorXd b;
    Normals N0;
    const std::vector<int> act = flowing_hinges(s, dq, N0, b);
    for (int h : active(s))
      if (std::find(act.begin(), act.end(), h) == act.end()) t.plastic[h] = false;
    t.flow.setZero();
    if (act.empty()) {
      t.qe = s.qe + dq;
      evaluate(t);
      return Outcome::ok;
    }
    for (std::size_t k = 0; k < act.size(); ++k)
      t.flow.col(act[k]) = N0.col(static_cast<Eigen::Index>(k));
    auto apply = [&](const Eigen::VectorXd& bb) {
      const Vec dqp = N0 * bb;
      t.qp = s.qp + dqp;
      t.qe = s.qe + dq - dqp;
      evaluate(t);
    };
    apply(b);
    // Correction to the surface (eq. 3.13–3.16); ∂φ_g/∂b_h = −N_g(now)ᵀ ke N_h(start).
    for (int it = 0; it < 60; ++it) {
      if (beyond_axial_capacity(t.force)) return Outcome::beyond_capacity;
      Eigen::VectorXd r(static_cast<Eigen::Index>(act.size()));
      for (std::size_t k = 0; k < act.size(); ++k)
        r(static_cast<Eigen::Index>(k)) = interaction(t.force, act[k]) - 1.0;
      if (!r.allFinite()) return Outcome::beyond_capacity;
      if (r.cwiseAbs().maxCoeff() <= 1e-10) return Outcome::ok;
      const auto N = normals(t.force, act);
      const Eigen::MatrixXd Dm = N.transpose() * t.ke * N0;
      b += Dm.fullPivLu().solve(r);
      apply(b);
    }
    // Next to the axial tip the normals turn fast and the return may not settle: treat it
    // as reaching the axial capacity (3.2.2.4).
    if (std::abs(t.force(D::axial)) > 0.9 * capacity()) return Outcome::beyond_capacity;
    throw SolutionError(
        "quartic_hinge: the stress states did not return to the interaction "
        "surface (eq. 3.16)");
  }

  /// Number of sub-increments (eq. 3.17–3.19) for the change s → t at plastic hinges:
  /// distance of the non-dimensional stress states (M/Mp, F/Fp) and angle of the
  /// non-dimensional normals. (Reconstructed: the OCR leaves the angle's scale unreadable;
  /// one sub-increment per 0.01 of distance and per degree.)
  int sub_increments(const State& s, const State& t) const {
    int n = 1;
    const auto& S = *surface_;
    for (int h = 0; h < 2; ++h) {
      if (!s.plastic[h] || !t.plastic[h]) continue;
      auto nd = [&](const Vec& f) {
        return Eigen::Vector3d(my(f, h) / S.plastic_moment_y(), mz(f, h) / S.plastic_moment_z(),
                               f(D::axial) / S.squash_load());
      };
      auto nn = [&](const Vec& f) {
        const Vec g = normal(f, h);
        Eigen::Vector3d v((D::my[h] < 0 ? 0.0 : g(D::my[h])) * S.plastic_moment_y(),
                          g(D::mz[h]) * S.plastic_moment_z(), g(D::axial) * S.squash_load());
        const double len = v.norm();
        return len > 0 ? Eigen::Vector3d(v / len) : v;
      };
      const double dist = (nd(t.force) - nd(s.force)).norm();
      const double c = std::clamp(nn(t.force).dot(nn(s.force)), -1.0, 1.0);
      const double angle = std::acos(c) * 180.0 / std::numbers::pi;
      n = std::max({n, static_cast<int>(100.0 * dist) + 1, static_cast<int>(angle) + 1});
    }
    return std::min(n, options_.max_sub_increments);
  }

  /// Rigid, unsuppressed hinges outside the surface at t: g = max(φ − 1) over them. A hinge
  /// that starts the piece outside (it was suppressed, 3.2.4.3) counts only when it moves
  /// further out: g = φ(t) − φ(s).
  double overshoot(const State& s, const State& t) const {
    double g = -1.0;
    for (int h = 0; h < 2; ++h)
      if (!s.plastic[h] && !suppressed(s, h))
        g = std::max(g, interaction(t.force, h) - std::max(1.0, interaction(s.force, h)));
    return g;
  }

  /// How far the piece s → t went past an event: a rigid hinge outside the surface
  /// (3.2.2.2) or the axial capacity passed (3.2.2.4); ≤ 0 when no event.
  double violation(const State& s, const State& t, Outcome o) const {
    if (o == Outcome::beyond_capacity) return 1.0;
    const double g = std::max(overshoot(s, t), std::abs(t.force(D::axial)) / capacity() - 1.0);
    return std::isfinite(g) ? g : 1.0;
  }

  /// Scale the piece dq from s back to the event (3.2.2.2): find r ∈ (0, 1] with the
  /// violation g(r) ∈ [0, tol], by safeguarded inverse quadratic interpolation on the
  /// bracket [lo, hi] (g(0) < 0 < g(1)); bisection when a guess would not shrink it enough.
  /// Returns r and the state there (the lower end if the bracket collapses first);
  /// `capacity_reached` tells whether the bracket's upper end passed the axial capacity.
  double scale_back(const State& s, const Vec& dq, State& at, bool& capacity_reached) const {
    capacity_reached = false;
    const double tol = options_.surface_tolerance;
    double lo = 0.0, glo = violation(s, s, Outcome::ok), hi = 1.0, ghi = 1.0;
    if (!(glo < 0.0)) glo = -tol;
    State lo_state = s;
    double prev = 0.0, gprev = 0.0;
    bool have_prev = false;
    for (int it = 0; it < 200; ++it) {
      double r;
      if (have_prev && gprev != glo && gprev != ghi && glo != ghi)
        r = lo * ghi * gprev / ((glo - ghi) * (glo - gprev)) +
            hi * glo * gprev / ((ghi - glo) * (ghi - gprev)) +
            prev * glo * ghi / ((gprev - glo) * (gprev - ghi));
      else
        r = lo - glo * (hi - lo) / (ghi - glo);
      if (!(r > lo + 0.02 * (hi - lo) && r < hi - 0.02 * (hi - lo))) r = 0.5 * (lo + hi);
      State t;
      const Outcome o = plastic_piece(s, r * dq, t);
      const double gr = violation(s, t, o);
      if (gr >= 0.0 && gr <= tol && o == Outcome::ok) {
        at = t;
        return r;
      }
      prev = r;
      gprev = gr;
      have_prev = true;
      if (gr > 0.0) {
        hi = r;
        ghi = gr;
        capacity_reached = o == Outcome::beyond_capacity;
      } else {
        lo = r;
        glo = gr;
        lo_state = t;
      }
      if (hi - lo <= 1e-13) break;
    }
    at = lo_state;
    return lo;
  }

  /// Boundary-normal cone at the axial tip (eq. 3.20–3.24): the axial plastic displacement
  /// hinge h needs for rotations (a about z, b about y) without a change of stress state.
  /// Near the tip the surface is the cone √((Mz/f1')² + (My/f2')²) = Fp − |F| (circular ψ).
  double tip_axial_need(const Vec& dq, int h) const {
    const double F = surface_->squash_load() * (1.0 - 1e-9);
    const double c1 = std::abs(surface_->f1_derivative(F));
    const double c2 = std::abs(surface_->f2_derivative(F));
    const double a = dq(D::mz[h]), b = D::my[h] < 0 ? 0.0 : dq(D::my[h]);
    return std::hypot(c1 * a, c2 * b);
  }

  /// Full axial plasticity: true when dq keeps the stress state (it all becomes plastic).
  bool tip_holds(State& s, const Vec& dq) const {
    const double need = tip_axial_need(dq, 0) + tip_axial_need(dq, 1);
    if (s.axial * dq(D::axial) < need) return false;
    Vec dqp = dq;
    if (D::twist >= 0) dqp(D::twist) = 0.0;  // torsion stays elastic (eq. 3.31)
    s.qp += dqp;
    s.qe += dq - dqp;
    evaluate(s);
    return true;
  }

  /// Elastic unloading from the tip: true (and s updated) when the elastic trial lies
  /// inside the surface at both ends.
  bool unloads_from_tip(State& s, const Vec& dq) const {
    State t = s;
    t.qe = s.qe + dq;
    evaluate(t);
    if (beyond_axial_capacity(t.force)) return false;
    for (int h = 0; h < 2; ++h)
      if (!(interaction(t.force, h) <= 1.0)) return false;
    t.plastic = {false, false};
    t.axial = 0;
    t.flow.setZero();
    s = t;
    return true;
  }

  /// Partial unloading from the tip (3.2.2.4): move the stress state onto the surface next
  /// to the tip, the moments in the direction of the coming rotations, at the same total q.
  void leave_tip(State& s, const Vec& dq) const {
    const auto& S = *surface_;
    const double F = s.axial * S.squash_load() * (1.0 - 1e-3);
    const double c1 = std::abs(S.f1_derivative(F)), c2 = std::abs(S.f2_derivative(F));
    Vec target = s.force;
    target(D::axial) = F;
    for (int h = 0; h < 2; ++h) {
      const double a = dq(D::mz[h]), b = D::my[h] < 0 ? 0.0 : dq(D::my[h]);
      double Mz = a * c1 * c1, My = b * c2 * c2;
      const double phi = S.value(F, My, Mz);
      if (phi > 0.0 && std::isfinite(phi)) {
        Mz /= phi;
        My /= phi;
        s.plastic[h] = true;
      } else {
        Mz = My = 0.0;
        s.plastic[h] = false;
      }
      target(D::mz[h]) = Mz;
      if (D::my[h] >= 0) target(D::my[h]) = My;
    }
    // Elastic chord displacements for the target forces (Newton on the elastic law).
    const Vec q = s.total();
    for (int it = 0; it < 50; ++it) {
      const Vec r = target - s.force;
      if (r.norm() <= 1e-12 * target.norm()) break;
      s.qe += s.ke.fullPivLu().solve(r);
      evaluate(s);
    }
    s.qp = q - s.qe;
    s.axial = 0;
  }

  /// Apply the whole increment dq to s (the file comment's steps 1–4).
  void advance(State& s, Vec rest) const {
    const double tol = options_.surface_tolerance;
    // What is left of the increment after an event at r ≈ 1 can be rounding noise; its flow
    // direction (the sign of b) is noise too and would close hinges at random: it is applied
    // elastically.
    const double noise = 1e-12 * rest.cwiseAbs().maxCoeff();
    // A plastic hinge found inside the surface (an element just created by subdivision
    // takes the parent's hinge states with its own, slightly different, forces) is rigid
    // until it reaches the surface again; otherwise the return would jump onto it.
    for (int h = 0; h < 2; ++h)
      if (s.plastic[h] && s.axial == 0 && interaction(s.force, h) < 1.0 - 10 * tol)
        s.plastic[h] = false;
    for (int event = 0; event < 50; ++event) {
      if (rest.cwiseAbs().maxCoeff() <= noise) {
        if (rest.cwiseAbs().maxCoeff() > 0.0) {
          s.qe += rest;
          evaluate(s);
        }
        return;
      }
      if (s.axial != 0) {
        if (tip_holds(s, rest)) return;
        if (unloads_from_tip(s, rest)) return;
        leave_tip(s, rest);
      }
      State t;
      Outcome o = plastic_piece(s, rest, t);
      const int n = o == Outcome::ok ? sub_increments(s, t) : 1;
      const Vec piece = rest / n;
      bool event_found = false;
      for (int k = 0; k < n && !event_found; ++k) {
        if (n > 1) o = plastic_piece(s, piece, t);
        if (violation(s, t, o) <= tol) {
          s = t;
          rest -= piece;
          continue;
        }
        State at;
        bool capacity_reached = false;
        const double r = scale_back(s, piece, at, capacity_reached);
        rest -= r * piece;
        for (int h = 0; h < 2; ++h)
          if (!s.plastic[h] && !suppressed(s, h) && interaction(at.force, h) >= 1.0 - tol)
            at.plastic[h] = true;
        if (std::abs(at.force(D::axial)) >= capacity() * (1.0 - 10 * tol) ||
            (capacity_reached && std::abs(at.force(D::axial)) > 0.9 * capacity())) {
          at.axial = at.force(D::axial) > 0 ? 1 : -1;
          at.plastic = {true, true};
        }
        s = at;
        event_found = true;
      }
      if (!event_found) return;
    }
    throw SolutionError("quartic_hinge: too many hinge events in one increment");
  }

  double capacity() const { return surface_->squash_load(); }

  /// Eq. 3.25–3.31 at the trial state.
  Mat chord_tangent(const State& s) const {
    if (s.axial != 0) {
      Mat k = Mat::Zero();
      if (D::twist >= 0) k(D::twist, D::twist) = s.ke(D::twist, D::twist);
      return k;
    }
    const std::vector<int> act = active(s);
    if (act.empty()) return s.ke;
    // Eq. 3.30 with the flow normals N0 of the last piece on the right (the consistent
    // tangent of the return: ∂φ/∂b = −Nᵀ ke N0); N0 = N gives the thesis's symmetric form.
    const auto N = normals(s.force, act);
    Eigen::Matrix<double, D::n, Eigen::Dynamic> N0(D::n, static_cast<Eigen::Index>(act.size()));
    for (std::size_t k = 0; k < act.size(); ++k) {  // a hinge formed at this trial: N0 = N
      const auto i = static_cast<Eigen::Index>(k);
      N0.col(i) = s.flow.col(act[k]).squaredNorm() > 0.0 ? Vec(s.flow.col(act[k])) : Vec(N.col(i));
    }
    const Eigen::MatrixXd Dm = N.transpose() * s.ke * N0;
    const Eigen::Matrix<double, D::n, Eigen::Dynamic> kN0 = s.ke * N0;
    const Eigen::MatrixXd NTk = N.transpose() * s.ke;
    return s.ke - kN0 * Dm.fullPivLu().solve(NTk);
  }

  std::string describe_hinge(const State& s, int h) const {
    char buf[160];
    std::snprintf(buf, sizeof buf, " (phi = %.6f, F = %.6g, M = %.6g)", interaction(s.force, h),
                  s.force(D::axial),
                  D::my[h] < 0 ? mz(s.force, h) : std::hypot(my(s.force, h), mz(s.force, h)));
    return buf;
  }

  Elastic elastic_;
  std::shared_ptr<const beam::InteractionSurface> surface_;
  HingeOptions options_;
  State committed_;
  State trial_;
  std::vector<std::string> events_;
};

}  // namespace chord::quartic_hinge
