#include <dlfcn.h>

// clang-format off
#include <algorithm>
#include <string>
#include <vector>  // before library_info.hpp, which uses it without including it
#include <boost/dll/library_info.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <chord/app/plugin_index.hpp>
#include <chord/app/plugin_loader.hpp>
#include <chord/core/core_solvers.hpp>
#include <chord/errors.hpp>
#include <chord/version.hpp>
#include <cstdlib>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <sstream>
// clang-format on

namespace chord {

/// The libraries and, from the folders' indexes (plugin_index.hpp), the names of those not
/// loaded yet: the registry's source, loading a library when one of its names is asked for.
struct PluginLibraries::Impl final : RegistrySource {
  using Key = std::tuple<int, std::string, std::string>;  // as the registry's keys

  PluginLibraries* owner = nullptr;
  std::vector<boost::dll::shared_library> libraries;
  std::set<std::filesystem::path> loaded;
  Registry* registry = nullptr;         ///< where the pending names go when loaded
  std::map<Key, std::string> pending;   ///< name → library not loaded yet
  std::map<int, std::string> defaults;  ///< kind → library not loaded yet declaring its default
  std::set<std::string> pending_libraries;

  static Key key(PluginKind kind, const std::string& object_kind, const std::string& name) {
    return {static_cast<int>(kind), kind == PluginKind::object ? object_kind : std::string(), name};
  }
  /// Forget the library's pending names first: while it registers, its own names are its.
  void load_pending(const std::string& library) {
    for (auto it = pending.begin(); it != pending.end();)
      it = it->second == library ? pending.erase(it) : std::next(it);
    for (auto it = defaults.begin(); it != defaults.end();)
      it = it->second == library ? defaults.erase(it) : std::next(it);
    pending_libraries.erase(library);
    owner->load_canonical_file(library, library, *registry);
  }
  bool provide(PluginKind kind, const std::string& object_kind, const std::string& name) override {
    const auto it = pending.find(key(kind, object_kind, name));
    if (it == pending.end()) return false;
    load_pending(std::string(it->second));
    return true;
  }
  bool provide_default(PluginKind kind) override {
    const auto it = defaults.find(static_cast<int>(kind));
    if (it == defaults.end()) return false;
    load_pending(std::string(it->second));
    return true;
  }
  void provide_all() override {
    while (!pending_libraries.empty()) load_pending(std::string(*pending_libraries.begin()));
  }
  std::string provider(PluginKind kind, const std::string& object_kind,
                       const std::string& name) const override {
    const auto it = pending.find(key(kind, object_kind, name));
    return it == pending.end() ? std::string() : it->second;
  }
};

PluginLibraries::PluginLibraries() : impl_(std::make_unique<Impl>()) { impl_->owner = this; }
PluginLibraries::~PluginLibraries() = default;

void PluginLibraries::load_file(const std::filesystem::path& path, Registry& registry) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw PluginError("plugin library '" + path.string() + "' does not exist");
  load_canonical_file(std::filesystem::canonical(path, ec), path, registry);
}

void PluginLibraries::load_canonical_file(const std::filesystem::path& canonical,
                                          const std::filesystem::path& path, Registry& registry) {
  // From the index the file was listed (stat) a moment ago; gone since, dlopen says so.
  if (impl_->loaded.count(canonical)) return;

  boost::dll::shared_library library;
  boost::dll::fs::error_code load_error;
  library.load(canonical, load_error, boost::dll::load_mode::rtld_now);
  if (load_error) {
    // Boost.DLL's message is the errno text; dlerror() says what really failed (e.g. an
    // undefined symbol).
    std::string reason = load_error.message();
    if (void* handle = dlopen(canonical.c_str(), RTLD_NOW | RTLD_LOCAL)) {
      dlclose(handle);
    } else if (const char* text = dlerror()) {
      reason = text;
    }
    throw PluginError("cannot load plugin library '" + path.string() + "': " + reason);
  }
  if (library.has("chord_plugin_abi_version") && !library.has("chord_plugin_abi_tag"))
    throw PluginError("plugin '" + path.string() +
                      "' was built for another chord ABI (an older chord, before the derived "
                      "ABI tag): rebuild the plugin against this chord");
  if (!library.has("chord_plugin_abi_tag") || !library.has("chord_plugin_register"))
    throw PluginError("'" + path.string() +
                      "' is not a chord plugin (no chord_plugin_abi_tag / "
                      "chord_plugin_register; use CHORD_PLUGIN(...) from <chord/plugin.hpp>)");
  const std::string abi = library.get<const char*()>("chord_plugin_abi_tag")();
  if (abi != CHORD_ABI_TAG)
    throw PluginError("plugin '" + path.string() + "' was built for another chord ABI (" + abi +
                      "; this chord: " + CHORD_ABI_TAG +
                      "): rebuild the plugin against this chord's SDK");
  registry.set_current_library(canonical.string());
  try {
    library.get<void(Registry&)>("chord_plugin_register")(registry);
  } catch (const PluginError&) {
    registry.set_current_library({});
    impl_->libraries.push_back(std::move(library));  // entries it added point into it
    throw;
  } catch (const std::exception& e) {
    registry.set_current_library({});
    impl_->libraries.push_back(std::move(library));
    throw PluginError("plugin '" + path.string() + "' failed while registering: " + e.what());
  }
  registry.set_current_library({});
  impl_->loaded.insert(canonical);
  impl_->libraries.push_back(std::move(library));
}

