#pragma once
/// \file plugin_loader.hpp
/// Loads plugin libraries with Boost.DLL and lets each register its names.
/// The PluginLibraries object must outlive the Registry and every object created through
/// it (their code lives in the libraries).

#include <chord/registry.hpp>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace chord {

class PluginLibraries {
 public:
  PluginLibraries();
  ~PluginLibraries();
  PluginLibraries(const PluginLibraries&) = delete;
  PluginLibraries& operator=(const PluginLibraries&) = delete;

  /// Load one library and register its names. Throws PluginError when the file is
  /// missing, is not a chord plugin, was built for another ABI version, or registers a
  /// name already taken. Loading the same file twice is a no-op.
  void load_file(const std::filesystem::path& path, Registry& registry);
  /// Load every shared library (*.so) in a folder, in name order.
  void load_folder(const std::filesystem::path& folder, Registry& registry);
  /// A file or a folder.
  void load(const std::filesystem::path& path, Registry& registry);
  /// Built-in folder, then each entry of CHORD_PLUGIN_PATH (colon-separated).
  void load_standard(Registry& registry);

  /// The built-in plugin folder: <prefix>/lib/chord/plugins beside the executable's bin/.
  static std::filesystem::path builtin_folder();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chord
