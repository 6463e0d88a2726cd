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

#include <algorithm>
#include <chord/errors.hpp>
#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/value.hpp>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cyclic_loop_tips.hpp"
#include "elastic_material.hpp"
#include "piecewise_cubic_curve.hpp"

namespace chord::materials {

/// The three basic curves of the model (fig. 4.7-4.8), shared by all copies.
struct MultisurfaceCurves {
  PiecewiseCubicCurve virgin;     ///< kappa_a: stress against plastic strain, virgin state
  PiecewiseCubicCurve cyclic;     ///< kappa_b: stress against plastic strain, cyclic state
  PiecewiseCubicCurve weighting;  ///< w: 0 (virgin) .. 1 (cyclic) against accumulated ep
};

class MultisurfaceMaterial final : public UniaxialMaterial {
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
    committed_.terms.push_back({0.0, 1.0 - w0, w0});
    trial_ = committed_;
  }

  MaterialResponse trial(double strain_increment) override;
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  double young_modulus() const override { return E_; }
  double shear_modulus() const override { return G_; }
  std::unique_ptr<UniaxialMaterial> fresh_copy() const override {
    return std::make_unique<MultisurfaceMaterial>(E_, G_, curves_, fit_tolerance_);
  }
  /// Initial yield stress: the virgin curve at zero plastic strain, kappa_a(0).
  double yield_stress() const override { return std::abs(curves_->virgin.value(0.0)); }

  double committed_strain() const { return committed_.strain; }
  double committed_stress() const { return committed_.stress; }
  /// Accumulated plastic strain (the argument of the weighting function, eq. 4.7).
  double accumulated_plastic_strain() const { return committed_.accumulated; }
  /// Current weight w between the virgin (0) and cyclic (1) curves.
  double committed_weight() const { return weight(committed_.accumulated); }
  /// Edges of the committed yield surface (e = 0): alpha0(0) +/- kappa0(0).
  double yield_edge(int direction) const { return edge(committed_, direction, 0.0); }
  /// Number of non-linear memory terms held (grows with plastic reversals, shrinks as
  /// their shifts pass the straight parts of the curves).
  std::size_t memory_terms() const { return committed_.terms.size(); }
  const MultisurfaceCurves& curves() const { return *curves_; }

 private:
  /// c_a kappa_a(e + shift) + c_b kappa_b(e + shift)
  struct Term {
    double shift;
    double ca;
    double cb;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.shift, self.ca, self.cb);
    }
  };
  struct State {
    double strain = 0.0;
    double stress = 0.0;
    int direction = 1;  ///< s: sign of the last plastic flow (leading edge side)
    double a0 = 0.0;    ///< linear part of the leading edge F(e) = a0 + a1 e + terms
    double a1 = 0.0;
    std::vector<Term> terms;
    double accumulated = 0.0;  ///< accumulated plastic strain (eq. 4.7)
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.strain, self.stress, self.direction, self.a0, self.a1, self.terms, self.accumulated);
    }
  };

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
  State committed_;
  State trial_;
};

