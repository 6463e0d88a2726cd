#include <algorithm>
#include <chord/app/model_builder.hpp>
#include <chord/core/run_record.hpp>
#include <chord/params.hpp>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <typeinfo>
#include <unordered_map>

namespace chord {
namespace {

std::string id_text(long id) { return std::to_string(id); }

constexpr double max_coordinate = 1e12;       // |x| of a node (docs/robustness.md)
constexpr double min_relative_length = 1e-8;  // a member's length over the model's size

/// `kind`: a kernel kind's name ("element") or a plugin-defined kind ("joint_curve").
[[noreturn]] void unknown_type(const Value& type_value, const std::string& entity,
                               const std::string& kind, const Registry& registry) {
  const std::string& type = type_value.as_string(entity);
  const auto names = registry.names(kind);
  const std::string hint = nearest_name(type, names);
  std::string list;
  for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
  throw InputError(type_value.mark(), entity,
                   "unknown " + display_kind(kind) + " type '" + type + "'" +
                       (hint.empty() ? "" : " (did you mean '" + hint + "'?)") +
                       "; registered: " + (list.empty() ? "none" : list));
}

const Value& require(const Value& map, const std::string& key, const std::string& entity) {
  const Value* v = map.find(key);
  if (!v || v->is_null()) throw InputError(map.mark(), entity, "'" + key + "' is required");
  return *v;
}

const RegistryEntry& entry_for(const Value& map, PluginKind kind, const std::string& entity,
                               const Registry& registry) {
  if (!map.is_map())
    throw InputError(map.mark(), entity, "expected a map with a 'type', found " + map.render());
  const Value& type = require(map, "type", entity);
  const RegistryEntry* e = registry.find(kind, type.as_string(entity));
  if (!e) unknown_type(type, entity, to_string(kind), registry);
  return *e;
}

class BuilderSectionContext final : public SectionContext {
 public:
  explicit BuilderSectionContext(const Model& model) : model_(model) {}
  std::unique_ptr<UniaxialMaterial> material(const std::string& name) const override {
    return model_.materials().at(name)->fresh();
  }

