/// The `quartic_hinge` element: the elastic quartic beam-column with rigid–perfectly plastic
/// hinges at its ends under an axial–biaxial interaction surface (thesis 3.2; hinge_law.hpp),
/// 2D and 3D, with the alternating suppression of adjacent hinges (3.2.4.3).

#include <chord/errors.hpp>
#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_element3d.hpp>
#include <chord_beam/beam_factory.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/beam_params3d.hpp>
#include <chord_beam/geometric_refinement.hpp>
#include <chord_beam/interaction_surface.hpp>
#include <chord_quartic_hinge/hinge_element2d.hpp>
#include <chord_quartic_hinge/hinge_element3d.hpp>
#include <chord_quartic_hinge/hinge_law.hpp>
#include <chord_quartic_hinge/hinge_suppression.hpp>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace {

using chord::quartic_hinge::HingeLaw;
using chord::quartic_hinge::HingeOptions;
using chord::quartic_hinge::Plane;
using chord::quartic_hinge::Space;

constexpr const char* kType = "quartic_hinge";

/// The interaction surface of the element's section (3.2.1.1): its outline and yield stress.
std::shared_ptr<const chord::beam::InteractionSurface> surface_of(const chord::ElementContext& ctx,
                                                                  const chord::ParamSet& params) {
  const chord::Section& section = ctx.section(params.string("section"));
  const chord::SectionOutline outline = chord::outline_of(section);
  if (outline.empty())
    params.fail("section",
                "the plastic-hinge element needs a section with a shape "
                "(rectangular, circular_hollow, i_section, ...) for its interaction "
                "surface; section '" +
                    params.string("section") +
                    "' has none (a fibre section has one only when every material "
                    "has a yield stress)");
  double fy = 0.0;
  if (params.has("yield_stress")) {
    fy = params.real("yield_stress");
  } else {
    const auto material = section.material();
    fy = material ? chord::yield_stress_of(*material) : 0.0;
    if (!(fy > 0.0))
      params.fail("section", "the material of section '" + params.string("section") +
                                 "' has no yield stress (elastic?): give `yield_stress`");
  }
  const std::string form = params.string("interaction");
  const auto options = form == "thesis" ? chord::beam::InteractionSurfaceOptions::thesis()
                                        : chord::beam::InteractionSurfaceOptions{};
  // Fitted once per section, yield stress and form, shared by the elements (3.2.1.1).
  char key[96];
  std::snprintf(key, sizeof key, "/%.17g/", fy);
  try {
    return std::static_pointer_cast<const chord::beam::InteractionSurface>(
        ctx.shared(std::string(kType) + "/surface/" + params.string("section") + key + form, [&] {
          return std::make_shared<const chord::beam::InteractionSurface>(
              chord::beam::InteractionSurface::fit({outline}, fy, options));
        }));
  } catch (const std::exception& e) {
    params.fail("section", std::string("no interaction surface: ") + e.what());
  }
}

HingeOptions hinge_options(const chord::ElementContext& ctx, const chord::ParamSet& params) {
  HingeOptions o;
  if (params.string("hinge_suppression") == "auto")
    o.suppression = chord::quartic_hinge::suppression_pattern(ctx, kType);
  return o;
}

std::unique_ptr<chord::Element> make_2d(const chord::ElementContext& ctx,
                                        const chord::ParamSet& params) {
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, kType);
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  const chord::beam::QuarticShape2d imperfection =
      chord::beam::quartic_imperfection_2d(params, chord.length());
  const Eigen::Vector3d x1 = ctx.coordinates(ctx.nodes()[0]);
  return std::make_unique<chord::quartic_hinge::HingeElement2d>(
      ctx.nodes(), chord,
      HingeLaw<Plane>(chord::beam::Quartic2d(section, chord.length(), imperfection),
                      surface_of(ctx, params), hinge_options(ctx, params)),
      Eigen::Vector2d(x1.x(), x1.y()), params.boolean("subdivide"),
      chord::beam::geometric_refinement(params, chord.length()));
}

std::unique_ptr<chord::Element> make_3d(const chord::ElementContext& ctx,
                                        const chord::ParamSet& params) {
  const chord::beam::BeamSection3d section = chord::beam::section_3d(ctx, params, kType);
  const chord::beam::Chord3d chord = chord::beam::chord_3d(ctx, params);
  const double L = chord.initial_length();
  const chord::beam::QuarticImperfection3d imperfection =
      chord::beam::quartic_imperfection_3d(params, L);
  const Eigen::Vector3d x1 = ctx.coordinates(ctx.nodes()[0]);
  return std::make_unique<chord::quartic_hinge::HingeElement3d>(
      ctx.nodes(), chord,
      HingeLaw<Space>(chord::beam::Quartic3d(section, L, imperfection), surface_of(ctx, params),
                      hinge_options(ctx, params)),
      x1, chord::beam::orientation_3d(ctx, params), params.boolean("subdivide"),
      chord::beam::geometric_refinement_3d(params, L));
}

chord::ParamSchema schema() {
  chord::ParamSchema s;
  s.required("section", chord::ParamType::section_ref,
             "cross-section with a shape (rectangular, circular_hollow, i_section): elastic "
             "E, A, Iz (3D also Iy, J, G) and the fully plastic interaction surface")
      .optional_no_default("yield_stress", chord::ParamType::real,
                           "yield stress for the interaction surface (default: the initial "
                           "yield stress of the section's material)")
      .positive()
      .optional("interaction", chord::ParamType::string, "fitted",
                "biaxial function psi(cb) of eq. 3.6: `fitted` at nine axial levels (within "
                "1 % of the exact surface) or `thesis` (fitted at F = 0 only, as in the thesis)")
      .allowed({"fitted", "thesis"})
      .optional("hinge_suppression", chord::ParamType::string, "auto",
                "`auto`: at a node where only this element and one other quartic_hinge meet, "
                "one of the two adjacent hinges is held rigid each step, alternating (thesis "
                "3.2.4.3); `off`: never")
      .allowed({"auto", "off"})
      .optional("subdivide", chord::ParamType::boolean, "false",
                "automatic subdivision (thesis 3.4.1): when a section inside the span turns "
                "plastic, split the element there into two quartic_hinge elements (2D: the worst "
                "section; 3D: the worst of 9 abscissas)")
      .optional_no_default(
          "imperfection", chord::ParamType::any,
          "initial transverse offsets from the chord, as for `quartic`: 2D [v at 0.25L, 0.5L, "
          "0.75L]; 3D {y: [..3..], z: [..3..]}");
  chord::beam::add_orientation_params(s);
  chord::beam::add_geometric_refinement_param(s);
  return s;
}

void register_quartic_hinge(chord::Registry& registry) {
  registry.add_element(kType,
                       "plastic-hinge quartic beam-column: the elastic quartic with rigid-plastic "
                       "hinges at its ends under the section's axial-biaxial interaction surface "
                       "(thesis 3.2; P.H.F./P.H.C. events in progress.log); 2D and 3D",
                       chord::ElementShape{2}, schema(),
                       chord::beam::dimension_dispatch(kType, make_2d, make_3d));
}

}  // namespace

CHORD_PLUGIN(register_quartic_hinge)