inline MaterialResponse MultisurfaceMaterial::trial(double strain_increment) {
  const State& c = committed_;
  trial_ = c;
  trial_.strain = c.strain + strain_increment;
  const double predictor = c.stress + E_ * strain_increment;
  const double upper0 = edge(c, 1, 0.0);
  const double lower0 = edge(c, -1, 0.0);
  if (predictor > lower0 && predictor < upper0) {  // eq. 4.9: inside the yield surface
    trial_.stress = predictor;
    return {predictor, E_};
  }
  // Plastic: the part of the increment that reaches the yield surface is elastic, the rest
  // follows the post-yield curve sigma_p(e) of eq. 4.8. Work in the signed frame of the
  // loading direction: y = dir·stress, d = dir·(strain beyond the yield point) >= 0, with
  // d(e) = e + (y_p(e) - y_p(0))/E (eq. 4.10-4.11.a) and slope dy/dd = E H/(E + H),
  // H = dy_p/de (eq. 4.11.c, 4.12).
  const int dir = predictor >= upper0 ? 1 : -1;
  const double edge0 = dir > 0 ? upper0 : lower0;
  const double target = dir * (predictor - edge0) / E_;
  const double y0 = dir * edge0;
  auto y_at = [&](double e) { return dir * edge(c, dir, e); };
  auto h_at = [&](double e) { return dir * edge_slope(c, dir, e); };
  auto tangent_of = [&](double H) {
    if (!(E_ + H > 0.0))
      throw SolutionError(
          "multisurface material: the post-yield curve turns back (plastic modulus " +
          std::to_string(H) +
          " <= -E): the loading surfaces are no longer nested; see "
          "docs/derivations/multisurface.md, 'Nesting'");
    return E_ * H / (E_ + H);
  };
  if (target <= 0.0) {  // exactly on the yield surface: stress unchanged, plastic tangent
    trial_.stress = edge0;
    return {edge0, tangent_of(h_at(0.0))};
  }

  struct Node {
    double e, d, y, t;  // plastic strain, strain beyond yield, signed stress, dy/dd
  };
  auto node_at = [&](double e) {
    const double y = y_at(e);
    return Node{e, e + (y - y0) / E_, y, tangent_of(h_at(e))};
  };
  // Cubic Hermite fit of y against d on [a, b] (eq. 4.11.b-c), evaluated at d.
  auto hermite = [](const Node& a, const Node& b, double d) {
    const double h = b.d - a.d;
    const double s = (d - a.d) / h;
    const double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * a.y + (s3 - 2 * s2 + s) * h * a.t + (-2 * s3 + 3 * s2) * b.y +
           (s3 - s2) * h * b.t;
  };

  const std::vector<double> joints = breakpoints(c, dir);
  Node a = node_at(0.0);
  double y = 0.0;
  bool found = false;
  for (double bp : joints) {
    Node b = node_at(bp);
    if (!(b.d > a.d)) throw SolutionError("multisurface material: the post-yield curve snaps back");
    if (target > b.d) {
      a = b;
      continue;
    }
    // Target inside this interval of the post-yield curve (fig. 4.9, Int.(i)): halve it
    // towards the target until the fit is within tolerance at the midpoint.
    for (int depth = 0; depth < 60; ++depth) {
      const Node m = node_at(0.5 * (a.e + b.e));
      if (!(m.d > a.d && m.d < b.d)) {
        if (b.e - a.e <= 1e-14 * std::max(1.0, b.e)) break;
        throw SolutionError("multisurface material: the post-yield curve snaps back");
      }
      const bool good = std::abs(hermite(a, b, m.d) - m.y) <= fit_abs_tolerance_;
      if (target <= m.d)
        b = m;
      else
        a = m;
      if (good) break;
    }
    y = hermite(a, b, target);
    found = true;
    break;
  }
  if (!found) {  // beyond the last joint every curve is straight: the fit is exact
    y = a.y + a.t * (target - a.d);
  }
  // Plastic strain increment from the fitted stress (eq. 4.10: de = d - dy/E); the
  // surfaces move by it (eq. 4.4) and, last, translate by the fit residual so that the
  // stress lies on the new yield surface exactly (consistency; the residual is within
  // the fit tolerance).
  const double de = std::max(0.0, target - (y - y0) / E_);
  const double tangent = tangent_of(h_at(de));  // eq. 4.12 at the end of the increment
  advance(trial_, dir, de);
  trial_.a0 += dir * y - lead(trial_, 0.0);
  trial_.stress = lead(trial_, 0.0);
  return {trial_.stress, tangent};
}

// ---------------------------------------------------------------------------------------
// Parameters

/// Defaults, shaped after thesis fig. 4.10.a-c (section 4.3.1; E = 210e3 N/mm^2, both
/// curves ending in a straight line of slope 0.01 E). The figures' point data are not
/// legible in the available copy of the thesis: these values are chosen to have the shapes
/// and magnitudes the figures and the prose show (virgin yield plateau then hardening; a
/// cyclic curve below it at small and above it at large plastic strains; a weighting that
/// rises from 0 to 1 within a few per cent of accumulated plastic strain). In N/mm^2.
inline std::vector<CurvePoint> default_virgin_curve() {
  return {{0.0, 450.0, {}},   {0.005, 452.0, {}}, {0.015, 490.0, {}}, {0.025, 530.0, {}},
          {0.035, 560.0, {}}, {0.045, 581.0, {}}, {0.06, 612.5, {}}};
}
inline std::vector<CurvePoint> default_cyclic_curve() {
  return {{0.0, 300.0, {}},  {0.001, 380.0, {}}, {0.003, 440.0, {}}, {0.008, 485.0, {}},
          {0.02, 525.0, {}}, {0.045, 581.0, {}}, {0.06, 612.5, {}}};
}
inline std::vector<CurvePoint> default_weighting_curve() {
  return {{0.0, 0.0, {}},   {0.002, 0.3, {}}, {0.005, 0.6, {}}, {0.01, 0.85, {}},
          {0.02, 0.97, {}}, {0.03, 1.0, {}},  {0.06, 1.0, {}}};
}

