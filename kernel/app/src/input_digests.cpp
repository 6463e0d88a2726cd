#include <algorithm>
#include <chord/app/input_digests.hpp>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace chord {
namespace fs = std::filesystem;

std::string file_digest(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || fs::is_directory(path, ec)) return "missing";
  std::uint64_t h = 14695981039346656037ULL;  // FNV-1a, 64 bits
  std::uint64_t bytes = 0;
  char buffer[1 << 16];
  while (in) {
    in.read(buffer, sizeof buffer);
    const std::streamsize n = in.gcount();
    for (std::streamsize i = 0; i < n; ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ULL;
    }
    bytes += static_cast<std::uint64_t>(n);
  }
  char text[48];
  std::snprintf(text, sizeof text, "%llu:%016llx", static_cast<unsigned long long>(bytes),
                static_cast<unsigned long long>(h));
  return text;
}

std::vector<InputDigest> digests_of(std::vector<fs::path> paths) {
  std::set<std::string> unique;
  for (const fs::path& p : paths) {
    std::error_code ec;
    unique.insert(fs::absolute(p, ec).lexically_normal().string());
  }
  std::vector<InputDigest> out;
  for (const std::string& p : unique) out.push_back(InputDigest{p, file_digest(p)});
  return out;
}

std::vector<fs::path> run_input_paths(const Value& root, const std::string& file,
                                      const Registry& registry) {
  std::vector<fs::path> paths{file};
  const fs::path base = fs::path(file).parent_path();
  if (const Value* analysis = root.find("analysis"); analysis && analysis->is_map())
    if (const Value* curves = analysis->find("curves"); curves && curves->is_map())
      for (const auto& [name, curve] : curves->entries())
        if (const Value* f = curve.is_map() ? curve.find("file") : nullptr; f && f->is_scalar()) {
          fs::path p = f->text();
          paths.push_back(p.is_relative() ? base / p : p);
        }
  for (const RegistryEntry* e : registry.entries())
    if (!e->library.empty()) paths.emplace_back(e->library);
  return paths;
}

std::vector<InputDigest> run_inputs(const Value& root, const std::string& file,
                                    const Registry& registry) {
  return digests_of(run_input_paths(root, file, registry));
}

std::string changed_input(const std::vector<InputDigest>& recorded) {
  for (const InputDigest& d : recorded) {
    const std::string now = file_digest(d.path);
    if (now == d.digest) continue;
    return now == "missing" ? "'" + d.path + "' is missing" : "'" + d.path + "' changed";
  }
  return {};
}

std::string digests_text(const std::vector<InputDigest>& inputs) {
  std::string text;
  for (const InputDigest& d : inputs) text += d.digest + "\t" + d.path + "\n";
  return text;
}

std::vector<InputDigest> parse_digests(const std::string& text) {
  std::vector<InputDigest> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const auto tab = line.find('\t');
    if (tab == std::string::npos) return {};
    out.push_back(InputDigest{line.substr(tab + 1), line.substr(0, tab)});
  }
  return out;
}

}  // namespace chord
