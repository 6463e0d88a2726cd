#pragma once
/// \file beam_factory.hpp
/// What the factories of the beam element plugins (quartic, cubic_elastic, cubic,
/// quartic_spread, quartic_hinge) have in common: one factory for 2D and 3D models that
/// dispatches on the model's dimension, and the quartic imperfection parameter
/// (thesis 2.3.4: offsets at 0.25L, 0.5L, 0.75L) read into the 2D or the 3D shape.

#include <chord/context.hpp>
#include <chord/params.hpp>
#include <chord/registry.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <string>

namespace chord::beam {

/// The element factory of `type` for 2D and 3D models: fails ("the <type> element needs
/// dimension 2 or 3") for another dimension, in 2D rejects `orientation`/`orient_node`
/// (reject_orientation_in_2d) and calls make_2d, in 3D calls make_3d.
ElementFactory dimension_dispatch(std::string type, ElementFactory make_2d, ElementFactory make_3d);

/// A schema that starts with the `section` of an elastic beam element (E, A, Iz; in 3D also
/// Iy, J, G): the element adds its own parameters, then add_orientation_params().
ParamSchema elastic_beam_schema();

/// The 2D quartic imperfection of an element of initial chord length L: the `imperfection`
/// offsets (imperfection_offsets_2d) as a quartic shape; straight when not given.
QuarticShape2d quartic_imperfection_2d(const ParamSet& params, double L);

/// The 3D counterpart: {y: [3 offsets], z: [3 offsets]} (imperfection_offsets_3d).
QuarticImperfection3d quartic_imperfection_3d(const ParamSet& params, double L);

}  // namespace chord::beam
