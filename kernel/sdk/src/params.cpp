#include <algorithm>
#include <chord/params.hpp>
#include <sstream>

namespace chord {

std::string to_string(ParamType type) {
  switch (type) {
    case ParamType::real:
      return "real";
    case ParamType::integer:
      return "integer";
    case ParamType::boolean:
      return "boolean";
    case ParamType::string:
      return "name";
    case ParamType::reals:
      return "list of reals";
    case ParamType::integers:
      return "list of integers";
    case ParamType::any:
      return "structured value";
    case ParamType::material_ref:
      return "material name";
    case ParamType::section_ref:
      return "section name";
    case ParamType::node_ref:
      return "node id";
    case ParamType::curve_ref:
      return "curve name";
    case ParamType::object:
      return "nested object";
    case ParamType::objects:
      return "list of nested objects";
    case ParamType::object_map:
      return "map of nested objects";
  }
  return "?";
}

std::string display_kind(const std::string& kind) {
  std::string text = kind;
  std::replace(text.begin(), text.end(), '_', ' ');
  return text;
}

ParamSchema& ParamSchema::of_kind(std::string kind) {
  specs_.back().kind = std::move(kind);
  return *this;
}

ParamSchema& ParamSchema::required(std::string name, ParamType type, std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.required = true;
  spec.description = std::move(description);
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::optional(std::string name, ParamType type, std::string default_text,
                                   std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.default_text = std::move(default_text);
  spec.description = std::move(description);
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::optional_no_default(std::string name, ParamType type,
                                              std::string description) {
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.description = std::move(description);
  specs_.push_back(std::move(spec));
  return *this;
}

ParamSchema& ParamSchema::allowed(std::vector<std::string> values) {
  specs_.back().allowed = std::move(values);
  return *this;
}

ParamSchema& ParamSchema::positive() {
  specs_.back().min = 0.0;
  specs_.back().min_exclusive = true;
  return *this;
}

ParamSchema& ParamSchema::non_negative() {
  specs_.back().min = 0.0;
  specs_.back().min_exclusive = false;
  return *this;
}

ParamSchema& ParamSchema::range(double lo, double hi) {
  specs_.back().min = lo;
  specs_.back().max = hi;
  specs_.back().min_exclusive = false;
  return *this;
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const ParamSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

// ---------------------------------------------------------------------------------------

ParamSet::ParamSet(std::string entity, SourceMark mark,
                   std::vector<std::pair<std::string, Value>> values)
    : entity_(std::move(entity)), mark_(std::move(mark)), values_(std::move(values)) {}

bool ParamSet::has(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return true;
  return false;
}

const Value& ParamSet::value(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name) return v;
  throw InputError(mark_, entity_, "parameter '" + name + "' is required but not given");
}

double ParamSet::real(const std::string& name) const { return value(name).as_real(entity_); }
long ParamSet::integer(const std::string& name) const { return value(name).as_integer(entity_); }
bool ParamSet::boolean(const std::string& name) const { return value(name).as_boolean(entity_); }
const std::string& ParamSet::string(const std::string& name) const {
  return value(name).as_string(entity_);
}
std::vector<double> ParamSet::reals(const std::string& name) const {
  return value(name).as_reals(entity_);
}
std::vector<long> ParamSet::integers(const std::string& name) const {
  return value(name).as_integers(entity_);
}

SourceMark ParamSet::mark(const std::string& name) const {
  for (const auto& [k, v] : values_)
    if (k == name && v.mark().line > 0) return v.mark();
  return mark_;
}

void ParamSet::fail(const std::string& name, const std::string& message) const {
  throw InputError(mark(name), entity_, name.empty() ? message : "'" + name + "': " + message);
}

// ---------------------------------------------------------------------------------------

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = up;
    }
  }
  return row[b.size()];
}

/// A default as written ("0.3", "[1, 2]") turned into a Value.
Value default_value(const std::string& text) {
  SourceMark none;
  if (!text.empty() && text.front() == '[') {
    std::vector<Value> items;
    std::string inner = text.substr(1, text.size() >= 2 ? text.size() - 2 : 0);
    std::stringstream ss(inner);
    std::string item;
    while (std::getline(ss, item, ',')) {
      item.erase(0, item.find_first_not_of(' '));
      item.erase(item.find_last_not_of(' ') + 1);
      if (!item.empty()) items.push_back(Value::scalar(item, none));
    }
    return Value::sequence(std::move(items), none);
  }
  return Value::scalar(text, none);
}

void check_bounds(const ParamSpec& spec, double x, const Value& v, const std::string& entity) {
  if (spec.min) {
    if (spec.min_exclusive ? !(x > *spec.min) : !(x >= *spec.min)) {
      std::ostringstream os;
      os << "'" << spec.name << "' must be " << (spec.min_exclusive ? "> " : ">= ") << *spec.min
         << ", found " << v.text();
      throw InputError(v.mark(), entity, os.str());
    }
  }
  if (spec.max && !(x <= *spec.max)) {
    std::ostringstream os;
    os << "'" << spec.name << "' must be <= " << *spec.max << ", found " << v.text();
    throw InputError(v.mark(), entity, os.str());
  }
}

