#pragma once
/// \file value.hpp
/// A run-file value with its source mark: the kernel's YAML-free view of parameters,
/// so plugins never depend on the YAML library.

#include <chord/errors.hpp>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace chord {

class Value {
 public:
  enum class Kind { null, scalar, sequence, map };

  Value() = default;
  static Value null(SourceMark mark);
  static Value scalar(std::string text, SourceMark mark);
  static Value sequence(std::vector<Value> items, SourceMark mark);
  static Value map(std::vector<std::pair<std::string, Value>> entries, SourceMark mark,
                   std::vector<SourceMark> key_marks = {});

  Kind kind() const { return kind_; }
  bool is_null() const { return kind_ == Kind::null; }
  bool is_scalar() const { return kind_ == Kind::scalar; }
  bool is_sequence() const { return kind_ == Kind::sequence; }
  bool is_map() const { return kind_ == Kind::map; }
  const SourceMark& mark() const { return mark_; }

  /// Scalar text as written.
  const std::string& text() const { return text_; }
  /// Converters; each throws InputError naming `entity` when the value is not of that form.
  double as_real(const std::string& entity) const;
  long as_integer(const std::string& entity) const;
  bool as_boolean(const std::string& entity) const;
  const std::string& as_string(const std::string& entity) const;
  std::vector<double> as_reals(const std::string& entity) const;
  std::vector<long> as_integers(const std::string& entity) const;

  const std::vector<Value>& items() const { return items_; }
  /// Map entries in file order.
  const std::vector<std::pair<std::string, Value>>& entries() const { return entries_; }
  /// Map lookup; nullptr when absent.
  const Value* find(const std::string& key) const;
  /// Where a map key is written (the value's mark when unknown).
  SourceMark key_mark(const std::string& key) const;

  /// Short YAML-like rendering for messages and `describe`.
  std::string render() const;

 private:
  Kind kind_ = Kind::null;
  std::string text_;
  std::vector<Value> items_;
  std::vector<std::pair<std::string, Value>> entries_;
  std::vector<SourceMark> key_marks_;
  SourceMark mark_;
};

}  // namespace chord
