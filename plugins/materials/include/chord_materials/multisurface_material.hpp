#pragma once
/// \file multisurface_material.hpp
/// The Petersson-Popov multisurface model of mild steel, uniaxial (thesis 4.2.2,
/// eq. 4.3-4.12, fig. 4.6-4.9). The reconstruction of the OCR-garbled equations and every
/// choice made here are written out in docs/derivations/multisurface.md; the comments below
/// cite the equations as reconstructed there.
///
/// Loading surfaces: each surface is an interval [alpha - kappa, alpha + kappa] of stress,
/// labelled by the plastic strain increment e >= 0 that, from the current state, brings the
/// stress to it (eq. 4.3); e = 0 is the yield surface. The radii follow the virgin curve
/// kappa_a(e) and the cyclic curve kappa_b(e), blended by a weighting function w of the
/// accumulated plastic strain (eq. 4.6-4.7):
///   kappa(e) = kappa_a(e) + w(acc) (kappa_b(e) - kappa_a(e)).
/// After a plastic strain increment de in the direction s' (eq. 4.4-4.5)
///   alpha(e) = alpha0(e + de) + s' (kappa0(e + de) - kappa(e)),
/// i.e. the leading edges (in the direction of loading) move along by de and keep their
/// positions, alpha(e) + s' kappa(e) = alpha0(e + de) + s' kappa0(e + de), while the
/// trailing edges follow at the new radii. The post-yield curve of an increment is the
/// leading edge of the start of the increment (eq. 4.8): sigma_p(e) = alpha0(e) +/- kappa0(e).
///
/// chord keeps the continuum of surfaces (every e >= 0) exactly: the leading edge is
///   F(e) = a0 + a1 e + sum_k [ca_k kappa_a(e + Q_k) + cb_k kappa_b(e + Q_k)],
/// one term per plastic reversal (and one for the virgin state); eq. 4.4 shifts every Q_k by
/// de and a reversal adds the term -2 s kappa0(e). Terms whose shift passed the start of
/// the straight lines of both curves are linear in e and fold into a0 + a1 e.

#include <chord_beam/section_shape.hpp>
#include <algorithm>
#include <chord/errors.hpp>
#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/trial_committed.hpp>
#include <chord/value.hpp>
#include <chord_materials/cyclic_loop_tips.hpp>
#include <chord_materials/elastic_material.hpp>
#include <chord_materials/piecewise_cubic_curve.hpp>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace chord::materials {

/// The three basic curves of the model (fig. 4.7-4.8), shared by all copies.
struct MultisurfaceCurves {
  PiecewiseCubicCurve virgin;     ///< kappa_a: stress against plastic strain, virgin state
  PiecewiseCubicCurve cyclic;     ///< kappa_b: stress against plastic strain, cyclic state
  PiecewiseCubicCurve weighting;  ///< w: 0 (virgin) .. 1 (cyclic) against accumulated ep
};

/// c_a kappa_a(e + shift) + c_b kappa_b(e + shift)
struct MultisurfaceTerm {
  double shift;
  double ca;
  double cb;
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.shift, self.ca, self.cb);
  }
};
/// The state of a MultisurfaceMaterial.
struct MultisurfaceState {
  double strain = 0.0;
  double stress = 0.0;
  int direction = 1;  ///< s: sign of the last plastic flow (leading edge side)
  double a0 = 0.0;    ///< linear part of the leading edge F(e) = a0 + a1 e + terms
  double a1 = 0.0;
  std::vector<MultisurfaceTerm> terms;
  double accumulated = 0.0;  ///< accumulated plastic strain (eq. 4.7)
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.strain, self.stress, self.direction, self.a0, self.a1, self.terms, self.accumulated);
  }
};

class MultisurfaceMaterial final : public UniaxialMaterial, public YieldingMaterial {
  using Term = MultisurfaceTerm;
  using State = MultisurfaceState;

