/// The `quartic` element: elastic quartic beam-column with initial imperfections,
/// one element per member (thesis 2.3; element types 3 and 33). The model's dimension
/// selects the 2D element (chord2d, total displacements) or the 3D one (chord3d,
/// incremental rotations, thesis 2.2.2; docs/space-frames.md).

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/beam_factory.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/quartic2d.hpp>
#include <chord_beam/quartic3d.hpp>
#include <chord_quartic/geometric_quartic2d.hpp>
#include <chord_quartic/geometric_quartic3d.hpp>
#include <memory>
#include <utility>

namespace {

using chord::beam::BeamElement2d;
using chord::beam::BeamElement3d;
using chord::beam::Quartic2d;
using chord::beam::Quartic3d;

std::unique_ptr<chord::Element> make_quartic_2d(const chord::ElementContext& ctx,
                                                const chord::ParamSet& params) {
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "quartic");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  Quartic2d quartic(section, chord.length(),
                    chord::beam::quartic_imperfection_2d(params, chord.length()));
  const chord::beam::GeometricRefinement geometric =
      chord::beam::geometric_refinement(params, chord.length());
  if (geometric.enabled) {
    const Eigen::Vector3d x1 = ctx.coordinates(ctx.nodes()[0]);
    return std::make_unique<chord::quartic::GeometricQuartic2d>(
        ctx.nodes(), chord, std::move(quartic), Eigen::Vector2d(x1.x(), x1.y()), geometric);
  }
  return std::make_unique<BeamElement2d<Quartic2d>>(ctx.nodes(), chord, std::move(quartic));
}

// 3D (element type 33): E·Iz bends the local x–y plane (imperfection y), E·Iy the x–z
// plane (imperfection z), torsion GJ/L (eq. 2.15–2.29).
std::unique_ptr<chord::Element> make_quartic_3d(const chord::ElementContext& ctx,
                                                const chord::ParamSet& params) {
  const chord::beam::BeamSection3d section = chord::beam::section_3d(ctx, params, "quartic");
  const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
  const double L = chord.initial_length();
  const chord::beam::GeometricRefinement geometric =
      chord::beam::geometric_refinement_3d(params, L);
  if (geometric.enabled)
    return std::make_unique<chord::quartic::GeometricQuartic3d>(
        ctx.nodes(), chord, Quartic3d(section, L, chord::beam::quartic_imperfection_3d(params, L)),
        ctx.coordinates(ctx.nodes()[0]), chord::beam::orientation_3d(ctx, params), geometric);
  return std::make_unique<BeamElement3d<Quartic3d>>(
      ctx.nodes(), chord, Quartic3d(section, L, chord::beam::quartic_imperfection_3d(params, L)));
}

chord::ParamSchema quartic_schema() {
  chord::ParamSchema schema = chord::beam::elastic_beam_schema();
  schema.optional_no_default(
      "imperfection", chord::ParamType::any,
      "initial transverse offsets from the chord: 2D [v at 0.25L, 0.5L, 0.75L] along the local "
      "y axis (90 degrees anticlockwise from node 1 -> node 2); 3D {y: [..3..], z: [..3..]}");
  chord::beam::add_orientation_params(schema);
  chord::beam::add_geometric_refinement_param(schema);
  return schema;
}

void register_quartic(chord::Registry& registry) {
  registry.add_element(
      "quartic",
      "elastic quartic beam-column with imperfections, one element per member "
      "(thesis 2.3; types 3, 33); 2D and 3D (3D default orientation as "
      "elastic_beam: global Z, or global X for a member parallel to Z)",
      chord::ElementShape{2}, quartic_schema(),
      chord::beam::dimension_dispatch("quartic", make_quartic_2d, make_quartic_3d));
}

}  // namespace

CHORD_PLUGIN(register_quartic)
