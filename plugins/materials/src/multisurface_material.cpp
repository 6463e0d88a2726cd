#include <chord_materials/multisurface_material.hpp>

namespace chord::materials {

MaterialResponse MultisurfaceMaterial::trial(double strain_increment) {
  const State& c = state_.committed;
  state_.trial = c;
  state_.trial.strain = c.strain + strain_increment;
  const double predictor = c.stress + E_ * strain_increment;
  const double upper0 = edge(c, 1, 0.0);
  const double lower0 = edge(c, -1, 0.0);
  if (predictor > lower0 && predictor < upper0) {  // eq. 4.9: inside the yield surface
    state_.trial.stress = predictor;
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
    state_.trial.stress = edge0;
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
  advance(state_.trial, dir, de);
  state_.trial.a0 += dir * y - lead(state_.trial, 0.0);
  state_.trial.stress = lead(state_.trial, 0.0);
  return {state_.trial.stress, tangent};
}

std::vector<CurvePoint> default_virgin_curve() {
  return {{0.0, 450.0, {}},   {0.005, 452.0, {}}, {0.015, 490.0, {}}, {0.025, 530.0, {}},
          {0.035, 560.0, {}}, {0.045, 581.0, {}}, {0.06, 612.5, {}}};
}

std::vector<CurvePoint> default_cyclic_curve() {
  return {{0.0, 300.0, {}},  {0.001, 380.0, {}}, {0.003, 440.0, {}}, {0.008, 485.0, {}},
          {0.02, 525.0, {}}, {0.045, 581.0, {}}, {0.06, 612.5, {}}};
}

std::vector<CurvePoint> default_weighting_curve() {
  return {{0.0, 0.0, {}},   {0.002, 0.3, {}}, {0.005, 0.6, {}}, {0.01, 0.85, {}},
          {0.02, 0.97, {}}, {0.03, 1.0, {}},  {0.06, 1.0, {}}};
}

std::string render_points(const std::vector<CurvePoint>& points) {
  std::string s = "[";
  for (std::size_t k = 0; k < points.size(); ++k) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s[%g, %g]", k ? ", " : "", points[k].x, points[k].y);
    s += buf;
  }
  return s + "]";
}

ParamSchema multisurface_material_schema() {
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

}  // namespace chord::materials

namespace chord::materials {
namespace detail {

std::vector<CurvePoint> read_curve_points(const ParamSet& params, const std::string& key) {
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

PiecewiseCubicCurve make_curve(const ParamSet& params, const std::string& key,
                               std::vector<CurvePoint> points) {
  try {
    return PiecewiseCubicCurve(points);
  } catch (const std::invalid_argument& e) {
    params.fail(key, e.what());
  }
}

std::vector<CurvePoint> stress_points(const ParamSet& params, const std::string& key,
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

PiecewiseCubicCurve stress_curve(const ParamSet& params, const std::string& key,
                                 std::vector<CurvePoint> points, bool total, double E) {
  return make_curve(params, key, stress_points(params, key, std::move(points), total, E));
}

}  // namespace detail
}  // namespace chord::materials

namespace chord::materials {

std::unique_ptr<UniaxialMaterial> make_multisurface_material(const ParamSet& params) {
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
