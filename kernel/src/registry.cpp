#include <chord/errors.hpp>
#include <chord/registry.hpp>

namespace chord {

std::string to_string(PluginKind kind) {
  switch (kind) {
    case PluginKind::element:
      return "element";
    case PluginKind::material:
      return "material";
    case PluginKind::section:
      return "section";
    case PluginKind::integrator:
      return "integrator";
    case PluginKind::joint_curve:
      return "joint curve";
    case PluginKind::solver:
      return "solver";
  }
  return "?";
}

void ElementResponse::clear() {
  force.resize(0);
  stiffness.resize(0, 0);
  damping_force.resize(0);
  damping.resize(0, 0);
  inertia_force.resize(0);
  mass.resize(0, 0);
}

void Registry::add(RegistryEntry entry) {
  entry.library = current_library_;
  const auto key = std::make_pair(static_cast<int>(entry.kind), entry.name);
  if (auto it = entries_.find(key); it != entries_.end())
    throw PluginError("the " + to_string(entry.kind) + " name '" + entry.name +
                      "' is registered twice: by " + it->second.library + " and by " +
                      (entry.library.empty() ? "<built in>" : entry.library));
  entries_.emplace(key, std::move(entry));
}

namespace {
RegistryEntry make_entry(PluginKind kind, std::string name, std::string description,
                         ParamSchema schema, decltype(RegistryEntry::factory) factory) {
  RegistryEntry e;
  e.name = std::move(name);
  e.kind = kind;
  e.description = std::move(description);
  e.schema = std::move(schema);
  e.factory = std::move(factory);
  return e;
}
}  // namespace

void Registry::add_element(std::string name, std::string description, ElementShape shape,
                           ParamSchema schema, ElementFactory factory) {
  RegistryEntry e = make_entry(PluginKind::element, std::move(name), std::move(description),
                               std::move(schema), std::move(factory));
  e.shape = shape;
  add(std::move(e));
}

void Registry::add_material(std::string name, std::string description, ParamSchema schema,
                            MaterialFactory factory) {
  add(make_entry(PluginKind::material, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

void Registry::add_section(std::string name, std::string description, ParamSchema schema,
                           SectionFactory factory) {
  add(make_entry(PluginKind::section, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

void Registry::add_integrator(std::string name, std::string description, ParamSchema schema,
                              IntegratorFactory factory) {
  add(make_entry(PluginKind::integrator, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

void Registry::add_joint_curve(std::string name, std::string description, ParamSchema schema,
                               JointCurveFactory factory) {
  add(make_entry(PluginKind::joint_curve, std::move(name), std::move(description),
                 std::move(schema), std::move(factory)));
}

void Registry::add_solver(std::string name, std::string description, ParamSchema schema,
                          SolverFactory factory) {
  add(make_entry(PluginKind::solver, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

const RegistryEntry* Registry::find(PluginKind kind, const std::string& name) const {
  auto it = entries_.find(std::make_pair(static_cast<int>(kind), name));
  return it == entries_.end() ? nullptr : &it->second;
}

std::vector<const RegistryEntry*> Registry::find_all(const std::string& name) const {
  std::vector<const RegistryEntry*> out;
  for (const auto& [key, e] : entries_)
    if (e.name == name) out.push_back(&e);
  return out;
}

std::vector<const RegistryEntry*> Registry::entries() const {
  std::vector<const RegistryEntry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

std::vector<std::string> Registry::names(PluginKind kind) const {
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (e.kind == kind) out.push_back(e.name);
  return out;
}

}  // namespace chord
