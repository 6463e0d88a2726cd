#include <dlfcn.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>

#include <algorithm>
#include <chord/app/plain_yaml_scanner.hpp>
#include <chord/app/yaml_cpp_parser.hpp>
#include <chord/app/yaml_reader.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace chord {
namespace {

// The Value tree is built from yaml-cpp's parser events (issue 20, defect 7): no YAML::Node
// tree is built first (it took about 100 bytes per byte of file), values are counted as they
// come, and a file with aliases is counted once without building anything before it is
// read, so the limits hold before the memory is spent.

SourceMark mark_at(const YAML::Mark& m, const std::string& file) {
  if (m.is_null()) return SourceMark{file, 0, 0};
  return SourceMark{file, m.line + 1, m.column + 1};
}

std::string too_many() {
  return "more than " + std::to_string(max_run_file_values) +
         " values (with YAML aliases expanded): too large a run file (docs/robustness.md)";
}

/// Builds the Value tree from parser events (or, with `build` false, only counts the values
/// with aliases expanded). Map keys are plain scalars given once each; merge keys are
/// refused by name.
class ValueBuilder : public YAML::EventHandler {
 public:
  ValueBuilder(std::string file, bool build) : file_(std::move(file)), build_(build) {}

  std::optional<Value> root;

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    add(Value::null(mark_at(mark, file_)), 1, anchor, true);
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                const std::string& text) override {
    add(Value::scalar(text, mark_at(mark, file_)), 1, anchor, false);
  }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const auto size = sizes_.find(anchor);
    if (size == sizes_.end())
      throw InputError(mark_at(mark, file_), "",
                       "an alias of an anchor that is not complete yet (an anchor cannot "
                       "contain an alias of itself)");
    if (!build_) {
      const auto text = anchor_texts_.find(anchor);
      add(Value::null(mark_at(mark, file_)), size->second, 0, false,
          text == anchor_texts_.end() ? nullptr : &text->second);
      return;
    }
    const Value& v = anchors_.at(anchor);
    add(v, size->second, 0, false);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(Value::Kind::sequence, mark, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(Value::Kind::map, mark, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  struct Open {
    Value::Kind kind;
    SourceMark mark;
    YAML::anchor_t anchor;
    long values_before;
    std::vector<Value> items;
    std::vector<std::pair<std::string, Value>> entries;
    std::vector<SourceMark> key_marks;
    std::unordered_map<std::string, int> first_line;  // big maps (nodes) stay linear
    bool have_key = false;
    std::string key;
    SourceMark key_mark;
  };

  void open(Value::Kind kind, const YAML::Mark& mark, YAML::anchor_t anchor) {
    if (!stack_.empty() && stack_.back().kind == Value::Kind::map && !stack_.back().have_key)
      throw InputError(mark_at(mark, file_), "", "map keys must be plain names");
    stack_.push_back(
        Open{kind, mark_at(mark, file_), anchor, values_, {}, {}, {}, {}, false, {}, {}});
  }

  void close() {
    Open o = std::move(stack_.back());
    stack_.pop_back();
    const long size = values_ - o.values_before + 1;
    if (!build_) {
      add(Value::null(o.mark), size, o.anchor, false, nullptr, 1);
      return;
    }
    Value v = o.kind == Value::Kind::sequence
                  ? Value::sequence(std::move(o.items), o.mark)
                  : Value::map(std::move(o.entries), o.mark, std::move(o.key_marks));
    add(std::move(v), size, o.anchor, false, nullptr, 1);  // its values are counted already
  }

  /// A complete value of `size` values (aliases expanded) into the collection being built;
  /// `increment` of them are new (-1: all; a closed collection's own values came before).
  /// `key_text`: in counting mode, the text of an aliased scalar used as a key.
  void add(Value v, long size, YAML::anchor_t anchor, bool is_null,
           const std::string* key_text = nullptr, long increment = -1) {
    if (anchor != 0) {
      sizes_[anchor] = size;
      if (build_)
        anchors_[anchor] = v;
      else if (v.is_scalar())
        anchor_texts_[anchor] = v.text();
    }
    if (!stack_.empty() && stack_.back().kind == Value::Kind::map && !stack_.back().have_key) {
      key(std::move(v), is_null, key_text);
      return;
    }
    values_ += increment < 0 ? size : increment;
    if (values_ > max_run_file_values) throw InputError(v.mark(), "", too_many());
    if (stack_.empty()) {
      if (build_) root = std::move(v);
      return;
    }
    Open& o = stack_.back();
    if (!build_) {
      o.have_key = false;
      return;
    }
    if (o.kind == Value::Kind::sequence) {
      o.items.push_back(std::move(v));
      return;
    }
    if (v.is_null()) v = Value::null(o.key_mark);  // an empty value is placed at its key
    o.entries.emplace_back(std::move(o.key), std::move(v));
    o.key_marks.push_back(o.key_mark);
    o.have_key = false;
  }

  void key(Value v, bool is_null, const std::string* key_text) {
    Open& o = stack_.back();
    if (is_null || !(v.is_scalar() || key_text))
      throw InputError(v.mark(), "", "map keys must be plain names");
    std::string text = key_text ? *key_text : v.text();
    if (text == "<<")
      throw InputError(v.mark(), "",
                       "merge keys ('<<: *anchor') are not supported: write the keys out, or "
                       "give the whole map as an alias");
    if (const auto [at, fresh] = o.first_line.emplace(text, v.mark().line); !fresh)
      throw InputError(
          v.mark(), "",
          "key '" + text + "' is given twice (first at line " + std::to_string(at->second) + ")");
    o.key = std::move(text);
    o.key_mark = v.mark();
    o.have_key = true;
  }

  std::string file_;
  bool build_;
  std::vector<Open> stack_;
  std::unordered_map<YAML::anchor_t, Value> anchors_;
  std::unordered_map<YAML::anchor_t, long> sizes_;
  std::unordered_map<YAML::anchor_t, std::string> anchor_texts_;
  long values_ = 0;
};

/// Stops the parser at the start of a second document.
class SecondDocument : public YAML::EventHandler {
 public:
  struct Found {
    YAML::Mark mark;
  };
  void OnDocumentStart(const YAML::Mark& mark) override { throw Found{mark}; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

/// Where this code is: libchord_app.so, beside libchord_yaml_parser.so, or the `chord`
/// executable (which holds the application itself), in bin/ beside lib/.
const char kThisCode = 0;

/// yaml-cpp's parser (yaml_cpp_parser.hpp), loaded the first time a text needs it; later
/// calls find it loaded (dlopen counts, the library stays for the process).
YamlCppParse* yaml_cpp_parser() {
  Dl_info info{};
  if (!::dladdr(&kThisCode, &info) || !info.dli_fname)
    throw std::runtime_error("cannot find the folder of chord's libraries for the YAML parser");
  const std::filesystem::path folder = std::filesystem::path(info.dli_fname).parent_path();
  std::filesystem::path library = folder / yaml_cpp_parser_library;
  std::error_code ec;
  if (!std::filesystem::exists(library, ec))
    library = folder.parent_path() / CHORD_LIBDIR / yaml_cpp_parser_library;
  void* handle = ::dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* reason = ::dlerror();
    throw std::runtime_error("cannot load the full YAML parser " + library.string() + ": " +
                             (reason ? reason : "unknown reason"));
  }
  void* symbol = ::dlsym(handle, yaml_cpp_parse_symbol);
  if (!symbol) throw std::runtime_error(library.string() + " has no " + yaml_cpp_parse_symbol);
  return reinterpret_cast<YamlCppParse*>(symbol);
}

/// The place of the first byte that is not UTF-8 (0 line when the text is UTF-8).
SourceMark first_non_utf8(const std::string& text, const std::string& name, unsigned& byte) {
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    std::size_t length = c < 0x80           ? 1
                         : (c >> 5) == 0x6  ? 2
                         : (c >> 4) == 0xe  ? 3
                         : (c >> 3) == 0x1e ? 4
                                            : 0;
    bool ok = length > 0 && i + length <= text.size() && !(length == 2 && c < 0xc2);
    for (std::size_t k = 1; ok && k < length; ++k)
      ok = (static_cast<unsigned char>(text[i + k]) & 0xc0) == 0x80;
    if (ok && length == 3) {  // no overlong forms, no surrogates
      const auto d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xe0 && d < 0xa0) && !(c == 0xed && d >= 0xa0);
    }
    if (ok && length == 4) {
      const auto d = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xf0 && d < 0x90) && !(c == 0xf4 && d >= 0x90) && c <= 0xf4;
    }
    if (!ok) {
      byte = c;
      return SourceMark{name, line, column};
    }
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += length;
  }
  return SourceMark{name, 0, 0};
}