/// Render points as YAML for descriptions.
inline std::string render_points(const std::vector<CurvePoint>& points) {
  std::string s = "[";
  for (std::size_t k = 0; k < points.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%g, %g]", k ? ", " : "", points[k].x, points[k].y);
    s += buf;
  }
  return s + "]";
}

inline ParamSchema multisurface_material_schema() {
  ParamSchema schema;
  schema.required("E", ParamType::real, "Young's modulus").positive();
  schema.optional_no_default(
      "virgin", ParamType::any,
      "virgin (monotonic) stress-strain curve kappa_a as points [[strain, stress], ...] (or "
      "[strain, stress, slope] to fix dstress/dstrain there); the first point is the yield "
      "point, the last two fix the straight line beyond (thesis: 7 points, five cubics and a "
      "line, eq. 4.6 and fig. 4.8); strain as set by curve_strain; stress non-decreasing; "
      "default (N/mm^2, plastic strain, after fig. 4.10.a): " +
          render_points(default_virgin_curve()));
  schema.optional_no_default(
      "cyclic", ParamType::any,
      "cyclic stress-strain curve: with cyclic_curve: loop_tips the stress at the tips of "
      "stabilised constant-amplitude loops against the (plastic or total, see curve_strain) "
      "strain amplitude (thesis 4.1), else the surface radii kappa_b of eq. 4.6; points as for "
      "virgin; end it on the same straight line as virgin (the bounding surface), else a mean "
      "stress remains; default (N/mm^2, plastic strain, after fig. 4.10.b): " +
          render_points(default_cyclic_curve()));
  schema.optional_no_default(
      "weighting", ParamType::any,
      "weighting function w of the accumulated plastic strain, points [[accumulated plastic "
      "strain, w], ...] from [0, w0], 0 <= w <= 1: the surface radii are kappa_a + w "
      "(kappa_b - kappa_a) (eq. 4.6), so w = 0 is virgin, 1 cyclic (use [[0, 1], [1, 1]] for "
      "the cyclic curve from the start, [[0, 0], [1, 0]] for the virgin curve always); let it "
      "rise within about 1% when virgin has a long yield plateau (nesting, see "
      "docs/derivations/multisurface.md); default (after fig. 4.10.c): " +
          render_points(default_weighting_curve()));
  schema
      .optional("cyclic_curve", ParamType::string, "loop_tips",
                "meaning of the cyclic points: loop_tips (the curve through the tips of "
                "stabilised loops; the surface radii kappa_b are solved so that the tips lie on "
                "it at the given points, within about 1 % between them) or radii (kappa_b of "
                "eq. 4.6 as given: the stabilised tips then lie 0-4 % above it; see "
                "docs/derivations/multisurface.md)")
      .allowed({"loop_tips", "radii"});
  schema
      .optional("curve_strain", ParamType::string, "plastic",
                "strain of the virgin and cyclic points: plastic (as the thesis, kappa against "
                "plastic strain, first point at 0) or total (strain = plastic + stress/E, "
                "first point at the yield strain)")
      .allowed({"plastic", "total"});
  schema
      .optional("fit_tolerance", ParamType::real, "1e-8",
                "accuracy of the cubic fit of stress against strain increment (eq. 4.11) as a "
                "fraction of the initial yield stress: each interval of the post-yield curve is "
                "halved until the fit is within it (a large value, e.g. 1, keeps the thesis's "
                "single cubic per interval)")
      .positive();
  return add_shear_modulus_params(schema);
}

