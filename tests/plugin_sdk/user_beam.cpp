// An out-of-tree beam element on the installed chord::beam library: the 2D chord element
// BeamElement2d (the chord transformations of thesis 2.1.2: rigid-body rotation, chord
// elongation, eq. 2.1–2.3) around a law written here, the chord law of a linear elastic
// Euler–Bernoulli member:
//     M1 = (EI/L)(4 θ1 + 2 θ2),   M2 = (EI/L)(2 θ1 + 4 θ2),   F = (EA/L) Δ
// over the chord displacements q = (θ1, θ2, Δ). The chord system carries the member's
// large rigid-body rotation, the law its small deformation; at small displacements the
// element is the linear frame element, exact at the nodes for nodal loads (cantilever.yaml).
// Besides the template, the plugin calls libchord_beam.so: section_2d(), chord_2d(),
// elastic_beam_schema(), add_orientation_params(), dimension_dispatch(), cubic2d_shape().

#include <chord/plugin.hpp>
#include <chord_beam/beam_element2d.hpp>
#include <chord_beam/beam_factory.hpp>
#include <chord_beam/beam_params.hpp>
#include <chord_beam/cubic2d.hpp>
#include <chord_beam/types.hpp>
#include <memory>

namespace {

/// The user law: what BeamElement2d asks of a `Local` (beam_element2d.hpp).
class LinearChordLaw {
 public:
  LinearChordLaw(chord::beam::BeamSection2d section, double L) : section_(section), length_(L) {}

  chord::beam::ChordResponse2d compute(const Eigen::Vector3d& q, bool want_tangent) const {
    const double k = section_.EI / length_;
    chord::beam::ChordResponse2d out;
    out.tangent << 4 * k, 2 * k, 0,  //
        2 * k, 4 * k, 0,             //
        0, 0, section_.EA / length_;
    out.force = out.tangent * q;
    if (!want_tangent) out.tangent.setZero();
    return out;
  }
  void commit() {}  // elastic: nothing to keep
  void revert() {}
  template <class Archive, class Self>
  static void io(Archive&, Self&) {}  // checkpoints: no state
  /// The deflected shape for drawing: the cubic through the end rotations.
  double deflection(const Eigen::Vector3d& q, double x) const {
    return chord::beam::cubic2d_shape(length_, q(0), q(1), x);
  }

 private:
  chord::beam::BeamSection2d section_;
  double length_;
};

std::unique_ptr<chord::Element> make_user_beam_2d(const chord::ElementContext& ctx,
                                                  const chord::ParamSet& params) {
  const chord::beam::BeamSection2d section = chord::beam::section_2d(ctx, params, "user_beam");
  const chord::beam::Chord2d chord = chord::beam::chord_2d(ctx, params);
  return std::make_unique<chord::beam::BeamElement2d<LinearChordLaw>>(
      ctx.nodes(), chord, LinearChordLaw(section, chord.length()));
}

std::unique_ptr<chord::Element> make_user_beam_3d(const chord::ElementContext&,
                                                  const chord::ParamSet& params) {
  params.fail("", "user_beam is a 2D element (this example has no 3D law)");
}

void register_user_beam(chord::Registry& registry) {
  chord::ParamSchema schema = chord::beam::elastic_beam_schema();
  chord::beam::add_orientation_params(schema);
  registry.add_element(
      "user_beam",
      "linear elastic chord law in chord::beam's BeamElement2d, written outside chord "
      "(plugin SDK example)",
      chord::ElementShape{2}, schema,
      chord::beam::dimension_dispatch("user_beam", make_user_beam_2d, make_user_beam_3d));
}

}  // namespace

CHORD_PLUGIN(register_user_beam)
