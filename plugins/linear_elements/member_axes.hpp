#pragma once
/// \file member_axes.hpp
/// Local axes of a two-node member from its run-file parameters: in 2D from the chord
/// (orientation keys rejected); in 3D from `orientation` [vx, vy, vz] or `orient_node`
/// (a vector in the local x–y plane; default as in beam_matrices.hpp). Problems are
/// reported at the key that caused them. Header-only; shared by the member plugins.

#include <chord/context.hpp>
#include <chord/params.hpp>

#include <Eigen/Core>

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "beam_matrices.hpp"

namespace chord::linear {

/// Rows of the result are the local axes (2D: the in-plane rotation of the chord).
inline Eigen::Matrix3d member_axes(const ElementContext& ctx, const ParamSet& p,
                                   const Eigen::Vector3d& x1, const Eigen::Vector3d& x2) {
  if (ctx.dimension() == 2) {
    if (p.has("orientation")) p.fail("orientation", "is only used in 3D models");
    if (p.has("orient_node")) p.fail("orient_node", "is only used in 3D models");
    return rotation_2d(x2.x() - x1.x(), x2.y() - x1.y());
  }
  std::optional<Eigen::Vector3d> v;
  std::string key;
  if (p.has("orientation") && p.has("orient_node"))
    p.fail("orient_node", "give either orientation or orient_node, not both");
  if (p.has("orientation")) {
    key = "orientation";
    const std::vector<double> c = p.reals("orientation");
    if (c.size() != 3)
      p.fail("orientation", "needs 3 components [vx, vy, vz], found " + std::to_string(c.size()));
    v = Eigen::Vector3d(c[0], c[1], c[2]);
  } else if (p.has("orient_node")) {
    key = "orient_node";
    v = ctx.coordinates(ctx.node_parameter(p, "orient_node")) - x1;
  }
  try {
    return local_axes_3d(x1, x2, v);
  } catch (const std::invalid_argument& e) {
    p.fail(key, e.what());
  }
}

}  // namespace chord::linear
