#pragma once
/// \file plugin.hpp
/// What a plugin library exports. Write, in exactly one source file of the library:
///
///     #include <chord/plugin.hpp>
///     static void register_my_things(chord::Registry& registry) { registry.add_element(...); }
///     CHORD_PLUGIN(register_my_things)
///
/// The loader compares chord_plugin_abi_tag() with its own (version.hpp) before it calls
/// chord_plugin_register().

#include <chord/registry.hpp>
#include <chord/version.hpp>

#define CHORD_PLUGIN_EXPORT extern "C" __attribute__((visibility("default")))

#define CHORD_PLUGIN(register_function)                                            \
  CHORD_PLUGIN_EXPORT const char* chord_plugin_abi_tag() { return CHORD_ABI_TAG; } \
  CHORD_PLUGIN_EXPORT void chord_plugin_register(chord::Registry& registry) {      \
    register_function(registry);                                                   \
  }