namespace detail {

/// Points of `key` as written: a list of [x, y] or [x, y, slope].
inline std::vector<CurvePoint> read_curve_points(const ParamSet& params, const std::string& key) {
  const Value& v = params.value(key);
  const std::string form = "must be a list of points [x, y] or [x, y, slope]";
  if (!v.is_sequence()) params.fail(key, form + ", found " + v.render());
  std::vector<CurvePoint> points;
  for (const Value& item : v.items()) {
    if (!item.is_sequence() || item.items().size() < 2 || item.items().size() > 3)
      throw InputError(item.mark(), params.entity(),
                       "'" + key + "' " + form + ", found " + item.render());
    CurvePoint p;
    p.x = item.items()[0].as_real(params.entity());
    p.y = item.items()[1].as_real(params.entity());
    if (item.items().size() == 3) p.slope = item.items()[2].as_real(params.entity());
    points.push_back(p);
  }
  return points;
}

inline PiecewiseCubicCurve make_curve(const ParamSet& params, const std::string& key,
                                      std::vector<CurvePoint> points) {
  try {
    return PiecewiseCubicCurve(points);
  } catch (const std::invalid_argument& e) {
    params.fail(key, e.what());
  }
}

/// The points of a stress-strain curve (virgin or cyclic) against plastic strain, checked.
inline std::vector<CurvePoint> stress_points(const ParamSet& params, const std::string& key,
                                             std::vector<CurvePoint> points, bool total, double E) {
  if (points.empty()) params.fail(key, "needs at least 2 points");
  if (total) {  // ep = e - s/E; slopes: H = E Et/(E - Et)
    const double ey = points[0].y / E;
    if (std::abs(points[0].x - ey) > 1e-3 * std::abs(ey))
      params.fail(key,
                  "with curve_strain: total the first point is the yield point: its "
                  "strain must be stress/E = " +
                      std::to_string(ey));
    for (CurvePoint& p : points) {
      p.x -= p.y / E;
      if (p.slope) {
        if (!(*p.slope < E)) params.fail(key, "a slope must be below E");
        p.slope = E * *p.slope / (E - *p.slope);
      }
    }
    points[0].x = 0.0;
  }
  if (points[0].x != 0.0)
    params.fail(key, "the first point is the yield point: its plastic strain must be 0");
  if (!(points[0].y > 0.0)) params.fail(key, "the yield stress (first point) must be > 0");
  if (!make_curve(params, key, points).non_decreasing())
    params.fail(key, "the fitted curve must not decrease (check the points and slopes)");
  return points;
}

/// A stress-strain curve (virgin or cyclic) against plastic strain, from the points given.
inline PiecewiseCubicCurve stress_curve(const ParamSet& params, const std::string& key,
                                        std::vector<CurvePoint> points, bool total, double E) {
  return make_curve(params, key, stress_points(params, key, std::move(points), total, E));
}

}  // namespace detail

inline std::unique_ptr<UniaxialMaterial> make_multisurface_material(const ParamSet& params) {
  const double E = params.real("E");
  const double G = shear_modulus_from_params(params, E);
  const bool total = params.string("curve_strain") == "total";
  const bool defaults = !params.has("virgin") || !params.has("cyclic");
  if (defaults && !(E >= 1.5e5 && E <= 2.5e5))
    params.fail(params.has("virgin") ? "cyclic" : "virgin",
                "the default curves are in N/mm^2 (mild steel, E about 210000): give virgin "
                "and cyclic in the units of E");
  auto curves = std::make_shared<MultisurfaceCurves>();
  curves->virgin = detail::stress_curve(
      params, "virgin",
      params.has("virgin") ? detail::read_curve_points(params, "virgin") : default_virgin_curve(),
      total && params.has("virgin"), E);
  const std::vector<CurvePoint> cyclic = detail::stress_points(
      params, "cyclic",
      params.has("cyclic") ? detail::read_curve_points(params, "cyclic") : default_cyclic_curve(),
      total && params.has("cyclic"), E);
  if (params.string("cyclic_curve") == "radii") {
    curves->cyclic = detail::make_curve(params, "cyclic", cyclic);
  } else {
    try {
      curves->cyclic = radii_from_loop_tips(cyclic);
    } catch (const std::invalid_argument& e) {
      params.fail("cyclic", e.what());
    }
  }
  std::vector<CurvePoint> w = params.has("weighting")
                                  ? detail::read_curve_points(params, "weighting")
                                  : default_weighting_curve();
  if (w.empty() || w[0].x != 0.0)
    params.fail("weighting", "the first point must be at accumulated plastic strain 0");
  for (const CurvePoint& p : w)
    if (!(p.y >= 0.0 && p.y <= 1.0)) params.fail("weighting", "w must be within [0, 1]");
  curves->weighting = detail::make_curve(params, "weighting", w);
  return std::make_unique<MultisurfaceMaterial>(E, G, std::move(curves),
                                                params.real("fit_tolerance"));
}

}  // namespace chord::materials
