#include <chord/value.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <cmath>
#include <cstdio>
#include <limits>

namespace chord::beam {

void add_geometric_refinement_param(ParamSchema& schema) {
  schema.optional(
      "geometric_refinement", ParamType::any, "false",
      "geometric adaptivity (docs/geometric-refinement.md; quartic, quartic_hinge and "
      "quartic_spread, 2D and 3D): `true` or {tolerance: 0.015, "
      "min_length: L/32}: after each converged step the element splits into halves when its "
      "error indicator (relative energy-norm error against its two halves, from the converged "
      "state; reported as `eta`) exceeds `tolerance`; the halves may split again down to "
      "`min_length` (default 1/32 of this element's length). 2D: {goal: limit_load, "
      "goal_tolerance: 0.002, tolerance: 0.04}: the element also splits when its limit-load "
      "share (the relative change of the first limit load its split would make, weighted by "
      "the kernel's critical mode; quartic reports it as `share`) exceeds `goal_tolerance`, "
      "until the limit is passed; `tolerance` (0.04 by default with the goal) guards the "
      "formulation's range");
}

GeometricRefinement geometric_refinement(const ParamSet& params, double L) {
  GeometricRefinement g;
  g.min_length = GeometricRefinement::default_min_fraction * L;
  if (!params.has("geometric_refinement")) return g;
  const Value& v = params.value("geometric_refinement");
  const std::string& entity = params.entity();
  if (v.is_scalar()) {
    g.enabled = v.as_boolean(entity);
    return g;
  }
  if (!v.is_map())
    params.fail("geometric_refinement",
                "expected true, false or {tolerance: .., min_length: ..}, found " + v.render());
  g.enabled = true;
  bool tolerance_given = false;
  for (const auto& [key, item] : v.entries()) {
    if (key == "goal") {
      const std::string goal = item.as_string(entity);
      if (goal == "limit_load")
        g.goal = GeometricRefinement::Goal::limit_load;
      else if (goal != "none")
        params.fail("geometric_refinement",
                    "unknown goal '" + goal + "' (goal takes limit_load or none)");
      continue;
    }
    if (key != "tolerance" && key != "min_length" && key != "goal_tolerance")
      params.fail("geometric_refinement",
                  "unknown key '" + key +
                      "' (geometric_refinement takes tolerance, min_length, goal, goal_tolerance)");
    const double x = item.as_real(entity);
    if (!(x > 0.0) || !std::isfinite(x))
      params.fail("geometric_refinement", key + " must be a number > 0, found " + item.render());
    if (key == "tolerance") {
      g.tolerance = x;
      tolerance_given = true;
    } else if (key == "min_length") {
      g.min_length = x;
    } else {
      g.goal_tolerance = x;
    }
  }
  if (g.goal == GeometricRefinement::Goal::limit_load && !tolerance_given)
    g.tolerance = GeometricRefinement::default_range_tolerance;
  return g;
}

GeometricRefinement geometric_refinement_3d(const ParamSet& params, double L) {
  const GeometricRefinement g = geometric_refinement(params, L);
  if (g.goal != GeometricRefinement::Goal::none)
    params.fail("geometric_refinement",
                "goal: limit_load is 2D only (3D elements refine by their local indicator; "
                "docs/geometric-refinement.md)");
  return g;
}

double limit_load_share(RefinementContext& ctx, const std::vector<int>& nodes,
                        const Eigen::Matrix<double, 6, 1>& global_change) {
  double work = 0.0;
  for (std::size_t k = 0; k < 2 && k < nodes.size(); ++k) {
    const Vector phi = ctx.limit_mode(nodes[k]);
    if (phi.size() < 3) return -1.0;
    work += phi.head<3>().dot(global_change.segment<3>(3 * static_cast<Eigen::Index>(k)));
  }
  if (!global_change.allFinite()) return std::numeric_limits<double>::infinity();
  return std::abs(work);
}

std::string goal_split_note(const GeometricRefinement& g, double indicator, double share,
                            double half_length, double misfit) {
  char line[240];
  if (share > g.goal_tolerance)
    std::snprintf(line, sizeof line,
                  "geometric refinement (limit-load share %.4g > %.4g, indicator %.4g): split "
                  "into halves of length %.6g",
                  share, g.goal_tolerance, indicator, half_length);
  else if (share >= 0.0)
    std::snprintf(line, sizeof line,
                  "geometric refinement (indicator %.4g > tolerance %.4g, limit-load share "
                  "%.4g): split into halves of length %.6g",
                  indicator, g.tolerance, share, half_length);
  else  // the limit is passed (or no mode): the range's safeguard alone
    std::snprintf(line, sizeof line,
                  "geometric refinement (indicator %.4g > tolerance %.4g, no limit-load goal "
                  "now): split into halves of length %.6g",
                  indicator, g.tolerance, half_length);
  std::string out = line;
  if (misfit >= 0.0) {
    std::snprintf(line, sizeof line, " (axial misfit %.2g of the length)", misfit);
    out += line;
  }
  return out;
}

std::string geometric_split_note(double indicator, double tolerance, double half_length,
                                 double misfit) {
  char line[240];
  std::snprintf(line, sizeof line,
                "geometric refinement (indicator %.4g > tolerance %.4g): split into halves of "
                "length %.6g",
                indicator, tolerance, half_length);
  std::string out = line;
  if (misfit >= 0.0) {
    std::snprintf(line, sizeof line, " (axial misfit %.2g of the length)", misfit);
    out += line;
  }
  return out;
}

}  // namespace chord::beam
