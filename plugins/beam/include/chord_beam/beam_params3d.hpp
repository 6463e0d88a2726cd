#pragma once
/// \file beam_params3d.hpp
/// Parameter handling shared by the 3D beam element plugins (quartic, cubic_elastic, ...):
/// section rigidities, the element orientation (as `elastic_beam`) and 3D imperfections.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <chord/context.hpp>
#include <chord/params.hpp>
#include <chord_beam/chord3d.hpp>
#include <chord_beam/orientation.hpp>
#include <chord_beam/quartic3d.hpp>
#include <string>

namespace chord::beam {

/// E·A, E·Iy, E·Iz and G·J of the element's `section` (chord::ElasticResultants names).
/// Fails (ParamSet::fail) naming the missing resultant: 3D elements need E, A, Iz, Iy, J, G.
BeamSection3d section_3d(const ElementContext& ctx, const ParamSet& params,
                         const std::string& type);

/// The orientation vector (in the local x–y plane) of the element by the rule of
/// orientation.hpp. Fails for a vector that is zero or parallel to the member, or when both
/// parameters are given.
Eigen::Vector3d orientation_3d(const ElementContext& ctx, const ParamSet& params);

/// The initial 3D chord between the element's two nodes, oriented by orientation_3d().
Chord3d chord_3d(const ElementContext& ctx, const ParamSet& params);

/// Imperfection offsets at 0.25L, 0.5L, 0.75L along local y and along local z.
struct ImperfectionOffsets3d {
  std::array<double, 3> y{};
  std::array<double, 3> z{};
};

/// A 3D `imperfection`: a map {y: [3 offsets], z: [3 offsets]}; an omitted plane is
/// straight. Fails for any other form (e.g. the 2D list) or key.
ImperfectionOffsets3d imperfection_offsets_3d(const ParamSet& params, const std::string& name);

}  // namespace chord::beam
