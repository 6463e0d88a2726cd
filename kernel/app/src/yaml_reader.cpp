#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chord/app/yaml_reader.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

namespace chord {
namespace {

SourceMark mark_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return SourceMark{file, 0, 0};
  return SourceMark{file, m.line + 1, m.column + 1};
}

/// Values in the tree with aliases expanded, counted without expanding them: an alias is the
/// same node as its anchor, so it has the anchor's mark and its size is looked up (without
/// this, a few lines of aliases of aliases stand for billions of values). Only collections
/// of at least kRemembered values are remembered (a big file stays cheap; a smaller one is
/// recounted, at most kRemembered per reference). Saturates above max_run_file_values.
long expanded_size(const YAML::Node& node, std::map<std::pair<int, int>, long>& sizes) {
  constexpr long kRemembered = 64;
  if (!node.IsSequence() && !node.IsMap()) return 1;
  const YAML::Mark m = node.Mark();
  const std::pair<int, int> key{m.line, m.column};
  if (!m.is_null())
    if (const auto it = sizes.find(key); it != sizes.end()) return it->second;
  long size = 1;
  if (node.IsSequence()) {
    for (const auto& item : node)
      size = std::min(size + expanded_size(item, sizes), max_run_file_values + 1);
  } else {
    for (const auto& kv : node)
      size = std::min(size + expanded_size(kv.second, sizes), max_run_file_values + 1);
  }
  if (!m.is_null() && size >= kRemembered) sizes.emplace(key, size);
  return size;
}

Value convert(const YAML::Node& node, const std::string& file, long& values) {
  const SourceMark mark = mark_of(node, file);
  if (++values > max_run_file_values)
    throw InputError(mark, "",
                     "more than " + std::to_string(max_run_file_values) +
                         " values (with YAML aliases expanded): too large a run file");
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return Value::null(mark);
    case YAML::NodeType::Scalar:
      return Value::scalar(node.Scalar(), mark);
    case YAML::NodeType::Sequence: {
      std::vector<Value> items;
      items.reserve(node.size());
      for (const auto& item : node) items.push_back(convert(item, file, values));
      return Value::sequence(std::move(items), mark);
    }
    case YAML::NodeType::Map: {
      std::vector<std::pair<std::string, Value>> entries;
      std::vector<SourceMark> key_marks;
      std::unordered_map<std::string, int> first_line;  // big maps (nodes) stay linear
      for (const auto& kv : node) {
        const SourceMark key_mark = mark_of(kv.first, file);
        if (!kv.first.IsScalar()) throw InputError(key_mark, "", "map keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (const auto [at, fresh] = first_line.emplace(key, key_mark.line); !fresh)
          throw InputError(key_mark, "",
                           "key '" + key + "' is given twice (first at line " +
                               std::to_string(at->second) + ")");
        Value v = convert(kv.second, file, values);
        if (v.is_null()) v = Value::null(key_mark);  // an empty value is placed at its key
        entries.emplace_back(key, std::move(v));
        key_marks.push_back(key_mark);
      }
      return Value::map(std::move(entries), mark, std::move(key_marks));
    }
  }
  return Value();
}

}  // namespace

Value read_yaml_text(const std::string& text, const std::string& name) {
  try {
    const YAML::Node root = YAML::Load(text);
    std::map<std::pair<int, int>, long> sizes;
    if (expanded_size(root, sizes) > max_run_file_values)
      throw InputError(SourceMark{name, 1, 1}, "",
                       "more than " + std::to_string(max_run_file_values) +
                           " values (with YAML aliases expanded): too large a run file");
    long values = 0;
    Value v = convert(root, name, values);
    if (!v.is_map())
      throw InputError(SourceMark{name, 1, 1}, "", "a run file must be a YAML map of sections");
    return v;
  } catch (const YAML::Exception& e) {
    throw InputError(SourceMark{name, e.mark.line + 1, e.mark.column + 1}, "",
                     "YAML syntax: " + e.msg);
  }
}

Value read_yaml_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceMark{path, 0, 0}, "", "cannot open the file");
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > static_cast<std::uintmax_t>(max_run_file_bytes))
    throw InputError(SourceMark{path, 0, 0}, "",
                     "the file has " + std::to_string(bytes) + " bytes, more than the limit of " +
                         std::to_string(max_run_file_bytes) + " (docs/robustness.md)");
  std::stringstream ss;
  ss << in.rdbuf();
  return read_yaml_text(ss.str(), path);
}

}  // namespace chord
