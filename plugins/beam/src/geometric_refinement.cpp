#include <chord/value.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <cmath>
#include <cstdio>

namespace chord::beam {

void add_geometric_refinement_param(ParamSchema& schema) {
  schema.optional(
      "geometric_refinement", ParamType::any, "false",
      "geometric adaptivity (docs/geometric-refinement.md; quartic, quartic_hinge and "
      "quartic_spread, 2D and 3D): `true` or {tolerance: 0.015, "
      "min_length: L/32}: after each converged step the element splits into halves when its "
      "error indicator (relative energy-norm error against its two halves, from the converged "
      "state; reported as `eta`) exceeds `tolerance`; the halves may split again down to "
      "`min_length` (default 1/32 of this element's length)");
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
  for (const auto& [key, item] : v.entries()) {
    if (key != "tolerance" && key != "min_length")
      params.fail("geometric_refinement",
                  "unknown key '" + key + "' (geometric_refinement takes tolerance, min_length)");
    const double x = item.as_real(entity);
    if (!(x > 0.0) || !std::isfinite(x))
      params.fail("geometric_refinement", key + " must be a number > 0, found " + item.render());
    (key == "tolerance" ? g.tolerance : g.min_length) = x;
  }
  return g;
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
