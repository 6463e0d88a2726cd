/// \file dynamic_elements_plugin.cpp
/// Registers the non-structural dynamic elements of thesis 6.3: `lumped_mass`, `dashpot`,
/// `cubic_mass` and `rayleigh`.

#include <chord/plugin.hpp>
#include <chord_dynamic_elements/dynamic_elements.hpp>

namespace chord::dynamics {
namespace {

void register_dynamic_elements(Registry& registry) {
  registry.add_element("lumped_mass",
                       "concentrated mass at a node (thesis 6.3.1, eq. 6.7; element type 8/38): "
                       "inertia forces M a on the translations, optional rotary inertia; "
                       "non-structural, dynamic runs only; reports committed inertia forces "
                       "fi_<dof>",
                       ElementShape{1, false, true}, lumped_mass_schema, make_lumped_mass);
  registry.add_element("dashpot",
                       "viscous dashpot at a node (thesis 6.3.3, eq. 6.15; element type 9/39): "
                       "damping forces c v on each global freedom; non-structural, dynamic "
                       "runs only; reports committed damping forces fd_<dof>",
                       ElementShape{1, false}, dashpot_schema, make_dashpot);
  registry.add_element("cubic_mass",
                       "uniformly distributed mass of a member (thesis 6.3.2, eq. 6.8-6.14; "
                       "element type 10/40): consistent mass of linear axial and cubic "
                       "transverse interpolation, no torsional inertia, in the chord "
                       "orientation of the last equilibrium (Updated Lagrangian); "
                       "non-structural; reports committed inertia forces fi1_<dof>, fi2_<dof>",
                       ElementShape{2, false, true}, cubic_mass_schema, make_cubic_mass);
  registry.add_element("rayleigh",
                       "Rayleigh damping of a member (thesis 6.3.4, eq. 6.16-6.17; element type "
                       "12/42): C = a1 M + a2 K with M the cubic mass and K the elastic cubic "
                       "member stiffness in the local axes of the last equilibrium (Updated "
                       "Lagrangian); non-structural; reports committed damping forces "
                       "fd1_<dof>, fd2_<dof>",
                       ElementShape{2, false}, rayleigh_schema, make_rayleigh);
}

}  // namespace
}  // namespace chord::dynamics

CHORD_PLUGIN(chord::dynamics::register_dynamic_elements)
