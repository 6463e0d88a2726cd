#include <chord_beam/beam_matrices.hpp>
#include <chord_beam/member_axes.hpp>
#include <chord_beam/orientation.hpp>
#include <optional>
#include <stdexcept>
#include <string>

namespace chord::linear {

Eigen::Matrix3d member_axes(const ElementContext& ctx, const ParamSet& p, const Eigen::Vector3d& x1,
                            const Eigen::Vector3d& x2) {
  if (ctx.dimension() == 2) {
    if (p.has("orientation")) p.fail("orientation", "is only used in 3D models");
    if (p.has("orient_node")) p.fail("orient_node", "is only used in 3D models");
    return rotation_2d(x2.x() - x1.x(), x2.y() - x1.y());
  }
  const std::optional<beam::GivenOrientation> given = beam::given_orientation(ctx, p, x1);
  const std::string key = given ? given->key : std::string();
  std::optional<Eigen::Vector3d> v;
  if (given) v = given->v;
  try {
    return local_axes_3d(x1, x2, v);
  } catch (const std::invalid_argument& e) {
    p.fail(key, e.what());
  }
}

}  // namespace chord::linear
