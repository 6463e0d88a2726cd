/// \file newmark_plugin.cpp
/// Registers the `newmark` time integrator (thesis 6.2).

#include <chord/plugin.hpp>

#include "newmark.hpp"

namespace chord::dynamics {
namespace {

void register_newmark(Registry& registry) {
  registry.add_integrator("newmark", newmark_description(), newmark_schema(), make_newmark);
  // A dynamic analysis without `integrator:` uses Newmark (thesis 6.2).
  registry.declare_default(PluginKind::integrator, "newmark");
}

}  // namespace
}  // namespace chord::dynamics

CHORD_PLUGIN(chord::dynamics::register_newmark)
