#pragma once
/// \file beam_params.hpp
/// Parameter handling shared by the beam element plugins.

#include <chord/context.hpp>
#include <chord/params.hpp>
#include <chord_beam/chord2d.hpp>
#include <chord_beam/types.hpp>

#include <array>
#include <string>

namespace chord::beam {

/// Declares `orientation` (reals) and `orient_node` (node_ref), both 3D only.
void add_orientation_params(ParamSchema& schema);

/// In 2D, fails (InputError via ParamSet::fail) when `orientation` or `orient_node` is given.
void reject_orientation_in_2d(const ParamSet& params, const std::string& type);

/// EA and EI (= E·Iz) of the element's `section` parameter; fails unless both are > 0.
BeamSection2d section_2d(const ElementContext& ctx, const ParamSet& params,
                         const std::string& type);

/// The initial chord between the element's two nodes (x, y of their coordinates).
Chord2d chord_2d(const ElementContext& ctx, const ParamSet& params);

/// A 2D `imperfection`: a list of exactly 3 transverse offsets (at 0.25L, 0.5L, 0.75L).
std::array<double, 3> imperfection_offsets_2d(const ParamSet& params, const std::string& name);

}  // namespace chord::beam
