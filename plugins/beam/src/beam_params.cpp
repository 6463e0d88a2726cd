#include <chord/errors.hpp>
#include <chord_beam/beam_params.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace chord::beam {

void add_orientation_params(ParamSchema& schema) {
  schema
      .optional_no_default("orientation", ParamType::reals,
                           "3D only: a vector [vx, vy, vz] in the local x-y plane")
      .optional_no_default("orient_node", ParamType::node_ref,
                           "3D only: a node in the local x-y plane (instead of orientation)");
}

void reject_orientation_in_2d(const ParamSet& params, const std::string& type) {
  for (const char* name : {"orientation", "orient_node"})
    if (params.has(name))
      params.fail(name, "only 3D " + type +
                            " elements take an orientation; in 2D the local y axis is fixed "
                            "(90 degrees anticlockwise from the chord): remove it");
}

BeamSection2d section_2d(const ElementContext& ctx, const ParamSet& params,
                         const std::string& type) {
  const std::string& name = params.string("section");
  const ElasticResultants r = ctx.section(name).elastic();
  const BeamSection2d s{r.E * r.A, r.E * r.Iz};
  if (!(s.EA > 0.0) || !(s.EI > 0.0) || !std::isfinite(s.EA) || !std::isfinite(s.EI)) {
    std::ostringstream os;
    os << "section '" << name << "' gives EA = " << s.EA << " and EI = " << s.EI << "; a " << type
       << " element needs both > 0";
    params.fail("section", os.str());
  }
  return s;
}

Chord2d chord_2d(const ElementContext& ctx, const ParamSet& params) {
  const std::vector<int>& nodes = ctx.nodes();
  if (nodes.size() != 2) params.fail("", "a 2D beam element needs exactly 2 nodes");
  const Eigen::Vector3d x1 = ctx.coordinates(nodes[0]);
  const Eigen::Vector3d x2 = ctx.coordinates(nodes[1]);
  try {
    return Chord2d(x1.head<2>(), x2.head<2>());
  } catch (const std::invalid_argument& e) {
    params.fail("", e.what());
  }
}

std::array<double, 3> imperfection_offsets_2d(const ParamSet& params, const std::string& name) {
  const Value& v = params.value(name);
  if (!v.is_sequence() || v.items().size() != 3)
    params.fail(name, std::string("in 2D give 3 transverse offsets [at 0.25L, 0.5L, 0.75L] ") +
                          "along the local y axis, found " + v.render());
  const std::vector<double> x = v.as_reals(params.entity());
  for (double xi : x)
    if (!std::isfinite(xi)) params.fail(name, "offsets must be finite numbers");
  return {x[0], x[1], x[2]};
}

}  // namespace chord::beam
