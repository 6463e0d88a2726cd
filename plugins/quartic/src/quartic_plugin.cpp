/// The `quartic` element: elastic quartic beam-column with initial imperfections,
/// one element per member (thesis 2.3; element types 3 and 33). 2D only for now.

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/quartic2d.hpp>

#include <memory>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::Quartic2d;

std::unique_ptr<chord::Element> make_quartic(const chord::ElementContext& ctx,
                                             const chord::ParamSet& params) {
  if (ctx.dimension() == 3) params.fail("", "3D quartic is not available yet (use dimension: 2)");
  if (ctx.dimension() != 2) params.fail("", "the quartic element needs dimension 2");
  chord::beam::reject_orientation_in_2d(params, "quartic");
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "quartic");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  chord::beam::QuarticShape2d imperfection;
  if (params.has("imperfection"))
    imperfection = chord::beam::quartic2d_imperfection(
        chord.length(), chord::beam::imperfection_offsets_2d(params, "imperfection"));
  return std::make_unique<BeamElement2d<Quartic2d>>(
      ctx.nodes(), chord, Quartic2d(section, chord.length(), imperfection));
}

chord::ParamSchema quartic_schema() {
  chord::ParamSchema schema;
  schema.required("section", chord::ParamType::section_ref,
                  "cross-section (its elastic E, A and Iz are used)");
  schema.optional_no_default(
      "imperfection", chord::ParamType::any,
      "initial transverse offsets from the chord: 2D [v at 0.25L, 0.5L, 0.75L] along the local "
      "y axis (90 degrees anticlockwise from node 1 -> node 2); 3D {y: [..3..], z: [..3..]}");
  chord::beam::add_orientation_params(schema);
  return schema;
}

void register_quartic(chord::Registry& registry) {
  registry.add_element("quartic",
                       "elastic quartic beam-column with imperfections, one element per member "
                       "(thesis 2.3; types 3, 33); 2D",
                       chord::ElementShape{2}, quartic_schema(), make_quartic);
}

}  // namespace

CHORD_PLUGIN(register_quartic)
