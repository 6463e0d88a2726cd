/// The `cubic_elastic` element: the elastic cubic beam-column of Jennings (1968) in the
/// chord system (the elastic case of thesis 3.3), straight (no imperfection). The model's
/// dimension selects the 2D element or the 3D one (per-plane cubic and St Venant torsion
/// in the incremental 3D chord system of thesis 2.2.2; docs/space-frames.md).

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/cubic3d.hpp>

#include <memory>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::BeamElement3d;
using chord::beam::Cubic2d;
using chord::beam::Cubic3d;

std::unique_ptr<chord::Element> make_cubic_elastic(const chord::ElementContext& ctx,
                                                   const chord::ParamSet& params) {
  if (ctx.dimension() != 2 && ctx.dimension() != 3)
    params.fail("", "the cubic_elastic element needs dimension 2 or 3");
  if (params.has("imperfection"))
    params.fail("imperfection",
                "cubic_elastic elements are straight and take no imperfection; use a quartic "
                "element (thesis 2.3) for an imperfect member");
  if (ctx.dimension() == 3) {
    const chord::beam::BeamSection3d section =
        chord::beam::section_3d(ctx, params, "cubic_elastic");
    const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
    return std::make_unique<BeamElement3d<Cubic3d>>(ctx.nodes(), chord,
                                                    Cubic3d(section, chord.initial_length()));
  }
  chord::beam::reject_orientation_in_2d(params, "cubic_elastic");
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "cubic_elastic");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  return std::make_unique<BeamElement2d<Cubic2d>>(ctx.nodes(), chord,
                                                  Cubic2d(section, chord.length()));
}

chord::ParamSchema cubic_elastic_schema() {
  chord::ParamSchema schema;
  schema.required("section", chord::ParamType::section_ref,
                  "cross-section (its elastic E, A and Iz are used; in 3D also Iy, J and G)");
  schema.optional_no_default("imperfection", chord::ParamType::any,
                             "not supported (rejected): the cubic element is straight; use "
                             "quartic for imperfect members");
  chord::beam::add_orientation_params(schema);
  return schema;
}

void register_cubic_elastic(chord::Registry& registry) {
  registry.add_element("cubic_elastic",
                       "elastic cubic beam-column (Jennings 1968), straight, constant axial "
                       "strain; 2D and 3D (per-plane cubic, St Venant torsion; 3D default "
                       "orientation as elastic_beam)",
                       chord::ElementShape{2}, cubic_elastic_schema(), make_cubic_elastic);
}

}  // namespace

CHORD_PLUGIN(register_cubic_elastic)
