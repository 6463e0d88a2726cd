#include <algorithm>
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
    case PluginKind::solver:
      return "solver";
    case PluginKind::object:
      return "object";
  }
  return "?";
}

std::string RegistryEntry::kind_name() const {
  return kind == PluginKind::object ? display_kind(object_kind) : to_string(kind);
}

void ElementResponse::clear() {
  force.resize(0);
  stiffness.resize(0, 0);
  damping_force.resize(0);
  damping.resize(0, 0);
  inertia_force.resize(0);
  mass.resize(0, 0);
  load_rate.resize(0);
}

SchemaSource::SchemaSource(ParamSchema schema) : state_(std::make_shared<State>()) {
  state_->schema = std::move(schema);
  state_->built.store(true, std::memory_order_release);
}

const ParamSchema& SchemaSource::get() const {
  if (state_->built.load(std::memory_order_acquire)) return state_->schema;
  const std::lock_guard<std::mutex> lock(state_->building);
  if (!state_->built.load(std::memory_order_relaxed)) {  // a throwing `make` is asked again
    state_->schema = state_->make();
    state_->make = nullptr;
    state_->built.store(true, std::memory_order_release);
  }
  return state_->schema;
}

bool SchemaSource::built() const { return state_->built.load(std::memory_order_acquire); }

void Registry::add(RegistryEntry entry) {
  entry.library = current_library_;
  const auto key = std::make_tuple(static_cast<int>(entry.kind), entry.object_kind, entry.name);
  if (auto it = entries_.find(key); it != entries_.end())
    throw PluginError("the " + entry.kind_name() + " name '" + entry.name +
                      "' is registered twice: by " + it->second.library + " and by " +
                      (entry.library.empty() ? "<built in>" : entry.library));
  if (source_)
    if (const std::string other = source_->provider(entry.kind, entry.object_kind, entry.name);
        !other.empty() && other != entry.library)
      throw PluginError("the " + entry.kind_name() + " name '" + entry.name +
                        "' is registered twice: by " + other + " and by " +
                        (entry.library.empty() ? "<built in>" : entry.library));
  entries_.emplace(key, std::move(entry));
}

namespace {
RegistryEntry make_entry(PluginKind kind, std::string name, std::string description,
                         SchemaSource schema, decltype(RegistryEntry::factory) factory) {
  RegistryEntry e;
  e.name = std::move(name);
  e.kind = kind;
  e.description = std::move(description);
  e.schema_source = std::move(schema);
  e.factory = std::move(factory);
  return e;
}
}  // namespace

void Registry::add_element(std::string name, std::string description, ElementShape shape,
                           SchemaSource schema, ElementFactory factory) {
  RegistryEntry e = make_entry(PluginKind::element, std::move(name), std::move(description),
                               std::move(schema), std::move(factory));
  e.shape = shape;
  add(std::move(e));
}

void Registry::add_material(std::string name, std::string description, SchemaSource schema,
                            MaterialFactory factory) {
  // Every material takes a density (the kernel keeps it: UniaxialMaterial::set_density).
  SchemaSource with_density([given = std::move(schema)] {
    ParamSchema s = given.get();
    s.optional("density", ParamType::real, "0",
               "mass per unit volume, for self_weight loads and mass from density "
               "(0: none)")
        .non_negative();
    return s;
  });
  add(make_entry(PluginKind::material, std::move(name), std::move(description),
                 std::move(with_density), std::move(factory)));
}

