#pragma once
/// \file plugin_loader.hpp
/// Loads plugin libraries with Boost.DLL and lets each register its names.
/// The PluginLibraries object must outlive the Registry and every object created through
/// it (their code lives in the libraries).

#include <chord/app/plugin_index.hpp>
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
  /// Every shared library (*.so) in a folder, in name order. With a valid index of the
  /// folder (plugin_index.hpp) a library is loaded only when the registry is asked for one of
  /// its names (or to list them all); without one the folder is loaded whole and indexed.
  void load_folder(const std::filesystem::path& folder, Registry& registry);
  /// A file or a folder.
  void load(const std::filesystem::path& path, Registry& registry);
  /// Built-in folder, then each entry of CHORD_PLUGIN_PATH (colon-separated).
  void load_standard(Registry& registry);

  /// The built-in plugin folder: <prefix>/lib/chord/plugins beside the executable's bin/.
  static std::filesystem::path builtin_folder();

 private:
  void index_folder(const std::filesystem::path& folder, const std::vector<IndexedLibrary>& now,
                    const Registry& registry);
  void defer_folder(const PluginIndex& index, Registry& registry);
  /// load_file of a path already canonical (from an index: no symbolic link read again);
  /// `path` as the messages name it.
  void load_canonical_file(const std::filesystem::path& canonical,
                           const std::filesystem::path& path, Registry& registry);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace chord