 private:
  const Model& model_;
};

/// An object of a registered kind from a nested spec {type: NAME, ...}, validated against
/// NAME's schema (ElementContext::build). `interface`: the class the caller builds it as
/// (nullptr: only validate).
std::shared_ptr<void> build_nested(const std::string& kind, const Value& spec,
                                   const std::string& entity, const char* interface,
                                   const Registry& registry, const Model& model) {
  const std::string what = display_kind(kind);
  if (!spec.is_map())
    throw InputError(spec.mark(), entity,
                     "expected a " + what + " {type: ..., parameters}, found " + spec.render());
  const Value& type_value = require(spec, "type", entity);
  const std::string& type = type_value.as_string(entity);
  const RegistryEntry* e = registry.find_kind(kind, type);
  if (!e) unknown_type(type_value, entity, kind, registry);
  const ParamSet params =
      validate(e->schema(), entity + " " + what + " '" + e->name + "'", spec, {"type"});
  std::shared_ptr<void> made;
  std::string made_as;  // typeid name of the class the factory made
  try {
    switch (e->kind) {
      case PluginKind::material:
        made = std::shared_ptr<UniaxialMaterial>(std::get<MaterialFactory>(e->factory)(params));
        if (made) static_cast<UniaxialMaterial*>(made.get())->set_density(params.real("density"));
        made_as = typeid(UniaxialMaterial).name();
        break;
      case PluginKind::section: {
        const BuilderSectionContext context(model);
        made = std::shared_ptr<Section>(std::get<SectionFactory>(e->factory)(context, params));
        made_as = typeid(Section).name();
        break;
      }
      case PluginKind::object:
        made = std::get<ObjectFactory>(e->factory)(params);
        made_as = e->interface;
        break;
      default:
        throw InputError(spec.mark(), entity, "a " + e->kind_name() + " cannot be a nested object");
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& ex) {
    throw InputError(spec.mark(), entity, ex.what());
  }
  if (!made) throw InputError(spec.mark(), entity, "the plugin created no " + what);
  if (interface && made_as != interface)
    throw PluginError(entity + ": the " + what + " '" + e->name + "' (" + e->library +
                      ") is not built as the class its user asks for (" + interface +
                      "): the two plugins were built against different interfaces");
  return made;
}

/// Check every *_ref parameter names something that exists, and every nested object spec.
void check_references(const ParamSchema& schema, const ParamSet& params, const Model& model,
                      const Registry& registry) {
  for (const ParamSpec& spec : schema.specs()) {
    if (!params.has(spec.name)) continue;
    const Value& v = params.value(spec.name);
    switch (spec.type) {
      case ParamType::material_ref:
        if (!model.materials().count(v.as_string(params.entity())))
          params.fail(spec.name, "material '" + v.text() + "' is not defined in 'materials'");
        break;
      case ParamType::section_ref:
        if (!model.sections().count(v.as_string(params.entity())))
          params.fail(spec.name, "section '" + v.text() + "' is not defined in 'sections'");
        break;
      case ParamType::node_ref:
        if (model.node_index(v.as_integer(params.entity())) < 0)
          params.fail(spec.name, "node " + v.text() + " does not exist");
        break;
      case ParamType::object:
        build_nested(spec.kind, v, params.entity() + " '" + spec.name + "'", nullptr, registry,
                     model);
        break;
      case ParamType::objects:
        for (std::size_t i = 0; i < v.items().size(); ++i)
          build_nested(spec.kind, v.items()[i],
                       params.entity() + " '" + spec.name + "[" + std::to_string(i) + "]'", nullptr,
                       registry, model);
        break;
      case ParamType::object_map:
        for (const auto& [key, item] : v.entries())
          build_nested(spec.kind, item, params.entity() + " '" + spec.name + "." + key + "'",
                       nullptr, registry, model);
        break;
      default:
        break;
    }
  }
}

/// Elements connected to each node (filled before any element is built).
using ConnectionMap = std::unordered_map<int, std::vector<NodeConnection>>;
/// Objects shared by the elements of one model (ElementContext::shared).
using SharedObjects = std::map<std::string, std::shared_ptr<const void>>;

class BuilderElementContext final : public ElementContext {
 public:
  BuilderElementContext(const Model& model, const Registry& registry, std::vector<int> nodes,
                        long id, const ConnectionMap& connections, SharedObjects& shared)
      : model_(model),
        registry_(registry),
        nodes_(std::move(nodes)),
        id_(id),
        connections_(connections),
        shared_(shared) {}
  std::shared_ptr<const void> shared(
      const std::string& key,
      const std::function<std::shared_ptr<const void>()>& make) const override {
    auto it = shared_.find(key);
    if (it == shared_.end()) it = shared_.emplace(key, make()).first;
    return it->second;
  }
  long element_id() const override { return id_; }
  std::vector<NodeConnection> connections(int node) const override {
    auto it = connections_.find(node);
    return it == connections_.end() ? std::vector<NodeConnection>{} : it->second;
  }
  int dimension() const override { return model_.dimension(); }
  const std::vector<int>& nodes() const override { return nodes_; }
  Eigen::Vector3d coordinates(int node) const override { return model_.node(node).position; }
  int node_parameter(const ParamSet& params, const std::string& name) const override {
    return model_.node_index(params.integer(name));
  }
  const Section& section(const std::string& name) const override {
    return *model_.sections().at(name);
  }
  std::unique_ptr<UniaxialMaterial> material(const std::string& name) const override {
    return model_.materials().at(name)->fresh();
  }
  std::shared_ptr<void> build_object(const std::string& kind, const Value& spec,
                                     const std::string& entity,
                                     const char* interface) const override {
    return build_nested(kind, spec, entity, interface, registry_, model_);
  }

 private:
  const Model& model_;
  const Registry& registry_;
  std::vector<int> nodes_;
  long id_;
  const ConnectionMap& connections_;
  SharedObjects& shared_;
};

void read_materials(const Value& root, const Registry& registry, Model& model) {
  const Value* materials = root.find("materials");
  if (!materials || materials->is_null()) return;
  if (!materials->is_map())
    throw InputError(materials->mark(), "materials", "expected a map name -> {type: ...}");
  for (const auto& [name, spec] : materials->entries()) {
    const std::string entity = "material '" + name + "'";
    const RegistryEntry& e = entry_for(spec, PluginKind::material, entity, registry);
    const ParamSet params = validate(e.schema(), entity, spec, {"type"});
    model.materials()[name] = std::get<MaterialFactory>(e.factory)(params);
    if (model.materials()[name]) model.materials()[name]->set_density(params.real("density"));
  }
}

void read_sections(const Value& root, const Registry& registry, Model& model) {
  const Value* sections = root.find("sections");
  if (!sections || sections->is_null()) return;
  if (!sections->is_map())
    throw InputError(sections->mark(), "sections", "expected a map name -> {type: ...}");
  BuilderSectionContext context(model);
  for (const auto& [name, spec] : sections->entries()) {
    const std::string entity = "section '" + name + "'";
    const RegistryEntry& e = entry_for(spec, PluginKind::section, entity, registry);
    const ParamSet params = validate(e.schema(), entity, spec, {"type"});
    check_references(e.schema(), params, model, registry);
    model.sections()[name] = std::get<SectionFactory>(e.factory)(context, params);
  }
}

void read_nodes(const Value& root, Model& model) {
  const Value& nodes = require(root, "nodes", "run file");
  if (!nodes.is_map()) throw InputError(nodes.mark(), "nodes", "expected a map id -> coordinates");
  const int dim = model.dimension();
  for (const auto& [key, coords] : nodes.entries()) {
    const long id = Value::scalar(key, coords.mark()).as_integer("node '" + key + "'");
    const std::string entity = "node " + id_text(id);
    if (const int earlier = model.node_index(id); earlier >= 0)  // '3' and '03', '2' and '+2'
      throw InputError(coords.mark(), entity,
                       "node id given twice: '" + key + "' here and at " +
                           model.node(earlier).mark.str() + " are both node " + id_text(id));
    const std::vector<double> x = coords.as_reals(entity);
    if (static_cast<int>(x.size()) != dim)
      throw InputError(coords.mark(), entity,
                       "expected " + std::to_string(dim) + " coordinates (dimension " +
                           std::to_string(dim) + "), found " + std::to_string(x.size()));
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    for (int i = 0; i < dim; ++i) p[i] = x[static_cast<std::size_t>(i)];
    // Beyond 1e12 the differences between nearby nodes lose their digits (1e308 made nodes
    // 100 apart "coincide").
    for (int i = 0; i < dim; ++i)
      if (!(std::abs(p[i]) <= max_coordinate))
        throw InputError(coords.mark(), entity,
                         "coordinate " + coords.items()[static_cast<std::size_t>(i)].text() +
                             " is beyond the limit of 1e12 (choose other units or origin)");
    model.add_node(id, p, coords.mark());
  }
}

int node_of(const Value& v, const Model& model, const std::string& entity) {
  const long id = v.as_integer(entity);
  const int index = model.node_index(id);
  if (index < 0) throw InputError(v.mark(), entity, "node " + id_text(id) + " does not exist");
  return index;
}

void read_elements(const Value& root, const Registry& registry, Model& model) {
  const Value& elements = require(root, "elements", "run file");
  // The model's size: a member far shorter than it is a typing slip (1e-9 for 1), and its
  // stiffness would swamp the rest (a "mechanism" elsewhere in the frame).
  double extent = 0.0;
  if (model.num_nodes() > 0) {
    Eigen::Vector3d lo = model.node(0).position, hi = lo;
    for (int n = 1; n < model.num_nodes(); ++n) {
      lo = lo.cwiseMin(model.node(n).position);
      hi = hi.cwiseMax(model.node(n).position);
    }
    extent = (hi - lo).maxCoeff();
  }
  if (!elements.is_sequence())
    throw InputError(elements.mark(), "elements", "expected a list of elements");
  // Ids: given ones first; `connect` groups and entries without id take ids after the
  // largest given, in file order.
  long next_id = 0;
  std::set<long> given;
  const Value* largest = nullptr;  // where the largest given id is written
  long numbered = 0;               // elements that take ids after it
  for (const Value& item : elements.items()) {
    if (!item.is_map()) throw InputError(item.mark(), "elements", "expected a map per element");
    if (const Value* group = item.find("connect"); group && group->is_sequence())
      numbered += static_cast<long>(group->items().size());
    else if (!item.find("id"))
      ++numbered;
    if (const Value* id = item.find("id")) {
      const long value = id->as_integer("element");
      if (item.find("connect"))
        throw InputError(id->mark(), "element " + id_text(value),
                         "'id' and 'connect' cannot be combined (a group numbers itself)");
      if (!given.insert(value).second)
        throw InputError(id->mark(), "element " + id_text(value), "element id given twice");
      if (value >= next_id) largest = id;
      next_id = std::max(next_id, value);
    }
  }
  if (numbered > 0 && largest && next_id > std::numeric_limits<long>::max() - numbered)
    throw InputError(largest->mark(), "element " + id_text(next_id),
                     "the " + std::to_string(numbered) +
                         " element(s) numbered after the largest given id (connect groups, "
                         "elements without 'id') would take ids beyond " +
                         std::to_string(std::numeric_limits<long>::max()) + ": give smaller ids");
  if (numbered > 0) ++next_id;

  // Pass 1: every element's type, parameters and connectivity (ids assigned in order), so
  // that factories can see what else meets at their nodes.
  // The members of a `connect` group share their item's parameter values; each gets its
  // ParamSet (its own entity) only while it is built, so that the plan stays small.
  struct Planned {
    const RegistryEntry* entry;
    const Value* item;
    std::size_t values;  ///< index into item_values
    const Value* where;
    std::vector<int> nodes;
    long id;
  };
  std::vector<std::vector<std::pair<std::string, Value>>> item_values;
  std::vector<Planned> planned;
  ConnectionMap connections;
  for (const Value& item : elements.items()) {
    const Value* id_value = item.find("id");
    std::string entity = id_value ? "element " + id_value->text() : "element";
    const RegistryEntry& e = entry_for(item, PluginKind::element, entity, registry);
    entity += " (" + e.name + ")";
    const ParamSet params =
        validate(e.schema(), entity, item, {"id", "type", "nodes", "node", "connect"});
    check_references(e.schema(), params, model, registry);

    auto read_list = [&](const Value& list, const std::string& what) {
      std::vector<int> nodes;
      if (e.shape.nodes == 1 && list.is_scalar()) {
        nodes.push_back(node_of(list, model, what));
      } else {
        if (!list.is_sequence())
          throw InputError(list.mark(), what,
                           "expected a list of node ids, found " + list.render());
        for (const Value& n : list.items()) nodes.push_back(node_of(n, model, what));
      }
      if (static_cast<int>(nodes.size()) != e.shape.nodes)
        throw InputError(list.mark(), what,
                         "'" + e.name + "' takes " + std::to_string(e.shape.nodes) +
                             " node(s), found " + std::to_string(nodes.size()));
      return nodes;
    };
    std::vector<std::pair<const Value*, std::vector<int>>> connectivity;
    if (const Value* c = item.find("connect")) {
      if (!c->is_sequence())
        throw InputError(c->mark(), entity, "'connect' takes a list of node lists");
      for (const Value& list : c->items())
        connectivity.emplace_back(&list, read_list(list, entity));
    } else if (const Value* n = item.find("nodes")) {
      connectivity.emplace_back(n, read_list(*n, entity));
    } else if (const Value* n1 = item.find("node")) {
      connectivity.emplace_back(n1, read_list(*n1, entity));
    } else {
      throw InputError(item.mark(), entity, "'nodes' is required (the element's connectivity)");
    }
    // Re-stamped below with each element's entity, so plugin messages name that element.
    std::vector<std::pair<std::string, Value>> values;
    for (const ParamSpec& spec : e.schema().specs())
      if (params.has(spec.name)) values.emplace_back(spec.name, params.value(spec.name));
    item_values.push_back(std::move(values));
    for (auto& [where, nodes] : connectivity) {
      const long id = id_value ? id_value->as_integer(entity) : next_id++;
      auto this_entity = [&] { return "element " + id_text(id) + " (" + e.name + ")"; };
      if (!e.shape.coincident_ok && nodes.size() >= 2) {
        for (std::size_t a = 0; a < nodes.size(); ++a)
          for (std::size_t b = a + 1; b < nodes.size(); ++b) {
            if (nodes[a] == nodes[b])
              throw InputError(where->mark(), this_entity(), "the same node is given twice");
            const double length =
                (model.node(nodes[a]).position - model.node(nodes[b]).position).norm();
            if (!(length > 0.0))
              throw InputError(where->mark(), this_entity(),
                               "zero length: nodes " + id_text(model.node(nodes[a]).id) + " and " +
                                   id_text(model.node(nodes[b]).id) +
                                   " coincide (only joint elements may connect coincident nodes)");
            if (length < min_relative_length * extent)
              throw InputError(where->mark(), this_entity(),
                               "length " + log_number(length) + " between nodes " +
                                   id_text(model.node(nodes[a]).id) + " and " +
                                   id_text(model.node(nodes[b]).id) +
                                   " is less than 1e-8 of the model's size " + log_number(extent) +
                                   " (a slip in a coordinate?): its stiffness would swamp the "
                                   "frame's");
          }
      }
      for (int n : nodes) connections[n].push_back(NodeConnection{id, e.name});
      planned.push_back(Planned{&e, &item, item_values.size() - 1, where, std::move(nodes), id});
    }
  }
  // Pass 2: build.
  SharedObjects shared;
  for (Planned& p : planned) {
    const ParamSet params("element " + id_text(p.id) + " (" + p.entry->name + ")", p.item->mark(),
                          item_values[p.values]);
    BuilderElementContext context(model, registry, std::move(p.nodes), p.id, connections, shared);
    std::unique_ptr<Element> element;
    try {
      element = std::get<ElementFactory>(p.entry->factory)(context, params);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& ex) {
      throw InputError(p.item->mark(), params.entity(), ex.what());
    }
    if (!element)
      throw InputError(p.item->mark(), params.entity(), "the plugin created no element");
    ModelElement built{p.id, p.entry->name, p.item->mark(), std::move(element), 0.0};
    for (const ParamSpec& spec : p.entry->schema().specs())
      if (spec.type == ParamType::section_ref && params.has(spec.name))
        built.mass_per_length = model.sections().at(params.string(spec.name))->mass_per_length();
    model.add_element(std::move(built));
  }
}

std::vector<int> nodes_of(const Value& map, const Model& model, const std::string& entity) {
  std::vector<int> nodes;
  const Value* one = map.find("node");
  const Value* many = map.find("nodes");
  if (one && many) throw InputError(map.mark(), entity, "give either 'node' or 'nodes', not both");
  if (one) nodes.push_back(node_of(*one, model, entity));
  if (many) {
    if (!many->is_sequence())
      throw InputError(many->mark(), entity, "'nodes' takes a list of node ids");
    for (const Value& n : many->items()) nodes.push_back(node_of(n, model, entity));
  }
  if (nodes.empty()) throw InputError(map.mark(), entity, "'node' or 'nodes' is required");
  for (int n : nodes)
    if (!model.node(n).has_freedoms)
      throw InputError(map.mark(), entity,
                       "node " + id_text(model.node(n).id) +
                           " is not connected to any element (an orientation-only node has no "
                           "freedoms)");
  return nodes;
}

void check_keys(const Value& map, const std::vector<std::string>& keys, const std::string& entity) {
  if (!map.is_map()) throw InputError(map.mark(), entity, "expected a map, found " + map.render());
  for (const auto& [k, v] : map.entries())
    if (std::find(keys.begin(), keys.end(), k) == keys.end()) {
      const std::string hint = nearest_name(k, keys);
      throw InputError(
          map.key_mark(k), entity,
          "unknown key '" + k + "'" + (hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
    }
}

int local_of(const Value& v, const Model& model, const std::string& entity) {
  const std::string& name = v.as_string(entity);
  const int local = model.local_freedom(name);
  if (local < 0) {
    std::string list;
    for (const auto& n : model.freedom_names()) list += (list.empty() ? "" : ", ") + n;
    throw InputError(v.mark(), entity,
                     "unknown freedom '" + name + "' in " + std::to_string(model.dimension()) +
                         "D (use " + list + " or 1.." + std::to_string(model.freedoms_per_node()) +
                         ")");
  }
  return local;
}

void read_restraints(const Value& root, Model& model) {
  const Value* restraints = root.find("restraints");
  if (!restraints || restraints->is_null()) return;
  if (!restraints->is_sequence())
    throw InputError(restraints->mark(), "restraints", "expected a list of {node, dofs}");
  for (const Value& r : restraints->items()) {
    const std::string entity = "restraint";
    check_keys(r, {"node", "nodes", "dofs"}, entity);
    const std::vector<int> nodes = nodes_of(r, model, entity);
    const Value& dofs = require(r, "dofs", entity);
    std::vector<int> locals;
    if (dofs.is_scalar() && dofs.text() == "all") {
      for (int k = 0; k < model.freedoms_per_node(); ++k) locals.push_back(k);
    } else if (dofs.is_sequence()) {
      for (const Value& d : dofs.items()) locals.push_back(local_of(d, model, entity));
    } else {
      locals.push_back(local_of(dofs, model, entity));
    }
    for (int n : nodes)
      for (int k : locals) model.restrained()[static_cast<std::size_t>(model.freedom(n, k))] = true;
  }
}

/// A load item of loads.initial/reference/varying that acts along members (docs/member-loads.md):
/// {element(s), distributed | point + at} or {self_weight: [g...]}.
bool is_member_load(const Value& item) {
  return item.is_map() &&
         (item.find("element") || item.find("elements") || item.find("self_weight") ||
          item.find("distributed") || item.find("point"));
}

/// The components of a member load: [x, y(, z)] in global axes or {local: [...]}.
Eigen::Vector3d member_load_components(const Value& v, const Model& model,
                                       const std::string& entity, bool& local) {
  const Value* list = &v;
  local = false;
  if (v.is_map()) {
    check_keys(v, {"local"}, entity);
    list = &require(v, "local", entity);
    local = true;
  }
  if (!list->is_sequence())
    throw InputError(list->mark(), entity,
                     "expected " + std::to_string(model.dimension()) + " components [" +
                         (model.dimension() == 2 ? "x, y" : "x, y, z") +
                         "] or {local: [...]}, found " + list->render());
  const std::vector<double> x = list->as_reals(entity);
  if (static_cast<int>(x.size()) != model.dimension())
    throw InputError(list->mark(), entity,
                     "a " + std::to_string(model.dimension()) + "D member load takes " +
                         std::to_string(model.dimension()) + " components, found " +
                         std::to_string(x.size()));
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) throw InputError(list->mark(), entity, "components must be finite");
    value[static_cast<Eigen::Index>(i)] = x[i];
  }
  return value;
}

/// Give `load` to element `index`; refused for elements that take no member loads.
void give_member_load(Model& model, int index, const MemberLoad& load, const SourceMark& mark,
                      const std::string& entity) {
  ModelElement& e = model.elements()[static_cast<std::size_t>(index)];
  if (!e.element->add_member_load(load))
    throw InputError(mark, entity,
                     "element " + id_text(e.id) + " (" + e.type +
                         ") takes no member loads: only beam-column elements do (quartic, "
                         "quartic_hinge, quartic_spread, cubic, cubic_elastic, elastic_beam); "
                         "load its nodes instead");
  model.note_member_load(load.source);
}

void read_member_load(const Value& item, const std::string& group, int source, Model& model) {
  const std::string entity = group + " member load";
  std::vector<std::string> keys{"element", "elements", "distributed", "point", "at", "self_weight"};
  if (group == "varying") keys.push_back("curve");
  check_keys(item, keys, entity);
  MemberLoad load;
  load.source = source;
  if (const Value* g = item.find("self_weight")) {
    for (const char* k : {"element", "elements", "distributed", "point", "at"})
      if (item.find(k))
        throw InputError(item.key_mark(k), entity,
                         std::string("self_weight loads every member with a density; '") + k +
                             "' does not go with it");
    bool local = false;
    const Eigen::Vector3d gravity = member_load_components(*g, model, entity, local);
    if (local)
      throw InputError(g->mark(), entity, "self_weight takes global components [gx, gy(, gz)]");
    int loaded = 0;
    for (int i = 0; i < static_cast<int>(model.elements().size()); ++i) {
      const double m = model.elements()[static_cast<std::size_t>(i)].mass_per_length;
      if (!(m > 0.0)) continue;
      load.value = m * gravity;
      if (model.elements()[static_cast<std::size_t>(i)].element->add_member_load(load)) ++loaded;
    }
    if (loaded == 0)
      throw InputError(g->mark(), entity,
                       "no member has a density: give 'density' (mass per volume) to the "
                       "materials of the sections whose weight should count");
    model.note_member_load(source);
    return;
  }
  std::vector<long> ids;
  const Value* one = item.find("element");
  const Value* many = item.find("elements");
  if (!!one == !!many)
    throw InputError(item.mark(), entity, "give one of 'element' or 'elements' (or self_weight)");
  if (one) ids.push_back(one->as_integer(entity));
  if (many) {
    if (!many->is_sequence())
      throw InputError(many->mark(), entity, "'elements' takes a list of element ids");
    for (const Value& v : many->items()) ids.push_back(v.as_integer(entity));
  }
  const Value* distributed = item.find("distributed");
  const Value* point = item.find("point");
  if (!!distributed == !!point)
    throw InputError(item.mark(), entity, "give exactly one of 'distributed' or 'point'");
  const Value* at = item.find("at");
  if (distributed) {
    if (at)
      throw InputError(at->mark(), entity,
                       "'at' places a point load; a distributed load covers the whole member");
    load.kind = MemberLoad::Kind::distributed;
    load.value = member_load_components(*distributed, model, entity, load.local_axes);
  } else {
    if (!at)
      throw InputError(item.mark(), entity, "a point load needs 'at' (0 to 1 of the length)");
    load.kind = MemberLoad::Kind::point;
    load.value = member_load_components(*point, model, entity, load.local_axes);
    load.at = at->as_real(entity);
    if (!(load.at >= 0.0 && load.at <= 1.0))
      throw InputError(at->mark(), entity,
                       "'at' is a fraction of the length from the element's first node: give a "
                       "value in [0, 1], found " +
                           at->text());
  }
  const Value& where = one ? *one : *many;
  for (long id : ids) {
    const int index = model.element_index(id);
    if (index < 0) throw InputError(where.mark(), entity, "no element " + id_text(id));
    give_member_load(model, index, load, where.mark(), entity + " on element " + id_text(id));
  }
}

/// The element that carries a member's distributed mass: `analysis.mass: {from_density: NAME}`,
/// or the one registered two-node element that carries mass and takes `mass_per_length`.
const RegistryEntry& member_mass_element(const Value& mass, const Registry& registry) {
  auto qualifies = [](const RegistryEntry& e) {
    if (e.kind != PluginKind::element || e.shape.nodes != 2 || !e.shape.carries_mass) return false;
    for (const ParamSpec& spec : e.schema().specs())
      if (spec.name == "mass_per_length") return true;
    return false;
  };
  const std::string entity = "analysis.mass";
  if (mass.is_map()) {
    check_keys(mass, {"from_density"}, entity);
    const Value& name = require(mass, "from_density", entity);
    const RegistryEntry* e = registry.find(PluginKind::element, name.as_string(entity));
    if (!e) unknown_type(name, entity, "element", registry);
    if (!qualifies(*e))
      throw InputError(name.mark(), entity,
                       "element type '" + e->name +
                           "' cannot carry a member's mass (it needs two nodes, mass and a "
                           "'mass_per_length' parameter)");
    return *e;
  }
  if (!mass.is_scalar() || mass.text() != "from_density")
    throw InputError(
        mass.mark(), entity,
        "expected 'from_density' or {from_density: ELEMENT_TYPE}, found " + mass.render());
  std::vector<const RegistryEntry*> found;
  for (const RegistryEntry* e : registry.entries())
    if (qualifies(*e)) found.push_back(e);
  if (found.size() != 1) {
    std::string list;
    for (const RegistryEntry* e : found) list += (list.empty() ? "" : ", ") + e->name;
    throw InputError(mass.mark(), entity,
                     found.empty() ? std::string("no registered element carries a member's mass "
                                                 "(load the dynamic elements plugin)")
                                   : "several elements can carry a member's mass (" + list +
                                         "): name one, {from_density: NAME}");
  }
  return *found.front();
}

/// `analysis.mass: from_density`: between the ends of every member whose section has a
/// density, the member-mass element with the same mass per length as its self-weight, so
/// gravity and inertia come from one number.
void add_mass_from_density(const Value& root, const Registry& registry, Model& model) {
  const Value* analysis = root.find("analysis");
  const Value* mass = analysis && analysis->is_map() ? analysis->find("mass") : nullptr;
  if (!mass) return;
  const RegistryEntry& entry = member_mass_element(*mass, registry);
  const ConnectionMap connections;
  SharedObjects shared;
  std::vector<ModelElement> added;
  long id = model.next_element_id();
  for (const ModelElement& member : model.elements()) {
    if (!(member.mass_per_length > 0.0) || member.element->nodes().size() != 2) continue;
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", member.mass_per_length);
    const Value spec =
        Value::map({{"mass_per_length", Value::scalar(text, mass->mark())}}, mass->mark());
    const std::string entity = "element " + id_text(id) + " (" + entry.name + ", mass of element " +
                               id_text(member.id) + ")";
    const ParamSet params = validate(entry.schema(), entity, spec);
    const BuilderElementContext context(model, registry, member.element->nodes(), id, connections,
                                        shared);
    std::unique_ptr<Element> element = std::get<ElementFactory>(entry.factory)(context, params);
    if (!element) throw InputError(mass->mark(), entity, "the plugin created no element");
    added.push_back(ModelElement{id++, entry.name, mass->mark(), std::move(element), 0.0});
  }
  if (added.empty())
    throw InputError(mass->mark(), "analysis.mass",
                     "no member has a density: give 'density' (mass per volume) to the "
                     "materials of the sections whose mass should count");
  for (ModelElement& e : added) model.add_element(std::move(e));
}

void read_load_list(const Value* list, const std::string& group, Model& model, NodalLoads& loads) {
  if (!list || list->is_null()) return;
  if (!list->is_sequence())
    throw InputError(list->mark(), "loads." + group, "expected a list of nodal loads");
  for (const Value& item : list->items()) {
    const std::string entity = group + " load";
    if (is_member_load(item)) {
      read_member_load(
          item, group,
          group == "initial" ? Model::initial_load_source : Model::reference_load_source, model);
      continue;
    }
    check_keys(item, {"node", "nodes", "dof", "force", "displacement"}, entity);
    const std::vector<int> nodes = nodes_of(item, model, entity);
    const int local = local_of(require(item, "dof", entity), model, entity);
    const Value* force = item.find("force");
    const Value* displacement = item.find("displacement");
    if (!!force == !!displacement)
      throw InputError(item.mark(), entity, "give exactly one of 'force' or 'displacement'");
    for (int n : nodes) {
      const int g = model.freedom(n, local);
      const std::string where = "node " + id_text(model.node(n).id) + " " +
                                model.freedom_names()[static_cast<std::size_t>(local)];
      const bool fixed = model.restrained()[static_cast<std::size_t>(g)];
      if (force) {
        if (fixed)
          throw InputError(force->mark(), entity + " on " + where,
                           "a force on a restrained freedom (remove the restraint, or give "
                           "'displacement' to prescribe a support movement)");
        loads.force[g] += force->as_real(entity);
      } else {
        if (!fixed)
          throw InputError(displacement->mark(), entity + " on " + where,
                           "a prescribed displacement needs a restrained freedom (add it to "
                           "'restraints')");
        loads.displacement[g] += displacement->as_real(entity);
      }
    }
  }
}

void read_varying_loads(const Value* list, Model& model) {
  if (!list || list->is_null()) return;
  if (!list->is_sequence())
    throw InputError(list->mark(), "loads.varying", "expected a list of varying loads");
  for (const Value& item : list->items()) {
    const std::string entity = "varying load";
    if (is_member_load(item)) {
      const Value& curve = require(item, "curve", "varying member load");
      read_member_load(
          item, "varying",
          model.member_load_source(curve.as_string("varying member load"), curve.mark()), model);
      continue;
    }
    check_keys(item, {"node", "nodes", "dof", "force", "displacement", "acceleration", "curve"},
               entity);
    const std::vector<int> nodes = nodes_of(item, model, entity);
    const int local = local_of(require(item, "dof", entity), model, entity);
    const Value& curve = require(item, "curve", entity);
    int given = 0;
    VaryingLoad load;
    const Value* amount = nullptr;
    for (const auto& [key, kind] : {std::pair{"force", VaryingLoad::Kind::force},
                                    std::pair{"displacement", VaryingLoad::Kind::displacement},
                                    std::pair{"acceleration", VaryingLoad::Kind::acceleration}})
      if (const Value* v = item.find(key)) {
        ++given;
        load.kind = kind;
        amount = v;
      }
    if (given != 1)
      throw InputError(item.mark(), entity,
                       "give exactly one of 'force', 'displacement' or 'acceleration'");
    load.value = amount->as_real(entity);
    load.curve = curve.as_string(entity);
    load.mark = item.mark();
    for (int n : nodes) {
      load.freedom = model.freedom(n, local);
      const bool fixed = model.restrained()[static_cast<std::size_t>(load.freedom)];
      const std::string where = "node " + id_text(model.node(n).id) + " " +
                                model.freedom_names()[static_cast<std::size_t>(local)];
      if (load.kind == VaryingLoad::Kind::force && fixed)
        throw InputError(amount->mark(), entity + " on " + where,
                         "a force on a restrained freedom (remove the restraint)");
      if (load.kind != VaryingLoad::Kind::force && !fixed)
        throw InputError(amount->mark(), entity + " on " + where,
                         "a support displacement or acceleration needs a restrained freedom "
                         "(add it to 'restraints')");
      model.varying_loads().push_back(load);
    }
  }
}

void read_loads(const Value& root, Model& model) {
  const Value* loads = root.find("loads");
  if (!loads || loads->is_null()) return;
  check_keys(*loads, {"initial", "reference", "varying"}, "loads");
  read_load_list(loads->find("initial"), "initial", model, model.initial_loads());
  read_load_list(loads->find("reference"), "reference", model, model.nominal_loads());
  read_varying_loads(loads->find("varying"), model);
}

}  // namespace

const std::vector<std::string>& run_file_keys() {
  static const std::vector<std::string> keys{"title",    "dimension", "plugins",  "materials",
                                             "sections", "nodes",     "elements", "restraints",
                                             "loads",    "analysis",  "output"};
  return keys;
}

int read_dimension(const Value& root) {
  const Value* d = root.find("dimension");
  if (!d) return 2;
  const long dim = d->as_integer("dimension");
  if (dim != 2 && dim != 3)
    throw InputError(d->mark(), "dimension", "must be 2 (plane) or 3 (space), found " + d->text());
  return static_cast<int>(dim);
}

Model build_model(const Value& root, const Registry& registry) {
  check_keys(root, run_file_keys(), "run file");
  Model model(read_dimension(root));
  read_materials(root, registry, model);
  read_sections(root, registry, model);
  read_nodes(root, model);
  read_elements(root, registry, model);
  add_mass_from_density(root, registry, model);
  model.finalize_freedoms();
  read_restraints(root, model);
  read_loads(root, model);
  return model;
}

int read_freedom(const Value& map, const Model& model, const std::string& entity,
                 const char* node_key, const char* dof_key) {
  const Value& node = require(map, node_key, entity);
  const int n = node_of(node, model, entity);
  if (!model.node(n).has_freedoms)
    throw InputError(node.mark(), entity,
                     "node " + node.text() + " is not connected to any element");
  const int local = local_of(require(map, dof_key, entity), model, entity);
  return model.freedom(n, local);
}

}  // namespace chord
