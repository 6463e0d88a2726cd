#include <chord/app/describe.hpp>
#include <chord/app/run_settings.hpp>
#include <iomanip>
#include <sstream>
#include <utility>
#include <vector>

namespace chord {
namespace {

/// The type of a parameter; for nested objects with their kind.
std::string type_text(const ParamSpec& s) {
  return s.kind.empty() ? to_string(s.type) : to_string(s.type) + " (" + display_kind(s.kind) + ")";
}
}  // namespace

void describe_schema(std::ostream& out, const ParamSchema& schema) {
  if (schema.specs().empty()) {
    out << "  (no parameters)\n";
    return;
  }
  for (const ParamSpec& s : schema.specs()) {
    out << "  " << std::left << std::setw(24) << s.name << " " << type_text(s);
    if (s.required)
      out << ", required";
    else if (s.default_text)
      out << ", default " << *s.default_text;
    else
      out << ", optional";
    if (s.min) out << ", " << (s.min_exclusive ? "> " : ">= ") << *s.min;
    if (s.max) out << ", <= " << *s.max;
    out << "\n      " << s.description << "\n";
    if (!s.allowed.empty()) {
      out << "      one of:";
      for (const auto& a : s.allowed) out << ' ' << a;
      out << "\n";
    }
  }
}

namespace {

/// The run-file blocks the kernel itself reads, with their schemas.
std::vector<std::pair<const char*, const ParamSchema*>> kernel_blocks() {
  return {{"phase", &phase_schema()},
          {"stage", &stage_schema()},
          {"curve", &curve_schema()},
          {"solution", &solution_schema()},
          {"output", &output_schema()}};
}

std::string markdown_cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2))
    text.replace(at, 1, "\\|");
  return text;
}

void schema_table(std::ostream& out, const ParamSchema& schema) {
  if (schema.specs().empty()) {
    out << "No parameters.\n\n";
    return;
  }
  out << "| key | type | default | meaning |\n| --- | --- | --- | --- |\n";
  for (const ParamSpec& s : schema.specs()) {
    std::string type = type_text(s);
    if (s.min)
      type += std::string(s.min_exclusive ? ", > " : ", >= ") + markdown_cell([&] {
                std::ostringstream os;
                os << *s.min;
                return os.str();
              }());
    std::string def = s.required ? "required" : s.default_text ? "`" + *s.default_text + "`" : "—";
    std::string meaning = s.description;
    if (!s.allowed.empty()) {
      meaning += " (one of:";
      for (const auto& a : s.allowed) meaning += " `" + a + "`";
      meaning += ")";
    }
    out << "| `" << s.name << "` | " << type << " | " << def << " | " << markdown_cell(meaning)
        << " |\n";
  }
  out << "\n";
}

}  // namespace

void reference_markdown(std::ostream& out, const Registry& registry) {
  out << "## Kernel blocks\n\n";
  for (const auto& [block, schema] : kernel_blocks()) {
    out << "### `" << block << "`\n\n";
    schema_table(out, *schema);
  }
  // The kernel's kinds, with the plugin-defined ones (e.g. joint curves) before the solvers.
  std::vector<std::pair<PluginKind, std::string>> kinds;
  for (PluginKind kind :
       {PluginKind::element, PluginKind::material, PluginKind::section, PluginKind::integrator})
    kinds.emplace_back(kind, to_string(kind));
  for (const std::string& kind : registry.object_kinds())
    kinds.emplace_back(PluginKind::object, kind);
  kinds.emplace_back(PluginKind::solver, to_string(PluginKind::solver));
  for (const auto& [kind, kind_key] : kinds) {
    const auto names = registry.names(kind_key);
    if (names.empty()) continue;
    const std::string heading = kind == PluginKind::object ? display_kind(kind_key) : kind_key;
    out << "## " << heading << " types\n\n";
    for (const std::string& name : names) {
      const RegistryEntry* e = registry.find_kind(kind_key, name);
      out << "### `" << name << "` (" << e->kind_name() << ")\n\n" << e->description << "\n\n";
      if (kind == PluginKind::element)
        out << "Nodes: " << e->shape.nodes
            << (e->shape.nodes == 1 ? " (`node: id`)"
                                    : " (`nodes: [...]` or `connect: [[...], ...]`)")
            << "; also `id`, `type`.\n\n";
      schema_table(out, e->schema());
    }
  }
}

bool describe(std::ostream& out, const Registry& registry, const std::string& name) {
  bool found = false;
  for (const RegistryEntry* e : registry.find_all(name)) {
    found = true;
    out << e->name << " (" << e->kind_name() << ") — " << e->description << "\n";
    out << "  library: " << e->library << "\n";
    if (e->kind == PluginKind::element)
      out << "  nodes: " << e->shape.nodes
          << (e->shape.nodes == 1 ? " (node: id)" : " (nodes: [ids], or connect: [[ids], ...])")
          << "; also takes: id, type\n";
    out << "parameters:\n";
    describe_schema(out, e->schema());
    out << "\n";
  }
  for (const auto& [block, schema] : kernel_blocks())
    if (name == block) {
      found = true;
      out << block << " (run-file block, kernel)\nparameters:\n";
      describe_schema(out, *schema);
    }
  return found;
}

}  // namespace chord
