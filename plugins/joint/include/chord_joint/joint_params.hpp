#pragma once
/// \file joint_params.hpp
/// Run-file parameters of the joint element and the factory (header-only so unit tests can
/// build joints through a fake ElementContext).

#include <chord/context.hpp>
#include <chord/params.hpp>
#include <chord_joint/joint2d.hpp>
#include <chord_joint/joint3d.hpp>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace chord::joint {

ParamSchema joint_schema();

/// The local freedom names of the joint's curves.
std::vector<std::string> joint_freedoms(int dimension);

/// Curves in freedom order, each built (and validated) through the context.
std::vector<std::unique_ptr<JointCurve>> joint_curves(const ElementContext& ctx, const ParamSet& p);

/// Initial orientation ρ (radians) of the local x axis in 2D.
double joint_angle_2d(const ElementContext& ctx, const ParamSet& p);

/// A direction from `node_key` (node 1 towards that node) or `vector_key`, or nullopt.
std::optional<Eigen::Vector3d> joint_direction(const ElementContext& ctx, const ParamSet& p,
                                               const std::string& node_key,
                                               const std::string& vector_key);

/// Initial local axes (x, y) of a 3D joint, unit and orthogonal.
std::pair<Eigen::Vector3d, Eigen::Vector3d> joint_axes_3d(const ElementContext& ctx,
                                                          const ParamSet& p);

std::unique_ptr<Element> make_joint(const ElementContext& ctx, const ParamSet& p);

}  // namespace chord::joint
