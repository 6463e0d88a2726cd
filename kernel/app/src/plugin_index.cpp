#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chord/app/file_text.hpp>
#include <chord/app/plugin_index.hpp>
#include <chord/version.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string_view>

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

/// The tab-separated fields of a line (views into it; no streams: read at every start).
std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  while (true) {
    const std::size_t tab = line.find('\t');
    out.push_back(line.substr(0, tab));
    if (tab == std::string_view::npos) return out;
    line.remove_prefix(tab + 1);
  }
}

/// A whole decimal number (optionally negative), or nullopt.
template <typename Number>
std::optional<Number> number(std::string_view text) {
  Number n{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), n);
  if (error != std::errc() || end != text.data() + text.size() || text.empty()) return std::nullopt;
  return n;
}

std::optional<PluginIndex> parse(std::string_view text, const std::string& folder) {
  // Lines to their '\n'; a last line without one is cut short (no "end" after it).
  const auto next_line = [&text](std::string_view& line) {
    const std::size_t end = text.find('\n');
    if (end == std::string_view::npos) return false;
    line = text.substr(0, end);
    text.remove_prefix(end + 1);
    return true;
  };
  std::string_view line;
  if (!next_line(line) || line != kHeader) return std::nullopt;
  if (!next_line(line) || line != std::string("abi\t") + CHORD_ABI_TAG) return std::nullopt;
  if (!next_line(line) || line != "folder\t" + folder) return std::nullopt;
  PluginIndex index;
  index.folder = folder;
  bool ended = false;
  while (next_line(line)) {
    if (ended) return std::nullopt;  // nothing after "end"
    const std::vector<std::string_view> f = fields(line);
    if (f.size() == 5 && f[0] == "library") {
      const auto size = number<std::uintmax_t>(f[1]);
      const auto mtime = number<std::int64_t>(f[2]);
      const auto inode = number<std::uint64_t>(f[3]);
      if (!size || !mtime || !inode) return std::nullopt;
      index.libraries.push_back(IndexedLibrary{std::string(f[4]), *size, *mtime, *inode, {}});
    } else if (f.size() == 5 && f[0] == "name" && !index.libraries.empty()) {
      const auto kind = number<int>(f[1]);
      if (!kind || *kind < 0 || *kind > static_cast<int>(PluginKind::object)) return std::nullopt;
      index.libraries.back().names.push_back(IndexedName{
          static_cast<PluginKind>(*kind), std::string(f[2]), std::string(f[3]), f[4] == "1"});
    } else if (line == "end") {
      ended = true;
    } else {
      return std::nullopt;
    }
  }
  if (!ended || !text.empty()) return std::nullopt;  // cut short
  return index;
}

std::vector<std::filesystem::path> locations_of(const std::string& canonical) {
  std::vector<std::filesystem::path> out{std::filesystem::path(canonical) / kFileName};
  if (const std::filesystem::path cache = user_cache(); !cache.empty())
    out.push_back(cache / ("plugin-index-" + folder_key(canonical)));
  return out;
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
  std::error_code ec;
  const std::filesystem::path base = std::filesystem::canonical(folder, ec);
  if (ec) return {};
  return canonical_folder_libraries(base);
}

std::vector<IndexedLibrary> canonical_folder_libraries(const std::filesystem::path& base) {
  std::vector<IndexedLibrary> out;
  // Each library stat-ed by its name in the open folder (no walk of the whole path again,
  // about 1 us per folder of it here). The folder is canonical: a library that is no
  // symbolic link is then the folder and its name.
  DIR* folder = ::opendir(base.c_str());
  if (!folder) return out;
  const int fd = ::dirfd(folder);
  while (const dirent* entry = ::readdir(folder)) {
    const std::string_view name = entry->d_name;
    if (name.size() <= 3 || !name.ends_with(".so")) continue;  // as path::extension()
    struct stat st {};
    if (::fstatat(fd, entry->d_name, &st, 0) != 0 || !S_ISREG(st.st_mode)) continue;
    bool link = entry->d_type == DT_LNK;
    if (entry->d_type == DT_UNKNOWN) {
      struct stat own {};
      link = ::fstatat(fd, entry->d_name, &own, AT_SYMLINK_NOFOLLOW) != 0 || S_ISLNK(own.st_mode);
    }
    IndexedLibrary l;
    std::error_code link_ec;
    l.path = link ? std::filesystem::canonical(base / entry->d_name, link_ec).string()
                  : (base / entry->d_name).string();
    if (link_ec) continue;
    l.size = static_cast<std::uintmax_t>(st.st_size);
    l.mtime_ns = static_cast<std::int64_t>(st.st_mtim.tv_sec) * 1000000000 + st.st_mtim.tv_nsec;
    l.inode = static_cast<std::uint64_t>(st.st_ino);
    out.push_back(std::move(l));
  }
  ::closedir(folder);
  std::sort(out.begin(), out.end(),
            [](const IndexedLibrary& a, const IndexedLibrary& b) { return a.path < b.path; });
  return out;
}

std::vector<std::filesystem::path> plugin_index_locations(const std::filesystem::path& folder) {
  std::error_code ec;
  return locations_of(std::filesystem::canonical(folder, ec).string());
}

std::optional<PluginIndex> read_plugin_index(const std::filesystem::path& folder,
                                             const std::vector<IndexedLibrary>& now) {
  std::error_code ec;
  const std::string canonical = std::filesystem::canonical(folder, ec).string();
  if (ec) return std::nullopt;
  return read_canonical_plugin_index(canonical, now);
}

std::optional<PluginIndex> read_canonical_plugin_index(const std::string& canonical,
                                                       const std::vector<IndexedLibrary>& now) {
  for (const std::filesystem::path& location : locations_of(canonical)) {
    const std::optional<std::string> text = file_text(location);
    if (!text) continue;
    std::optional<PluginIndex> index = parse(*text, canonical);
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
