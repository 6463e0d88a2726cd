#pragma once
/// \file orientation.hpp
/// The one local-axes rule of chord's 3D two-node members (elastic_beam, the dynamic
/// elements, quartic, cubic_elastic, cubic, quartic_spread, quartic_hinge): local x from
/// node 1 to node 2; an orientation vector v in the local x–y plane, from `orientation`
/// [vx, vy, vz] or `orient_node` (its position relative to node 1), by default global Z, or
/// global X for a member parallel to Z. So a non-vertical member has local y in the vertical
/// plane through it (pointing up) and local z = x × Z horizontal; a vertical one has y = +X.

#include <Eigen/Core>
#include <chord/context.hpp>
#include <chord/params.hpp>
#include <optional>
#include <string>

namespace chord::beam {

/// |x × v|/|v| below this: an orientation vector is taken as parallel to the member.
inline constexpr double orientation_parallel_tolerance = 1e-6;

/// The default orientation vector of a member along the unit vector `ex`: global Z, or
/// global X when |ex × Z| < orientation_parallel_tolerance.
Eigen::Vector3d default_orientation(const Eigen::Vector3d& ex);

/// An orientation given in the run file.
struct GivenOrientation {
  std::string key;    ///< "orientation" or "orient_node": where to report a problem
  Eigen::Vector3d v;  ///< the vector (orient_node: relative to node 1 at x1)
};

/// The orientation vector given by `orientation` (3 components) or `orient_node` (from x1,
/// the position of node 1), or none for the default rule. Fails (ParamSet::fail) when both
/// are given or `orientation` has not 3 components; does not check the vector itself.
std::optional<GivenOrientation> given_orientation(const ElementContext& ctx, const ParamSet& params,
                                                  const Eigen::Vector3d& x1);

}  // namespace chord::beam
