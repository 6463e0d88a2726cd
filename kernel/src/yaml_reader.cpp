#include <chord/yaml_reader.hpp>

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>
#include <unordered_map>

namespace chord {
namespace {

SourceMark mark_of(const YAML::Node& node, const std::string& file) {
  const YAML::Mark m = node.Mark();
  if (m.is_null()) return SourceMark{file, 0, 0};
  return SourceMark{file, m.line + 1, m.column + 1};
}

Value convert(const YAML::Node& node, const std::string& file) {
  const SourceMark mark = mark_of(node, file);
  switch (node.Type()) {
    case YAML::NodeType::Null:
    case YAML::NodeType::Undefined:
      return Value::null(mark);
    case YAML::NodeType::Scalar:
      return Value::scalar(node.Scalar(), mark);
    case YAML::NodeType::Sequence: {
      std::vector<Value> items;
      items.reserve(node.size());
      for (const auto& item : node) items.push_back(convert(item, file));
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
          throw InputError(key_mark, "", "key '" + key + "' is given twice (first at line " +
                                             std::to_string(at->second) + ")");
        Value v = convert(kv.second, file);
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
    Value v = convert(root, name);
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
  std::stringstream ss;
  ss << in.rdbuf();
  return read_yaml_text(ss.str(), path);
}

}  // namespace chord
