#pragma once
/// \file joint_params.hpp
/// Run-file parameters of the joint element and the factory (header-only so unit tests can
/// build joints through a fake ElementContext).

#include <chord/context.hpp>
#include <chord/params.hpp>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "joint2d.hpp"
#include "joint3d.hpp"

namespace chord::joint {

inline ParamSchema joint_schema() {
  ParamSchema s;
  s.required("curves", ParamType::object_map,
             "a curve for each local freedom, e.g. {ux: {type: linear, stiffness: 1e12}, uy: "
             "{...}, rz: {type: asymmetric_cyclic, ...}}; 2D: ux (axial), uy (shear), rz "
             "(rotation), all three required; 3D: ux uy uz rx ry rz, all six required")
      .of_kind("joint_curve");
  s.optional_no_default("orient_node", ParamType::node_ref,
                        "the initial local x axis points from node 1 towards this node");
  s.optional_no_default("angle", ParamType::real,
                        "2D: initial local x axis, degrees anticlockwise from global X (default "
                        "0 when orient_node is not given)");
  s.optional_no_default("x_axis", ParamType::reals,
                        "3D: initial local x axis [vx, vy, vz] (instead of orient_node; default "
                        "global X)");
  s.optional_no_default("plane_node", ParamType::node_ref,
                        "3D: a node in the initial local x-y plane (local y = the direction "
                        "from node 1 to it, made normal to x)");
  s.optional_no_default("y_axis", ParamType::reals,
                        "3D: a vector in the initial local x-y plane (instead of plane_node; "
                        "default global Y, or global Z when x is along Y)");
  return s;
}

/// The local freedom names of the joint's curves.
inline std::vector<std::string> joint_freedoms(int dimension) {
  if (dimension == 2) return {"ux", "uy", "rz"};
  return {"ux", "uy", "uz", "rx", "ry", "rz"};
}

/// Curves in freedom order, each built (and validated) through the context.
inline std::vector<std::unique_ptr<JointCurve>> joint_curves(const ElementContext& ctx,
                                                             const ParamSet& p) {
  const std::vector<std::string> names = joint_freedoms(ctx.dimension());
  const Value& map = p.value("curves");
  for (const auto& [key, spec] : map.entries()) {
    bool known = false;
    for (const auto& n : names) known = known || n == key;
    if (!known) {
      std::string list;
      for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
      const std::string hint = nearest_name(key, names);
      throw InputError(map.key_mark(key), p.entity(),
                       "'curves' has unknown local freedom '" + key + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") + "; the " +
                           std::to_string(ctx.dimension()) + "D joint has " + list);
    }
  }
  std::vector<std::unique_ptr<JointCurve>> curves;
  for (const auto& n : names) {
    const Value* spec = map.find(n);
    if (!spec)
      p.fail("curves", "no curve for local freedom '" + n + "' (give one for each of the " +
                           std::to_string(names.size()) + " local freedoms)");
    // The built curve is a prototype: each joint freedom takes a virgin copy of it.
    curves.push_back(ctx.build<JointCurve>("joint_curve", *spec, p.entity() + " 'curves." + n + "'")
                         ->fresh_copy());
  }
  return curves;
}

/// Initial orientation ρ (radians) of the local x axis in 2D.
inline double joint_angle_2d(const ElementContext& ctx, const ParamSet& p) {
  if (p.has("orient_node") && p.has("angle"))
    p.fail("angle", "give either orient_node or angle, not both");
  if (p.has("angle")) return p.real("angle") * std::numbers::pi / 180.0;
  if (!p.has("orient_node")) return 0.0;
  const Eigen::Vector3d x1 = ctx.coordinates(ctx.nodes()[0]);
  const Eigen::Vector3d d = ctx.coordinates(ctx.node_parameter(p, "orient_node")) - x1;
  if (!(std::hypot(d.x(), d.y()) > 0.0))
    p.fail("orient_node", "coincides with node 1, so it gives no direction");
  return std::atan2(d.y(), d.x());
}

/// A direction from `node_key` (node 1 towards that node) or `vector_key`, or nullopt.
inline std::optional<Eigen::Vector3d> joint_direction(const ElementContext& ctx, const ParamSet& p,
                                                      const std::string& node_key,
                                                      const std::string& vector_key) {
  if (p.has(node_key) && p.has(vector_key))
    p.fail(vector_key, "give either " + node_key + " or " + vector_key + ", not both");
  Eigen::Vector3d v;
  std::string key;
  if (p.has(vector_key)) {
    key = vector_key;
    const std::vector<double> c = p.reals(vector_key);
    if (c.size() != 3)
      p.fail(vector_key, "needs 3 components [vx, vy, vz], found " + std::to_string(c.size()));
    v = Eigen::Vector3d(c[0], c[1], c[2]);
  } else if (p.has(node_key)) {
    key = node_key;
    v = ctx.coordinates(ctx.node_parameter(p, node_key)) - ctx.coordinates(ctx.nodes()[0]);
  } else {
    return std::nullopt;
  }
  if (!(v.norm() > 0.0)) p.fail(key, "gives no direction (zero length)");
  return v.normalized();
}

/// Initial local axes (x, y) of a 3D joint, unit and orthogonal.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axes_3d(const ElementContext& ctx,
                                                                 const ParamSet& p) {
  if (p.has("angle")) p.fail("angle", "is only used in 2D (use x_axis or orient_node in 3D)");
  const Eigen::Vector3d x =
      joint_direction(ctx, p, "orient_node", "x_axis").value_or(Eigen::Vector3d::UnitX());
  std::optional<Eigen::Vector3d> plane = joint_direction(ctx, p, "plane_node", "y_axis");
  const bool given = plane.has_value();
  if (!plane)
    plane = std::abs(x.dot(Eigen::Vector3d::UnitY())) > 0.999 ? Eigen::Vector3d::UnitZ()
                                                              : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d y = *plane - plane->dot(x) * x;
  if (!(y.norm() > 1e-6))
    p.fail(given ? (p.has("y_axis") ? "y_axis" : "plane_node") : "x_axis",
           "the local x-y plane is undefined: the vector is parallel to the local x axis");
  return {x, y.normalized()};
}

inline std::unique_ptr<Element> make_joint(const ElementContext& ctx, const ParamSet& p) {
  if (ctx.dimension() != 2 && ctx.dimension() != 3)
    p.fail("", "the joint element needs dimension 2 or 3");
  const std::vector<int>& nodes = ctx.nodes();
  if ((ctx.coordinates(nodes[0]) - ctx.coordinates(nodes[1])).norm() > 0.0)
    p.fail("", "the two nodes of a joint must coincide (thesis 5.1)");
  if (nodes[0] == nodes[1]) p.fail("", "the two nodes of a joint must be different nodes");
  std::vector<std::unique_ptr<JointCurve>> list = joint_curves(ctx, p);
  if (ctx.dimension() == 3) {
    const auto [x, y] = joint_axes_3d(ctx, p);
    JointCurves3d curves;
    for (std::size_t i = 0; i < 6; ++i) curves[i] = std::move(list[i]);
    return std::make_unique<Joint3d>(nodes, x, y, std::move(curves));
  }
  for (const char* key : {"x_axis", "plane_node", "y_axis"})
    if (p.has(key)) p.fail(key, "is only used in 3D");
  JointCurves2d curves{std::move(list[0]), std::move(list[1]), std::move(list[2])};
  return std::make_unique<Joint2d>(nodes, joint_angle_2d(ctx, p), std::move(curves));
}

}  // namespace chord::joint
