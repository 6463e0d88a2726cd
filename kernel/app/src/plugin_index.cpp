#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <chord/app/plugin_index.hpp>
#include <chord/version.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace chord {
namespace {

constexpr const char* kHeader = "chord plugin index 1";
constexpr const char* kFileName = ".chord-plugin-index";

/// FNV-1a: a stable name for a folder's index in the user's cache.
std::string folder_key(const std::string& folder) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : folder) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

std::filesystem::path user_cache() {
  if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg == '/')
    return std::filesystem::path(xdg) / "chord";
  if (const char* home = std::getenv("HOME"); home && *home == '/')
    return std::filesystem::path(home) / ".cache" / "chord";
  return {};
}

bool same_file(const IndexedLibrary& a, const IndexedLibrary& b) {
  return a.path == b.path && a.size == b.size && a.mtime_ns == b.mtime_ns && a.inode == b.inode;
}

std::string library_line(const IndexedLibrary& l) {
  return "library\t" + std::to_string(l.size) + "\t" + std::to_string(l.mtime_ns) + "\t" +
         std::to_string(l.inode) + "\t" + l.path + "\n";
}

std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream is(line);
  while (std::getline(is, field, '\t')) out.push_back(field);
  if (!line.empty() && line.back() == '\t') out.emplace_back();
  return out;
}

std::optional<PluginIndex> parse(const std::string& text, const std::string& folder) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != kHeader) return std::nullopt;
  if (!std::getline(in, line) || line != std::string("abi\t") + CHORD_ABI_TAG) return std::nullopt;
  if (!std::getline(in, line) || line != "folder\t" + folder) return std::nullopt;
  PluginIndex index;
  index.folder = folder;
  bool ended = false;
  while (std::getline(in, line)) {
    const std::vector<std::string> f = fields(line);
    try {
      if (f.size() == 5 && f[0] == "library") {
        IndexedLibrary l;
        l.size = std::stoull(f[1]);
        l.mtime_ns = std::stoll(f[2]);
        l.inode = std::stoull(f[3]);
        l.path = f[4];
        index.libraries.push_back(std::move(l));
      } else if (f.size() == 5 && f[0] == "name" && !index.libraries.empty()) {
        const int kind = std::stoi(f[1]);
        if (kind < 0 || kind > static_cast<int>(PluginKind::object)) return std::nullopt;
        index.libraries.back().names.push_back(
            IndexedName{static_cast<PluginKind>(kind), f[2], f[3], f[4] == "1"});
      } else if (line == "end") {
        ended = true;
      } else {
        return std::nullopt;
      }
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  if (!ended) return std::nullopt;  // cut short
  return index;
}

bool writable_folder(const std::filesystem::path& folder) {
  return ::access(folder.c_str(), W_OK | X_OK) == 0;
}

}  // namespace

bool plugin_index_enabled() {
  const char* env = std::getenv("CHORD_PLUGIN_INDEX");
  return !(env && std::string(env) == "off");
}

std::vector<IndexedLibrary> folder_libraries(const std::filesystem::path& folder) {
  std::vector<IndexedLibrary> out;
  std::error_code ec;
  // The folder made canonical once: a library that is no symbolic link is then the folder
  // and its name (canonical() of each would read every link of the path again).
  const std::filesystem::path base = std::filesystem::canonical(folder, ec);
  if (ec) return out;
  for (const auto& entry : std::filesystem::directory_iterator(base, ec)) {
    if (entry.path().extension() != ".so") continue;
    struct stat st {};
    if (::stat(entry.path().c_str(), &st) != 0 || !S_ISREG(st.st_mode)) continue;
    IndexedLibrary l;
    std::error_code link_ec;
    l.path = entry.is_symlink(link_ec) || link_ec
                 ? std::filesystem::canonical(entry.path(), link_ec).string()
                 : (base / entry.path().filename()).string();
    if (link_ec) continue;
    l.size = static_cast<std::uintmax_t>(st.st_size);
    l.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    l.inode = static_cast<std::uint64_t>(st.st_ino);
    out.push_back(std::move(l));
  }
  std::sort(out.begin(), out.end(),
            [](const IndexedLibrary& a, const IndexedLibrary& b) { return a.path < b.path; });
  return out;
}

std::vector<std::filesystem::path> plugin_index_locations(const std::filesystem::path& folder) {
  std::error_code ec;
  const std::string canonical = std::filesystem::canonical(folder, ec).string();
  std::vector<std::filesystem::path> out{std::filesystem::path(canonical) / kFileName};
  if (const std::filesystem::path cache = user_cache(); !cache.empty())
    out.push_back(cache / ("plugin-index-" + folder_key(canonical)));
  return out;
}

std::optional<PluginIndex> read_plugin_index(const std::filesystem::path& folder,
                                             const std::vector<IndexedLibrary>& now) {
  std::error_code ec;
  const std::string canonical = std::filesystem::canonical(folder, ec).string();
  if (ec) return std::nullopt;
  for (const std::filesystem::path& location : plugin_index_locations(folder)) {
    std::ifstream in(location, std::ios::binary);
    if (!in) continue;
    std::ostringstream text;
    text << in.rdbuf();
    std::optional<PluginIndex> index = parse(text.str(), canonical);
    if (!index || index->libraries.size() != now.size()) continue;
    bool matches = true;
    for (std::size_t i = 0; i < now.size() && matches; ++i)
      matches = same_file(index->libraries[i], now[i]);
    if (matches) return index;
  }
  return std::nullopt;
}

bool write_plugin_index(const PluginIndex& index) {
  std::string text =
      std::string(kHeader) + "\nabi\t" + CHORD_ABI_TAG + "\nfolder\t" + index.folder + "\n";
  const auto printable = [](const std::string& s) {
    return s.find_first_of("\t\n\r") == std::string::npos;
  };
  if (!printable(index.folder)) return false;
  for (const IndexedLibrary& l : index.libraries) {
    if (!printable(l.path)) return false;
    text += library_line(l);
    for (const IndexedName& n : l.names) {
      if (!printable(n.name) || !printable(n.object_kind)) return false;
      text += "name\t" + std::to_string(static_cast<int>(n.kind)) + "\t" + n.object_kind + "\t" +
              n.name + "\t" + (n.is_default ? "1" : "0") + "\n";
    }
  }
  text += "end\n";
  const std::vector<std::filesystem::path> locations = plugin_index_locations(index.folder);
  for (std::size_t i = 0; i < locations.size(); ++i) {
    const std::filesystem::path& target = locations[i];
    std::error_code ec;
    if (i > 0) std::filesystem::create_directories(target.parent_path(), ec);
    if (!writable_folder(target.parent_path())) continue;
    // A temporary of this process renamed over the index: concurrent runs never read half.
    const std::filesystem::path tmp =
        target.string() + ".tmp." + std::to_string(static_cast<long>(::getpid()));
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << text;
      if (!out.flush()) {
        std::filesystem::remove(tmp, ec);
        continue;
      }
    }
    if (std::rename(tmp.c_str(), target.c_str()) == 0) return true;
    std::filesystem::remove(tmp, ec);
  }
  return false;
}

}  // namespace chord