void require_utf8(const std::string& text, const std::string& name) {
  unsigned byte = 0;
  if (const SourceMark bad = first_non_utf8(text, name, byte); bad.line > 0) {
    char code[8];
    std::snprintf(code, sizeof code, "0x%02X", byte);
    throw InputError(bad, "",
                     std::string("not UTF-8 text (byte ") + code +
                         "): save the run file as UTF-8 (a Latin-1 accent, for example, is "
                         "two bytes in UTF-8)");
  }
}

/// The tree as yaml-cpp's parser gives it (after require_utf8).
Value parse_with_yaml_cpp(const std::string& text, const std::string& name) {
  YamlCppParse* const parse = yaml_cpp_parser();
  // Aliases can stand for far more values than the file holds: count first, build after.
  if (text.find('*') != std::string::npos) {
    ValueBuilder counter(name, false);
    YAML::EventHandler* const handlers[] = {&counter};
    parse(text, name, handlers, 1);
  }
  ValueBuilder builder(name, true);
  SecondDocument second;
  YAML::EventHandler* const handlers[] = {&builder, &second};
  try {
    parse(text, name, handlers, 2);
  } catch (const SecondDocument::Found& found) {
    throw InputError(mark_at(found.mark, name), "",
                     "a second YAML document ('---'): a run file is one document");
  }
  if (!builder.root || !builder.root->is_map())
    throw InputError(SourceMark{name, 1, 1}, "", "a run file must be a YAML map of sections");
  return std::move(*builder.root);
}

}  // namespace

