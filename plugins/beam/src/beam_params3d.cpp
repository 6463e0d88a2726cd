#include <chord/errors.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace chord::beam {

namespace {

std::array<double, 3> three_offsets(const ParamSet& params, const std::string& name, const Value& v,
                                    const char* axis) {
  if (!v.is_sequence() || v.items().size() != 3)
    params.fail(name, std::string(axis) + ": give 3 offsets [at 0.25L, 0.5L, 0.75L] along local " +
                          axis + ", found " + v.render());
  const std::vector<double> x = v.as_reals(params.entity());
  for (double xi : x)
    if (!std::isfinite(xi)) params.fail(name, "offsets must be finite numbers");
  return {x[0], x[1], x[2]};
}

}  // namespace

BeamSection3d section_3d(const ElementContext& ctx, const ParamSet& params,
                         const std::string& type) {
  const std::string& name = params.string("section");
  const ElasticResultants r = ctx.section(name).elastic();
  // Each resultant a 3D element needs, with what it is for (the message names the first
  // one missing, so the user knows which key to add to the section).
  const struct {
    double value;
    const char* what;
  } needed[] = {{r.E, "Young's modulus E"},
                {r.A, "area A"},
                {r.Iz, "Iz (= I: bending in the local x-y plane)"},
                {r.Iy, "Iy (bending in the local x-z plane)"},
                {r.J, "torsion constant J"},
                {r.G, "shear modulus G (or nu)"}};
  for (const auto& n : needed)
    if (!(n.value > 0.0) || !std::isfinite(n.value))
      params.fail("section", "section '" + name + "' has no positive " + n.what + "; a 3D " + type +
                                 " element needs E, A, Iz, Iy, J and G (an `elastic` section: "
                                 "give Iy and J too)");
  return {r.E * r.A, r.E * r.Iy, r.E * r.Iz, r.G * r.J};
}

Eigen::Vector3d orientation_3d(const ElementContext& ctx, const ParamSet& params) {
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) params.fail("", "a 3D beam element needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]);
  const Eigen::Vector3d d = ctx.coordinates(nodes[1]) - x1;
  if (!(d.norm() > 0.0)) params.fail("", "the two nodes coincide (zero length)");
  const Eigen::Vector3d ex = d.normalized();
  const std::optional<GivenOrientation> given = given_orientation(ctx, params, x1);
  if (!given) return default_orientation(ex);
  const Eigen::Vector3d& v = given->v;
  if (!v.allFinite() || !(v.norm() > 0.0))
    params.fail(given->key, "the orientation vector is zero");
  if (ex.cross(v / v.norm()).norm() < orientation_parallel_tolerance)
    params.fail(given->key, "the orientation vector is parallel to the element axis");
  return v;
}

Chord3d chord_3d(const ElementContext& ctx, const ParamSet& params) {
  const Eigen::Vector3d v = orientation_3d(ctx, params);
  const std::vector<int>& nodes = ctx.nodes();
  try {
    return Chord3d(ctx.coordinates(nodes[0]), ctx.coordinates(nodes[1]), v);
  } catch (const std::invalid_argument& e) {
    params.fail("", e.what());
  }
}

ImperfectionOffsets3d imperfection_offsets_3d(const ParamSet& params, const std::string& name) {
  const Value& v = params.value(name);
  if (!v.is_map())
    params.fail(name,
                "in 3D give {y: [..3..], z: [..3..]}: offsets at 0.25L, 0.5L, 0.75L along "
                "the local y and z axes (either may be omitted), found " +
                    v.render());
  ImperfectionOffsets3d out;
  for (const auto& [key, item] : v.entries()) {
    if (key == "y")
      out.y = three_offsets(params, name, item, "y");
    else if (key == "z")
      out.z = three_offsets(params, name, item, "z");
    else
      params.fail(name, "unknown key '" + key + "': a 3D imperfection takes y and z");
  }
  return out;
}

}  // namespace chord::beam
