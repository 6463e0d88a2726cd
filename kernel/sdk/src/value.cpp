#include <cerrno>
#include <chord/value.hpp>
#include <cmath>
#include <cstdlib>

namespace chord {

Value Value::null(SourceMark mark) {
  Value v;
  v.mark_ = std::move(mark);
  return v;
}

Value Value::scalar(std::string text, SourceMark mark) {
  Value v;
  v.kind_ = Kind::scalar;
  v.text_ = std::move(text);
  v.mark_ = std::move(mark);
  return v;
}

Value Value::sequence(std::vector<Value> items, SourceMark mark) {
  Value v;
  v.kind_ = Kind::sequence;
  v.items_ = std::move(items);
  v.mark_ = std::move(mark);
  return v;
}

Value Value::map(std::vector<std::pair<std::string, Value>> entries, SourceMark mark,
                 std::vector<SourceMark> key_marks) {
  Value v;
  v.kind_ = Kind::map;
  v.entries_ = std::move(entries);
  v.key_marks_ = std::move(key_marks);
  v.mark_ = std::move(mark);
  return v;
}

double Value::as_real(const std::string& entity) const {
  if (kind_ != Kind::scalar)
    throw InputError(mark_, entity, "expected a number, found " + render());
  const char* begin = text_.c_str();
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || errno == ERANGE || !std::isfinite(x))
    throw InputError(mark_, entity, "expected a finite number, found '" + text_ + "'");
  return x;
}

long Value::as_integer(const std::string& entity) const {
  if (kind_ != Kind::scalar)
    throw InputError(mark_, entity, "expected an integer, found " + render());
  const char* begin = text_.c_str();
  char* end = nullptr;
  errno = 0;
  const long x = std::strtol(begin, &end, 10);
  if (end == begin || *end != '\0' || errno == ERANGE)
    throw InputError(mark_, entity, "expected an integer, found '" + text_ + "'");
  return x;
}

bool Value::as_boolean(const std::string& entity) const {
  if (kind_ == Kind::scalar) {
    if (text_ == "true" || text_ == "True" || text_ == "yes" || text_ == "on") return true;
    if (text_ == "false" || text_ == "False" || text_ == "no" || text_ == "off") return false;
  }
  throw InputError(mark_, entity, "expected true or false, found " + render());
}

const std::string& Value::as_string(const std::string& entity) const {
  if (kind_ != Kind::scalar) throw InputError(mark_, entity, "expected a name, found " + render());
  return text_;
}

std::vector<double> Value::as_reals(const std::string& entity) const {
  if (kind_ == Kind::scalar) return {as_real(entity)};
  if (kind_ != Kind::sequence)
    throw InputError(mark_, entity, "expected a list of numbers, found " + render());
  std::vector<double> out;
  out.reserve(items_.size());
  for (const Value& item : items_) out.push_back(item.as_real(entity));
  return out;
}

std::vector<long> Value::as_integers(const std::string& entity) const {
  if (kind_ == Kind::scalar) return {as_integer(entity)};
  if (kind_ != Kind::sequence)
    throw InputError(mark_, entity, "expected a list of integers, found " + render());
  std::vector<long> out;
  out.reserve(items_.size());
  for (const Value& item : items_) out.push_back(item.as_integer(entity));
  return out;
}

const Value* Value::find(const std::string& key) const {
  for (const auto& [k, v] : entries_)
    if (k == key) return &v;
  return nullptr;
}

SourceMark Value::key_mark(const std::string& key) const {
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].first == key)
      return i < key_marks_.size() ? key_marks_[i] : entries_[i].second.mark();
  return mark_;
}

std::string Value::render() const {
  switch (kind_) {
    case Kind::null:
      return "nothing";
    case Kind::scalar:
      return "'" + text_ + "'";
    case Kind::sequence: {
      std::string s = "[";
      for (std::size_t i = 0; i < items_.size(); ++i) {
        if (i) s += ", ";
        if (s.size() > 60) return s + "...]";
        s += items_[i].kind_ == Kind::scalar ? items_[i].text_ : items_[i].render();
      }
      return s + "]";
    }
    case Kind::map: {
      std::string s = "{";
      for (std::size_t i = 0; i < entries_.size(); ++i) {
        if (i) s += ", ";
        if (s.size() > 60) return s + "...}";
        s += entries_[i].first + ": " + entries_[i].second.render();
      }
      return s + "}";
    }
  }
  return {};
}

}  // namespace chord
