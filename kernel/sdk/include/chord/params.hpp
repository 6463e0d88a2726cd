#pragma once
/// \file params.hpp
/// Parameter schemas (MOOSE-style): every registered object declares the parameters it
/// takes, with type, default, whether required, allowed values and a description.
/// The kernel validates run-file entries against the schema and `chord describe` prints it.

#include <chord/value.hpp>
#include <optional>
#include <string>
#include <vector>

namespace chord {

enum class ParamType {
  real,
  integer,
  boolean,
  string,
  reals,         ///< list of reals
  integers,      ///< list of integers
  any,           ///< a structured value the object checks itself (maps, nested lists)
  material_ref,  ///< name of a material in `materials:` (checked by the kernel)
  section_ref,   ///< name of a section in `sections:` (checked by the kernel)
  node_ref,      ///< id of a node (checked by the kernel; such nodes may be orientation-only)
  curve_ref,     ///< name of a curve
  /// A nested object of a registered kind (ParamSpec::kind): {type: NAME, ...NAME's
  /// parameters}; the kernel checks the spec against NAME's schema, the plugin builds it
  /// through ElementContext::build (e.g. a material, or a curve of a plugin-defined kind).
  object,
  objects,     ///< a list of such nested objects
  object_map,  ///< a map key -> nested object (e.g. local freedom -> joint curve)
};

std::string to_string(ParamType type);
/// A registered kind as the engineer reads it: "joint_curve" -> "joint curve".
std::string display_kind(const std::string& kind);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  bool required = false;
  std::optional<std::string> default_text;  ///< default as it would be written in YAML
  std::string description;
  std::vector<std::string> allowed;  ///< allowed values for strings (empty = any)
  std::optional<double> min;         ///< inclusive bounds for numbers
  std::optional<double> max;
  bool min_exclusive = false;  ///< true: value must be > min (e.g. lengths, moduli)
  std::string kind;  ///< object, objects, object_map: the registered kind ("material", ...)
};

/// The declared parameters of one registered name.
class ParamSchema {
 public:
  ParamSchema& required(std::string name, ParamType type, std::string description);
  ParamSchema& optional(std::string name, ParamType type, std::string default_text,
                        std::string description);
  /// Optional without a default: absent unless given.
  ParamSchema& optional_no_default(std::string name, ParamType type, std::string description);
  /// Constraints on the last declared parameter.
  ParamSchema& allowed(std::vector<std::string> values);
  ParamSchema& positive();      ///< > 0
  ParamSchema& non_negative();  ///< >= 0
  ParamSchema& range(double lo, double hi);
  /// The registered kind of a nested-object parameter (object, objects, object_map).
  ParamSchema& of_kind(std::string kind);

  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;

 private:
  std::vector<ParamSpec> specs_;
};

/// A validated parameter set: every key is declared, every required key present,
/// defaults filled in. Accessors throw InputError naming the entity and source mark.
class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(std::string entity, SourceMark mark, std::vector<std::pair<std::string, Value>> values);

  bool has(const std::string& name) const;
  const Value& value(const std::string& name) const;
  double real(const std::string& name) const;
  long integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  std::vector<double> reals(const std::string& name) const;
  std::vector<long> integers(const std::string& name) const;

  /// The entity these parameters belong to, e.g. "element 7" or "section 'bar'".
  const std::string& entity() const { return entity_; }
  const SourceMark& mark() const { return mark_; }
  /// Mark of one parameter (or of the entity when absent).
  SourceMark mark(const std::string& name) const;
  /// Throw an InputError about parameter `name` of this entity.
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;

 private:
  std::string entity_;
  SourceMark mark_;
  std::vector<std::pair<std::string, Value>> values_;
};

/// Validate a map of run-file values against a schema. `ignored` keys are consumed by
/// the kernel (e.g. id, type, nodes) and not passed on. Unknown keys are rejected
/// with the nearest valid name.
ParamSet validate(const ParamSchema& schema, const std::string& entity, const Value& map,
                  const std::vector<std::string>& ignored = {});

/// The closest candidate by edit distance (empty when nothing is reasonably close).
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace chord
