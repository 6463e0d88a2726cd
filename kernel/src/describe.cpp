#include <chord/describe.hpp>
#include <chord/run_settings.hpp>

#include <iomanip>

namespace chord {

void describe_schema(std::ostream& out, const ParamSchema& schema) {
  if (schema.specs().empty()) {
    out << "  (no parameters)\n";
    return;
  }
  for (const ParamSpec& s : schema.specs()) {
    out << "  " << std::left << std::setw(24) << s.name << " " << to_string(s.type);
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

bool describe(std::ostream& out, const Registry& registry, const std::string& name) {
  bool found = false;
  for (const RegistryEntry* e : registry.find_all(name)) {
    found = true;
    out << e->name << " (" << to_string(e->kind) << ") — " << e->description << "\n";
    out << "  library: " << e->library << "\n";
    if (e->kind == PluginKind::element)
      out << "  nodes: " << e->shape.nodes
          << (e->shape.nodes == 1 ? " (node: id)" : " (nodes: [ids], or connect: [[ids], ...])")
          << "; also takes: id, type\n";
    out << "parameters:\n";
    describe_schema(out, e->schema);
    out << "\n";
  }
  const std::pair<const char*, const ParamSchema*> blocks[] = {
      {"phase", &phase_schema()}, {"solution", &solution_schema()}, {"output", &output_schema()}};
  for (const auto& [block, schema] : blocks)
    if (name == block) {
      found = true;
      out << block << " (run-file block, kernel)\nparameters:\n";
      describe_schema(out, *schema);
    }
  return found;
}

}  // namespace chord