 public:
  /// fit_tolerance: accuracy of the cubic fit of eq. 4.11 as a fraction of the initial
  /// yield stress kappa_a(0) (intervals are halved until the fit meets it).
  MultisurfaceMaterial(double E, double G, std::shared_ptr<const MultisurfaceCurves> curves,
                       double fit_tolerance)
      : E_(E), G_(G), curves_(std::move(curves)), fit_tolerance_(fit_tolerance) {
    fold_shift_ = std::max(curves_->virgin.line_start(), curves_->cyclic.line_start());
    fit_abs_tolerance_ = fit_tolerance_ * std::abs(curves_->virgin.value(0.0));
    // Virgin state: all surfaces centred at zero, radii kappa(e) at w(0) (eq. 4.6).
    const double w0 = weight(0.0);
    state_.committed.terms.push_back({0.0, 1.0 - w0, w0});
    state_.trial = state_.committed;
  }

  MaterialResponse trial(double strain_increment) override;
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<MultisurfaceMaterial>(E_, G_, curves_, fit_tolerance_);
  }
  /// Initial yield stress: the virgin curve at zero plastic strain, kappa_a(0).
  double yield_stress() const override { return std::abs(curves_->virgin.value(0.0)); }

  double committed_strain() const { return state_.committed.strain; }
  double committed_stress() const { return state_.committed.stress; }
  /// Accumulated plastic strain (the argument of the weighting function, eq. 4.7).
  double accumulated_plastic_strain() const { return state_.committed.accumulated; }
  /// Current weight w between the virgin (0) and cyclic (1) curves.
  double committed_weight() const { return weight(state_.committed.accumulated); }
  /// Edges of the committed yield surface (e = 0): alpha0(0) +/- kappa0(0).
  double yield_edge(int direction) const { return edge(state_.committed, direction, 0.0); }
  /// Number of non-linear memory terms held (grows with plastic reversals, shrinks as
  /// their shifts pass the straight parts of the curves).
  std::size_t memory_terms() const { return state_.committed.terms.size(); }
  const MultisurfaceCurves& curves() const { return *curves_; }

 private:
  double weight(double accumulated) const {
    return std::clamp(curves_->weighting.value(accumulated), 0.0, 1.0);
  }
  /// kappa(e) of eq. 4.6 at weight w, and its slope.
  double radius(double e, double w) const {
    const double a = curves_->virgin.value(e);
    return a + w * (curves_->cyclic.value(e) - a);
  }
  double radius_slope(double e, double w) const {
    const double a = curves_->virgin.slope(e);
    return a + w * (curves_->cyclic.slope(e) - a);
  }
  double lead(const State& st, double e) const {
    double f = st.a0 + st.a1 * e;
    for (const Term& t : st.terms)
      f += t.ca * curves_->virgin.value(e + t.shift) + t.cb * curves_->cyclic.value(e + t.shift);
    return f;
  }
  double lead_slope(const State& st, double e) const {
    double f = st.a1;
    for (const Term& t : st.terms)
      f += t.ca * curves_->virgin.slope(e + t.shift) + t.cb * curves_->cyclic.slope(e + t.shift);
    return f;
  }
  /// Edge of surface e on side `direction` (+1 upper, -1 lower): the leading edge itself,
  /// or the trailing edge F(e) - 2 s kappa(e) at the committed weight.
  double edge(const State& st, int direction, double e) const {
    const double f = lead(st, e);
    return direction == st.direction ? f
                                     : f - 2.0 * st.direction * radius(e, weight(st.accumulated));
  }
  double edge_slope(const State& st, int direction, double e) const {
    const double f = lead_slope(st, e);
    return direction == st.direction
               ? f
               : f - 2.0 * st.direction * radius_slope(e, weight(st.accumulated));
  }

  /// Apply a plastic strain increment de >= 0 in `direction` to `st` (eq. 4.4, 4.7).
  void advance(State& st, int direction, double de) const {
    if (direction != st.direction) {  // the trailing edge becomes the leading one
      const double w = weight(st.accumulated);
      st.terms.push_back({0.0, -2.0 * st.direction * (1.0 - w), -2.0 * st.direction * w});
      st.direction = direction;
    }
    st.a0 += st.a1 * de;
    std::vector<Term> kept;
    kept.reserve(st.terms.size());
    for (Term t : st.terms) {
      t.shift += de;
      if (t.shift >= fold_shift_) {  // both curves straight from here on: fold into a0 + a1 e
        st.a0 += t.ca * curves_->virgin.value(t.shift) + t.cb * curves_->cyclic.value(t.shift);
        st.a1 += t.ca * curves_->virgin.line_slope() + t.cb * curves_->cyclic.line_slope();
      } else if (t.ca != 0.0 || t.cb != 0.0) {
        kept.push_back(t);
      }
    }
    st.terms = std::move(kept);
    st.accumulated += de;
  }

  /// Where the post-yield curve of `st` on side `direction` may change its cubic: the
  /// joints of the curves seen through every term's shift (and, for a reversal, through
  /// the trailing-edge radius itself), sorted, > 0.
  std::vector<double> breakpoints(const State& st, int direction) const {
    std::vector<double> b;
    auto add = [&b](const PiecewiseCubicCurve& curve, double shift) {
      for (double x : curve.joints())
        if (x - shift > 0.0) b.push_back(x - shift);
    };
    for (const Term& t : st.terms) {
      if (t.ca != 0.0) add(curves_->virgin, t.shift);
      if (t.cb != 0.0) add(curves_->cyclic, t.shift);
    }
    if (direction != st.direction) {
      const double w = weight(st.accumulated);
      if (w != 1.0) add(curves_->virgin, 0.0);
      if (w != 0.0) add(curves_->cyclic, 0.0);
    }
    std::sort(b.begin(), b.end());
    b.erase(std::unique(b.begin(), b.end()), b.end());
    return b;
  }

  double E_;
  double G_;
  std::shared_ptr<const MultisurfaceCurves> curves_;
  double fit_tolerance_;
  double fit_abs_tolerance_ = 0.0;
  double fold_shift_ = 0.0;
  TrialCommitted<State> state_;
};