void Registry::add_section(std::string name, std::string description, SchemaSource schema,
                           SectionFactory factory) {
  add(make_entry(PluginKind::section, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

void Registry::add_integrator(std::string name, std::string description, SchemaSource schema,
                              IntegratorFactory factory) {
  add(make_entry(PluginKind::integrator, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

void Registry::add_object(std::string kind, std::string interface, std::string name,
                          std::string description, SchemaSource schema, ObjectFactory factory) {
  RegistryEntry e = make_entry(PluginKind::object, std::move(name), std::move(description),
                               std::move(schema), std::move(factory));
  e.object_kind = std::move(kind);
  e.interface = std::move(interface);
  for (const auto& [key, other] : entries_)
    if (other.kind == PluginKind::object && other.object_kind == e.object_kind &&
        other.interface != e.interface)
      throw PluginError("the " + e.kind_name() + " '" + e.name + "' of " + current_library_ +
                        " implements another interface than the " + e.kind_name() + " '" +
                        other.name + "' of " + other.library);
  add(std::move(e));
}

void Registry::declare_default(PluginKind kind, const std::string& name) {
  if (const RegistryEntry* current = default_of(kind))
    throw PluginError("two default " + to_string(kind) + "s: '" + current->name + "' (" +
                      current->library + ") and '" + name + "' (" + current_library_ + ")");
  auto it = entries_.find(std::make_tuple(static_cast<int>(kind), std::string(), name));
  if (it == entries_.end())
    throw PluginError("the default " + to_string(kind) + " '" + name + "' is not registered");
  it->second.is_default = true;
}

const RegistryEntry* Registry::default_of(PluginKind kind) const {
  for (int attempt = 0; attempt < 2; ++attempt) {
    for (const auto& [key, e] : entries_)
      if (e.kind == kind && e.is_default) return &e;
    if (attempt == 0 && !(source_ && source_->provide_default(kind))) break;
  }
  return nullptr;
}

void Registry::add_solver(std::string name, std::string description, SchemaSource schema,
                          SolverFactory factory) {
  add(make_entry(PluginKind::solver, std::move(name), std::move(description), std::move(schema),
                 std::move(factory)));
}

const RegistryEntry* Registry::find(PluginKind kind, const std::string& name) const {
  const auto key = std::make_tuple(static_cast<int>(kind), std::string(), name);
  auto it = entries_.find(key);
  if (it == entries_.end() && source_ && source_->provide(kind, {}, name)) it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

const RegistryEntry* Registry::find_object(const std::string& kind, const std::string& name) const {
  const auto key = std::make_tuple(static_cast<int>(PluginKind::object), kind, name);
  auto it = entries_.find(key);
  if (it == entries_.end() && source_ && source_->provide(PluginKind::object, kind, name))
    it = entries_.find(key);
  return it == entries_.end() ? nullptr : &it->second;
}

namespace {
/// The kernel's kinds by their names in nested-object parameters.
bool kernel_kind(const std::string& kind, PluginKind& out) {
  for (PluginKind k : {PluginKind::element, PluginKind::material, PluginKind::section,
                       PluginKind::integrator, PluginKind::solver})
    if (to_string(k) == kind) {
      out = k;
      return true;
    }
  return false;
}
}  // namespace

const RegistryEntry* Registry::find_kind(const std::string& kind, const std::string& name) const {
  PluginKind k{};
  return kernel_kind(kind, k) ? find(k, name) : find_object(kind, name);
}

std::vector<std::string> Registry::names(const std::string& kind) const {
  PluginKind k{};
  if (kernel_kind(kind, k)) return names(k);
  provide_all();
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (e.kind == PluginKind::object && e.object_kind == kind) out.push_back(e.name);
  return out;
}

std::vector<std::string> Registry::object_kinds() const {
  provide_all();
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (e.kind == PluginKind::object &&
        std::find(out.begin(), out.end(), e.object_kind) == out.end())
      out.push_back(e.object_kind);
  return out;
}

std::vector<const RegistryEntry*> Registry::find_all(const std::string& name) const {
  provide_all();
  std::vector<const RegistryEntry*> out;
  for (const auto& [key, e] : entries_)
    if (e.name == name) out.push_back(&e);
  return out;
}

std::vector<const RegistryEntry*> Registry::registered() const {
  std::vector<const RegistryEntry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

std::vector<const RegistryEntry*> Registry::entries() const {
  provide_all();
  std::vector<const RegistryEntry*> out;
  for (const auto& [key, e] : entries_) out.push_back(&e);
  return out;
}

std::vector<std::string> Registry::names(PluginKind kind) const {
  provide_all();
  std::vector<std::string> out;
  for (const auto& [key, e] : entries_)
    if (e.kind == kind) out.push_back(e.name);
  return out;
}

}  // namespace chord