/// A nested object's spec is a map with a type (its own keys are checked by the builder).
void check_object_spec(const ParamSpec& spec, const Value& v, const std::string& where,
                       const std::string& entity) {
  if (!v.is_map())
    throw InputError(v.mark(), entity,
                     "'" + where + "' must be a " + display_kind(spec.kind) +
                         " {type: ..., parameters}, found " + v.render());
}

void check_type(const ParamSpec& spec, const Value& v, const std::string& entity) {
  const std::string what = entity + " '" + spec.name + "'";  // type errors name the key
  switch (spec.type) {
    case ParamType::real:
      check_bounds(spec, v.as_real(what), v, entity);
      break;
    case ParamType::integer:
    case ParamType::node_ref:
      check_bounds(spec, static_cast<double>(v.as_integer(what)), v, entity);
      break;
    case ParamType::boolean:
      v.as_boolean(what);
      break;
    case ParamType::string:
    case ParamType::material_ref:
    case ParamType::section_ref:
    case ParamType::curve_ref: {
      const std::string& s = v.as_string(what);
      if (!spec.allowed.empty() &&
          std::find(spec.allowed.begin(), spec.allowed.end(), s) == spec.allowed.end()) {
        std::string list;
        for (const auto& a : spec.allowed) list += (list.empty() ? "" : ", ") + a;
        std::string hint = nearest_name(s, spec.allowed);
        throw InputError(v.mark(), entity,
                         "'" + spec.name + "' is '" + s + "', which is not one of: " + list +
                             (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      break;
    }
    case ParamType::reals:
      if (v.is_sequence())
        for (const Value& item : v.items()) check_bounds(spec, item.as_real(what), item, entity);
      else
        throw InputError(v.mark(), entity,
                         "'" + spec.name + "' must be a list of numbers, found " + v.render());
      break;
    case ParamType::integers:
      if (v.is_sequence())
        for (const Value& item : v.items())
          check_bounds(spec, static_cast<double>(item.as_integer(what)), item, entity);
      else
        throw InputError(v.mark(), entity,
                         "'" + spec.name + "' must be a list of integers, found " + v.render());
      break;
    case ParamType::object:
      // Each object's own schema is checked by the model builder (it knows the registry).
      check_object_spec(spec, v, spec.name, entity);
      break;
    case ParamType::objects:
      if (!v.is_sequence())
        throw InputError(v.mark(), entity,
                         "'" + spec.name + "' must be a list of " + display_kind(spec.kind) +
                             " specs [{type: ..., parameters}, ...], found " + v.render());
      for (std::size_t i = 0; i < v.items().size(); ++i)
        check_object_spec(spec, v.items()[i], spec.name + "[" + std::to_string(i) + "]", entity);
      break;
    case ParamType::object_map:
      if (!v.is_map())
        throw InputError(v.mark(), entity,
                         "'" + spec.name + "' must be a map of keys to " + display_kind(spec.kind) +
                             " specs, e.g. {rz: {type: ..., "
                             "parameters}}, found " +
                             v.render());
      for (const auto& [key, item] : v.entries())
        check_object_spec(spec, item, spec.name + "." + key, entity);
      break;
    case ParamType::any:
      break;
  }
}

}  // namespace

std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::string::npos;
  for (const std::string& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  // "Reasonably close": at most a third of the word's letters wrong (and at least 1 allowed).
  const std::size_t limit = std::max<std::size_t>(2, (word.size() + 2) / 3);
  return best_distance <= limit ? best : std::string();
}

ParamSet validate(const ParamSchema& schema, const std::string& entity, const Value& map,
                  const std::vector<std::string>& ignored) {
  if (!map.is_map())
    throw InputError(map.mark(), entity, "expected a map of parameters, found " + map.render());
  std::vector<std::pair<std::string, Value>> values;
  for (const auto& [key, v] : map.entries()) {
    if (std::find(ignored.begin(), ignored.end(), key) != ignored.end()) continue;
    const ParamSpec* spec = schema.find(key);
    if (!spec) {
      std::vector<std::string> names = ignored;
      for (const ParamSpec& s : schema.specs()) names.push_back(s.name);
      const std::string hint = nearest_name(key, names);
      std::string valid;
      for (const ParamSpec& s : schema.specs()) valid += (valid.empty() ? "" : ", ") + s.name;
      throw InputError(map.key_mark(key), entity,
                       "unknown key '" + key + "'" +
                           (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                           "; valid keys: " + valid);
    }
    if (v.is_null()) throw InputError(v.mark(), entity, "'" + key + "' is given without a value");
    check_type(*spec, v, entity);
    values.emplace_back(key, v);
  }
  for (const ParamSpec& spec : schema.specs()) {
    const bool given = std::any_of(values.begin(), values.end(),
                                   [&](const auto& kv) { return kv.first == spec.name; });
    if (given) continue;
    if (spec.required)
      throw InputError(
          map.mark(), entity,
          "required parameter '" + spec.name + "' (" + spec.description + ") is missing");
    if (spec.default_text) values.emplace_back(spec.name, default_value(*spec.default_text));
  }
  return ParamSet(entity, map.mark(), std::move(values));
}

}  // namespace chord
