/// \file joint_plugin.cpp
/// Registers the `joint` element (thesis chapter 5, element type 11).

#include <chord/plugin.hpp>

#include <chord_joint/joint_params.hpp>

namespace chord::joint {
namespace {

void register_joint(Registry& registry) {
  registry.add_element(
      "joint",
      "joint element on two coincident nodes (thesis 5.1, type 11): local system follows node "
      "1's rotation, decoupled joint curves on the local freedoms (2D ux, uy, rz; 3D ux uy uz "
      "rx ry rz, type 41, incremental, thesis 5.2); large displacements; semi-rigid "
      "connections, inclined supports, gaps",
      ElementShape{2, true}, joint_schema(), make_joint);
}

}  // namespace
}  // namespace chord::joint

CHORD_PLUGIN(chord::joint::register_joint)
