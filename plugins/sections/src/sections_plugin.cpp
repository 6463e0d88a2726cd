/// \file sections_plugin.cpp
/// Registers the built-in sections (thesis section types 1, 2, 3 and elastic resultants).

#include <chord/plugin.hpp>

#include <chord_sections/section_types.hpp>

namespace chord::sections {
namespace {

void register_sections(Registry& registry) {
  registry.add_section("elastic",
                       "section given by elastic resultants E, A, I (2D) or Iy, Iz, J (3D), G; "
                       "no monitoring points",
                       elastic_section_schema(), make_elastic_section);
  registry.add_section("rectangular",
                       "solid rectangular steel section (thesis type 1): width b along local z, "
                       "depth d along local y; monitoring points in layers (2D) or a grid (3D)",
                       rectangular_schema(), make_rectangular);
  registry.add_section("circular_hollow",
                       "circular hollow steel section (thesis type 2); J = 2I; monitoring "
                       "points around the wall",
                       circular_hollow_schema(), make_circular_hollow);
  registry.add_section("i_section",
                       "doubly symmetric I-section (thesis type 3), web along local y; "
                       "J = (2 bf tf^3 + hw tw^3)/3; monitoring points in flanges and web",
                       i_section_schema(), make_i_section);
}

}  // namespace
}  // namespace chord::sections

CHORD_PLUGIN(chord::sections::register_sections)
