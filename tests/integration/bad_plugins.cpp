// Two deliberately faulty plugin libraries for the loader tests (built twice with a
// different BAD_PLUGIN_KIND): one for another ABI version, one registering a taken name.

#include <chord/plugin.hpp>

#if BAD_PLUGIN_KIND == 1
CHORD_PLUGIN_EXPORT int chord_plugin_abi_version() { return (CHORD_ABI_VERSION + 7) * 2; }
CHORD_PLUGIN_EXPORT void chord_plugin_register(chord::Registry&) {}
#else
static void register_duplicate(chord::Registry& registry) {
  registry.add_material("elastic", "a second 'elastic' (must be refused)", chord::ParamSchema{},
                        [](const chord::ParamSet&) -> std::unique_ptr<chord::UniaxialMaterial> {
                          return nullptr;
                        });
}
CHORD_PLUGIN(register_duplicate)
#endif
