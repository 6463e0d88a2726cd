/// The `cubic_elastic` element: the elastic cubic beam-column of Jennings (1968) in the
/// chord system (the elastic case of thesis 3.3), straight (no imperfection). 2D only.

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/cubic2d.hpp>

#include <memory>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::Cubic2d;

std::unique_ptr<chord::Element> make_cubic_elastic(const chord::ElementContext& ctx,
                                                   const chord::ParamSet& params) {
  if (ctx.dimension() == 3)
    params.fail("", "3D cubic_elastic is not available yet (use dimension: 2)");
  if (ctx.dimension() != 2) params.fail("", "the cubic_elastic element needs dimension 2");
  if (params.has("imperfection"))
    params.fail("imperfection",
                "cubic_elastic elements are straight and take no imperfection; use a quartic "
                "element (thesis 2.3) for an imperfect member");
  chord::beam::reject_orientation_in_2d(params, "cubic_elastic");
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "cubic_elastic");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  return std::make_unique<BeamElement2d<Cubic2d>>(ctx.nodes(), chord,
                                                  Cubic2d(section, chord.length()));
}

chord::ParamSchema cubic_elastic_schema() {
  chord::ParamSchema schema;
  schema.required("section", chord::ParamType::section_ref,
                  "cross-section (its elastic E, A and Iz are used)");
  schema.optional_no_default("imperfection", chord::ParamType::any,
                             "not supported (rejected): the cubic element is straight; use "
                             "quartic for imperfect members");
  chord::beam::add_orientation_params(schema);
  return schema;
}

void register_cubic_elastic(chord::Registry& registry) {
  registry.add_element("cubic_elastic",
                       "elastic cubic beam-column (Jennings 1968), straight, constant axial "
                       "strain; 2D",
                       chord::ElementShape{2}, cubic_elastic_schema(), make_cubic_elastic);
}

}  // namespace

CHORD_PLUGIN(register_cubic_elastic)