// ---------------------------------------------------------------------------------------
// Parameters

/// Defaults, shaped after thesis fig. 4.10.a-c (section 4.3.1; E = 210e3 N/mm^2, both
/// curves ending in a straight line of slope 0.01 E). The figures' point data are not
/// legible in the available copy of the thesis: these values are chosen to have the shapes
/// and magnitudes the figures and the prose show (virgin yield plateau then hardening; a
/// cyclic curve below it at small and above it at large plastic strains; a weighting that
/// rises from 0 to 1 within a few per cent of accumulated plastic strain). In N/mm^2.
std::vector<CurvePoint> default_virgin_curve();
std::vector<CurvePoint> default_cyclic_curve();
std::vector<CurvePoint> default_weighting_curve();

/// Render points as YAML for descriptions.
std::string render_points(const std::vector<CurvePoint>& points);

ParamSchema multisurface_material_schema();

namespace detail {

/// Points of `key` as written: a list of [x, y] or [x, y, slope].
std::vector<CurvePoint> read_curve_points(const ParamSet& params, const std::string& key);

PiecewiseCubicCurve make_curve(const ParamSet& params, const std::string& key,
                               std::vector<CurvePoint> points);

/// The points of a stress-strain curve (virgin or cyclic) against plastic strain, checked.
std::vector<CurvePoint> stress_points(const ParamSet& params, const std::string& key,
                                      std::vector<CurvePoint> points, bool total, double E);

/// A stress-strain curve (virgin or cyclic) against plastic strain, from the points given.
PiecewiseCubicCurve stress_curve(const ParamSet& params, const std::string& key,
                                 std::vector<CurvePoint> points, bool total, double E);

}  // namespace detail

std::unique_ptr<UniaxialMaterial> make_multisurface_material(const ParamSet& params);

}  // namespace chord::materials
