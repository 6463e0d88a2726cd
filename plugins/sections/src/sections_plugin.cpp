/// \file sections_plugin.cpp
/// Registers the built-in sections (thesis section types 1, 2, 3 and elastic resultants).

#include <chord/plugin.hpp>
#include <chord_sections/fibre_section.hpp>
#include <chord_sections/rc_sections.hpp>
#include <chord_sections/section_types.hpp>
#include <chord_sections/steel_shapes.hpp>

namespace chord::sections {
namespace {

void register_sections(Registry& registry) {
  registry.add_section("elastic",
                       "section given by elastic resultants E, A, I (2D) or Iy, Iz, J (3D), G; "
                       "no monitoring points",
                       elastic_section_schema, make_elastic_section);
  registry.add_section("rectangular",
                       "solid rectangular steel section (thesis type 1): width b along local z, "
                       "depth d along local y; monitoring points in layers (2D) or a grid (3D)",
                       rectangular_schema, make_rectangular);
  registry.add_section("circular_hollow",
                       "circular hollow steel section (thesis type 2); J = 2I; monitoring "
                       "points around the wall",
                       circular_hollow_schema, make_circular_hollow);
  registry.add_section("i_section",
                       "doubly symmetric I-section (thesis type 3), web along local y; "
                       "J = (2 bf tf^3 + hw tw^3)/3; monitoring points in flanges and web",
                       i_section_schema, make_i_section);
  registry.add_section("box",
                       "rectangular hollow steel section (RHS/SHS): width b along local z, depth "
                       "d along local y, walls tf (top, bottom) and tw (sides); J by Bredt's "
                       "formula; monitoring points in layers (2D) or on the walls (3D)",
                       box_schema, make_box);
  registry.add_section("channel",
                       "steel channel, web along local y, flanges towards +z; axes through the "
                       "centroid (not the shear centre); J = (2 bf tf^3 + hw tw^3)/3",
                       channel_schema, make_channel);
  registry.add_section("tee",
                       "steel tee, flange at +y, stem along local y; axes through the centroid; "
                       "J = (bf tf^3 + hw tw^3)/3",
                       tee_schema, make_tee);
  registry.add_section("angle",
                       "steel angle, legs along local y and z; Iy, Iz about the centroidal axes "
                       "parallel to the legs (not the principal axes, see docs/sections.md); "
                       "J = (b + d - t) t^3/3",
                       angle_schema, make_angle);
  registry.add_section("fibre",
                       "generic fibre section: quadrilateral, rectangle and circular patches, "
                       "straight and circular layers of bars and single fibres, each with its "
                       "own material; E-weighted elastic resultants about the E-weighted "
                       "centroid; the fibres are the monitoring points",
                       fibre_schema, make_fibre_section);
  registry.add_section("rc_rectangular",
                       "reinforced-concrete rectangle over the fibre section: confined core, "
                       "cover concrete, top/bottom/side bars (docs/sections.md)",
                       rc_rectangular_schema, make_rc_rectangular);
  registry.add_section("rc_circular",
                       "reinforced-concrete circle over the fibre section: confined core, cover "
                       "ring, n bars on a circle (docs/sections.md)",
                       rc_circular_schema, make_rc_circular);
}

}  // namespace
}  // namespace chord::sections

CHORD_PLUGIN(chord::sections::register_sections)