Value read_yaml_text(const std::string& text, const std::string& name) {
  require_utf8(text, name);
  // Plain run files (issue 23) are read by the fast scanner, which gives yaml-cpp's events.
  // Anything else, and any error (a duplicate key, too many values), is left to yaml-cpp
  // from the start, so that messages and their places are the full parser's.
  try {
    ValueBuilder builder(name, true);
    if (scan_plain_yaml(text, builder) && builder.root && builder.root->is_map())
      return std::move(*builder.root);
  } catch (const InputError&) {
  }
  return parse_with_yaml_cpp(text, name);
}

Value read_yaml_text_full_parser(const std::string& text, const std::string& name) {
  require_utf8(text, name);
  return parse_with_yaml_cpp(text, name);
}

Value read_yaml_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(SourceMark{path, 0, 0}, "", "is a folder, not a run file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceMark{path, 0, 0}, "", "cannot open the file");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > static_cast<std::uintmax_t>(max_run_file_bytes))
    throw InputError(SourceMark{path, 0, 0}, "",
                     "the file has " + std::to_string(bytes) + " bytes, more than the limit of " +
                         std::to_string(max_run_file_bytes) + " (docs/robustness.md)");
  std::string text;
  if (!ec) text.reserve(static_cast<std::size_t>(bytes));
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  return read_yaml_text(text, path);
}

}  // namespace chord
