#include <chord/errors.hpp>
#include <chord_beam/beam_params3d.hpp>

#include <cmath>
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
  if (params.has("orientation") && params.has("orient_node"))
    params.fail("orient_node", "give either orientation or orient_node, not both");
  std::string key;
  Eigen::Vector3d v;
  if (params.has("orientation")) {
    key = "orientation";
    const std::vector<double> c = params.reals("orientation");
    if (c.size() != 3)
      params.fail(key, "needs 3 components [vx, vy, vz], found " + std::to_string(c.size()));
    v = Eigen::Vector3d(c[0], c[1], c[2]);
  } else if (params.has("orient_node")) {
    key = "orient_node";
    v = ctx.coordinates(ctx.node_parameter(params, key)) - x1;
  } else {
    // Default (as elastic_beam): global Z, or global X for a member parallel to Z.
    const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
    return ex.cross(Z).norm() < orientation_parallel_tolerance ? Eigen::Vector3d::UnitX() : Z;
  }
  if (!v.allFinite() || !(v.norm() > 0.0)) params.fail(key, "the orientation vector is zero");
  if (ex.cross(v / v.norm()).norm() < orientation_parallel_tolerance)
    params.fail(key, "the orientation vector is parallel to the element axis");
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
