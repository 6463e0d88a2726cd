/// The `cubic_elastic` element: the elastic cubic beam-column of Jennings (1968) in the
/// chord system (the elastic case of thesis 3.3), straight (no imperfection). The model's
/// dimension selects the 2D element or the 3D one (per-plane cubic and St Venant torsion
/// in the incremental 3D chord system of thesis 2.2.2; docs/space-frames.md).

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/beam_factory.hpp>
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

void reject_imperfection(const chord::ParamSet& params) {
  if (params.has("imperfection"))
    params.fail("imperfection",
                "cubic_elastic elements are straight and take no imperfection; use a quartic "
                "element (thesis 2.3) for an imperfect member");
}

std::unique_ptr<chord::Element> make_cubic_elastic_2d(const chord::ElementContext& ctx,
                                                      const chord::ParamSet& params) {
  reject_imperfection(params);
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "cubic_elastic");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  return std::make_unique<BeamElement2d<Cubic2d>>(ctx.nodes(), chord,
                                                  Cubic2d(section, chord.length()));
}

std::unique_ptr<chord::Element> make_cubic_elastic_3d(const chord::ElementContext& ctx,
                                                      const chord::ParamSet& params) {
  reject_imperfection(params);
  const chord::beam::BeamSection3d section = chord::beam::section_3d(ctx, params, "cubic_elastic");
  const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
  return std::make_unique<BeamElement3d<Cubic3d>>(ctx.nodes(), chord,
                                                  Cubic3d(section, chord.initial_length()));
}

chord::ParamSchema cubic_elastic_schema() {
  chord::ParamSchema schema = chord::beam::elastic_beam_schema();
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
                       chord::ElementShape{2}, cubic_elastic_schema(),
                       chord::beam::dimension_dispatch("cubic_elastic", make_cubic_elastic_2d,
                                                       make_cubic_elastic_3d));
}

}  // namespace

CHORD_PLUGIN(register_cubic_elastic)
