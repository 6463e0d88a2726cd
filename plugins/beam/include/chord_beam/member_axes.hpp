#pragma once
/// \file member_axes.hpp
/// Local axes of a two-node member from its run-file parameters: in 2D from the chord
/// (orientation keys rejected); in 3D from `orientation` [vx, vy, vz] or `orient_node`
/// (a vector in the local x–y plane; default: the rule of orientation.hpp). Problems are
/// reported at the key that caused them. Shared by elastic_beam and the dynamic elements.

#include <Eigen/Core>
#include <chord/context.hpp>
#include <chord/params.hpp>

namespace chord::linear {

/// Rows of the result are the local axes (2D: the in-plane rotation of the chord).
Eigen::Matrix3d member_axes(const ElementContext& ctx, const ParamSet& p, const Eigen::Vector3d& x1,
                            const Eigen::Vector3d& x2);

}  // namespace chord::linear
