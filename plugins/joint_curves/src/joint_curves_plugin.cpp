/// \file joint_curves_plugin.cpp
/// Registers the joint curves `linear`, `asymmetric_cyclic` and `gap`: objects of the kind
/// "joint_curve" that this plugin defines for the joint element
/// (chord_joint_curve/joint_curve.hpp).

#include <chord/plugin.hpp>
#include <chord_joint_curves/joint_curves.hpp>

namespace chord::joint_curves {
namespace {

void register_joint_curves(Registry& registry) {
  registry.add_object<JointCurve>("joint_curve", "linear",
                                  "linear elastic joint freedom F = k·d (thesis curve type 1)",
                                  linear_curve_schema, make_linear_curve);
  registry.add_object<JointCurve>(
      "joint_curve", "asymmetric_cyclic",
      "trilinear curve in each force quadrant, 10 constants, elastic unloading with k1 and the "
      "second/third lines as fixed bounding lines for cycling (thesis curve type 3, fig. 5.6; "
      "docs/derivations/joint-curves.md)",
      asymmetric_cyclic_schema, make_asymmetric_cyclic);
  registry.add_object<JointCurve>(
      "joint_curve", "gap",
      "contact after a gap (fig. 5.7.d): zero force until the gap closes, then stiff",
      gap_curve_schema, make_gap_curve);
}

}  // namespace
}  // namespace chord::joint_curves

CHORD_PLUGIN(chord::joint_curves::register_joint_curves)