void PluginLibraries::load_folder(const std::filesystem::path& folder, Registry& registry) {
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec))
    throw PluginError("plugin folder '" + folder.string() + "' does not exist");
  // An index that still describes the folder: its names wait until a run asks for one.
  const bool indexed = plugin_index_enabled() && (!impl_->registry || impl_->registry == &registry);
  // The folder made canonical once for the listing and the index.
  const std::filesystem::path canonical =
      indexed ? std::filesystem::canonical(folder, ec) : std::filesystem::path();
  const std::vector<IndexedLibrary> now =
      indexed && !ec ? canonical_folder_libraries(canonical) : std::vector<IndexedLibrary>();
  if (indexed && !ec)
    if (const std::optional<PluginIndex> index = read_canonical_plugin_index(canonical, now)) {
      defer_folder(*index, registry);
      return;
    }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".so") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  // Loading a library runs its constructors: every library of the folder must export the
  // plugin entry points (read from its symbol table, nothing run) before any is loaded.
  for (const auto& f : files) {
    std::vector<std::string> symbols;
    try {
      boost::dll::library_info info(f);
      symbols = info.symbols();
    } catch (const std::exception& e) {
      throw PluginError("plugin folder '" + folder.string() + "': '" + f.filename().string() +
                        "' is not a readable shared library (" + e.what() +
                        "); nothing of the folder was loaded");
    }
    const auto has = [&](const char* name) {
      return std::find(symbols.begin(), symbols.end(), name) != symbols.end();
    };
    if ((!has("chord_plugin_abi_tag") && !has("chord_plugin_abi_version")) ||
        !has("chord_plugin_register"))
      throw PluginError("plugin folder '" + folder.string() + "' holds '" + f.filename().string() +
                        "', which is not a chord plugin (no chord_plugin_register symbol): "
                        "nothing of the folder was loaded (a plugin folder holds plugins only)");
  }
  for (const auto& f : files) load_file(f, registry);
  if (indexed) index_folder(folder, now, registry);
}

void PluginLibraries::index_folder(const std::filesystem::path& folder,
                                   const std::vector<IndexedLibrary>& now,
                                   const Registry& registry) {
  std::error_code ec;
  PluginIndex index;
  index.folder = std::filesystem::canonical(folder, ec).string();
  if (ec || now != folder_libraries(folder)) return;  // changed while it was loaded
  index.libraries = now;
  for (IndexedLibrary& l : index.libraries)
    for (const RegistryEntry* e : registry.registered())
      if (e->library == l.path)
        l.names.push_back(IndexedName{e->kind, e->object_kind, e->name, e->is_default});
  write_plugin_index(index);
}

void PluginLibraries::defer_folder(const PluginIndex& index, Registry& registry) {
  std::map<Impl::Key, std::string> registered;
  for (const RegistryEntry* e : registry.registered())
    registered[Impl::key(e->kind, e->object_kind, e->name)] =
        e->library.empty() ? "<built in>" : e->library;
  for (const IndexedLibrary& l : index.libraries) {
    if (impl_->loaded.count(l.path) || impl_->pending_libraries.count(l.path)) continue;
    for (const IndexedName& n : l.names) {
      const Impl::Key key = Impl::key(n.kind, n.object_kind, n.name);
      const auto taken = registered.find(key);
      const auto waiting = impl_->pending.find(key);
      if (taken != registered.end() || waiting != impl_->pending.end())
        throw PluginError(
            "the " +
            (n.kind == PluginKind::object ? display_kind(n.object_kind) : to_string(n.kind)) +
            " name '" + n.name + "' is registered twice: by " +
            (taken != registered.end() ? taken->second : waiting->second) + " and by " + l.path);
    }
    for (const IndexedName& n : l.names) {
      impl_->pending[Impl::key(n.kind, n.object_kind, n.name)] = l.path;
      if (n.is_default) impl_->defaults[static_cast<int>(n.kind)] = l.path;
    }
    impl_->pending_libraries.insert(l.path);
  }
  impl_->registry = &registry;
  registry.set_source(impl_.get());
}

void PluginLibraries::load(const std::filesystem::path& path, Registry& registry) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    load_folder(path, registry);
  else
    load_file(path, registry);
}

void PluginLibraries::load_standard(Registry& registry) {
  if (!registry.find(PluginKind::solver, "frontal")) register_core_solvers(registry);
  load_folder(builtin_folder(), registry);
  if (const char* env = std::getenv("CHORD_PLUGIN_PATH")) {
    std::stringstream ss(env);
    std::string item;
    while (std::getline(ss, item, ':'))
      if (!item.empty()) load(item, registry);
  }
}

std::filesystem::path PluginLibraries::builtin_folder() {
  // The kernel's code sits in <prefix>/lib/libchord_app.so or <prefix>/bin/chord (which
  // holds the application itself): either way the plugins are in <prefix>/lib/chord/plugins.
  // Normalised: loaded through an RPATH such as $ORIGIN/../../.. (the Python module), the
  // path holds '..' that parent_path() would only strip.
  const std::filesystem::path kernel =
      std::filesystem::path(boost::dll::this_line_location()).lexically_normal();
  return kernel.parent_path().parent_path() / CHORD_PLUGIN_SUBDIR;
}

}  // namespace chord
