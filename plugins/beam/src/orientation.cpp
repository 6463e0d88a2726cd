#include <Eigen/Geometry>
#include <chord_beam/orientation.hpp>
#include <vector>

namespace chord::beam {

Eigen::Vector3d default_orientation(const Eigen::Vector3d& ex) {
  const Eigen::Vector3d Z = Eigen::Vector3d::UnitZ();
  return ex.cross(Z).norm() < orientation_parallel_tolerance ? Eigen::Vector3d::UnitX() : Z;
}

std::optional<GivenOrientation> given_orientation(const ElementContext& ctx, const ParamSet& params,
                                                  const Eigen::Vector3d& x1) {
  if (params.has("orientation") && params.has("orient_node"))
    params.fail("orient_node", "give either orientation or orient_node, not both");
  if (params.has("orientation")) {
    const std::vector<double> c = params.reals("orientation");
    if (c.size() != 3)
      params.fail("orientation",
                  "needs 3 components [vx, vy, vz], found " + std::to_string(c.size()));
    return GivenOrientation{"orientation", Eigen::Vector3d(c[0], c[1], c[2])};
  }
  if (params.has("orient_node"))
    return GivenOrientation{"orient_node",
                            ctx.coordinates(ctx.node_parameter(params, "orient_node")) - x1};
  return std::nullopt;
}

}  // namespace chord::beam
