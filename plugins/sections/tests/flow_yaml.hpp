#pragma once
/// \file flow_yaml.hpp
/// A reader of one-line YAML flow text ({key: value, ...}, [a, b], scalars) into chord::Value,
/// so that the sections' unit tests can write parameter sets the way run files do while
/// linking the SDK only (the YAML reader is the application's, kernel/app). Marks: line 1,
/// the column of each item, file "test.yaml".

#include <chord/errors.hpp>
#include <chord/value.hpp>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace sections_test {

class FlowYaml {
 public:
  explicit FlowYaml(std::string text) : s_(std::move(text)) {}

  chord::Value parse() {
    chord::Value v = value();
    skip();
    if (i_ != s_.size()) fail("trailing text");
    return v;
  }

 private:
  chord::SourceMark mark() const { return {"test.yaml", 1, static_cast<int>(i_) + 1}; }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("flow YAML, column " + std::to_string(i_ + 1) + ": " + what);
  }
  void skip() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n')) ++i_;
  }
  void expect(char c) {
    skip();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    ++i_;
  }
  std::string token(const std::string& stops) {
    skip();
    const std::size_t start = i_;
    while (i_ < s_.size() && stops.find(s_[i_]) == std::string::npos) ++i_;
    std::size_t end = i_;
    while (end > start && s_[end - 1] == ' ') --end;
    if (end == start) fail("empty item");
    return s_.substr(start, end - start);
  }
  chord::Value value() {
    skip();
    if (i_ >= s_.size()) fail("unexpected end");
    const chord::SourceMark m = mark();
    if (s_[i_] == '{') {
      ++i_;
      std::vector<std::pair<std::string, chord::Value>> entries;
      std::vector<chord::SourceMark> keys;
      skip();
      if (s_[i_] == '}') {
        ++i_;
        return chord::Value::map({}, m);
      }
      for (;;) {
        skip();
        keys.push_back(mark());
        const std::string key = token(":");
        expect(':');
        entries.emplace_back(key, value());
        skip();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        expect('}');
        return chord::Value::map(std::move(entries), m, std::move(keys));
      }
    }
    if (s_[i_] == '[') {
      ++i_;
      std::vector<chord::Value> items;
      skip();
      if (s_[i_] == ']') {
        ++i_;
        return chord::Value::sequence({}, m);
      }
      for (;;) {
        items.push_back(value());
        skip();
        if (i_ < s_.size() && s_[i_] == ',') {
          ++i_;
          continue;
        }
        expect(']');
        return chord::Value::sequence(std::move(items), m);
      }
    }
    return chord::Value::scalar(token(",]}"), m);
  }

  std::string s_;
  std::size_t i_ = 0;
};

/// The Value of one line of flow YAML.
inline chord::Value flow_yaml(const std::string& text) { return FlowYaml(text).parse(); }

}  // namespace sections_test
