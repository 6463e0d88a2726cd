#pragma once
/// \file plugin_index.hpp
/// The index of a plugin folder: which library registers which names (issue 23, start-up).
/// With it a run loads only the libraries whose names it uses (plugin_loader.hpp), instead of
/// mapping and relocating every library of the folder. It describes each library by its
/// size, modification time and inode: when a library is changed, added or removed the index
/// no longer matches the folder, which is then loaded whole and indexed again.
///
/// Stored in `FOLDER/.chord-plugin-index` when the folder can be written (a build tree, a
/// user's plugin folder), else in the user's cache ($XDG_CACHE_HOME/chord, or ~/.cache/chord,
/// a file per folder: an installed read-only prefix); when neither can be written, every run
/// loads the whole folder, as without an index. CHORD_PLUGIN_INDEX=off ignores the index.

#include <chord/registry.hpp>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace chord {

struct IndexedName {
  PluginKind kind = PluginKind::element;
  std::string object_kind;  ///< objects only
  std::string name;
  bool is_default = false;
  bool operator==(const IndexedName&) const = default;
};

struct IndexedLibrary {
  std::string path;  ///< canonical, as the registry stamps its entries
  std::uintmax_t size = 0;
  std::int64_t mtime_ns = 0;
  std::uint64_t inode = 0;
  std::vector<IndexedName> names;
  bool operator==(const IndexedLibrary&) const = default;
};

struct PluginIndex {
  std::string folder;  ///< canonical
  std::vector<IndexedLibrary> libraries;
};

/// The folder's *.so files as they are now (no names), sorted by path.
std::vector<IndexedLibrary> folder_libraries(const std::filesystem::path& folder);

/// The stored index of `folder` when it describes exactly the libraries `now` (and this
/// chord's ABI); nullopt otherwise.
std::optional<PluginIndex> read_plugin_index(const std::filesystem::path& folder,
                                             const std::vector<IndexedLibrary>& now);

/// The same two for a folder made canonical by the caller: canonical() reads every link of
/// the path again (a readlink per folder of it, about 5 us each here; issue 23).
std::vector<IndexedLibrary> canonical_folder_libraries(const std::filesystem::path& canonical);
std::optional<PluginIndex> read_canonical_plugin_index(const std::string& canonical,
                                                       const std::vector<IndexedLibrary>& now);

/// Store the index where it can be (see the file comment); false when nowhere. An index
/// whose names cannot be written on a line (a tab or a newline in a name) is not stored.
bool write_plugin_index(const PluginIndex& index);

/// Where the index of `folder` is looked for, in order.
std::vector<std::filesystem::path> plugin_index_locations(const std::filesystem::path& folder);

/// False when CHORD_PLUGIN_INDEX=off.
bool plugin_index_enabled();

}  // namespace chord
