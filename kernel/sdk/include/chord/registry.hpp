#pragma once
/// \file registry.hpp
/// Names → factories, each with its parameter schema. Plugins register into a Registry
/// given to them at load time; the kernel never names an element, material, section,
/// integrator or linear solver itself.

#include <atomic>
#include <chord/context.hpp>
#include <chord/element.hpp>
#include <chord/integrator.hpp>
#include <chord/linear_solver.hpp>
#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <tuple>
#include <type_traits>
#include <typeinfo>
#include <variant>
#include <vector>

namespace chord {

/// The kinds the kernel itself asks for, and `object`: a kind a plugin defines for other
/// plugins (RegistryEntry::object_kind names it, e.g. the joint element's "joint_curve"),
/// built from a nested run-file spec through ElementContext::build.
enum class PluginKind { element, material, section, integrator, solver, object };
std::string to_string(PluginKind kind);

using ElementFactory =
    std::function<std::unique_ptr<Element>(const ElementContext&, const ParamSet&)>;
using MaterialFactory = std::function<std::unique_ptr<UniaxialMaterial>(const ParamSet&)>;
using SectionFactory =
    std::function<std::unique_ptr<Section>(const SectionContext&, const ParamSet&)>;
using IntegratorFactory = std::function<std::unique_ptr<TimeIntegrator>(const ParamSet&)>;
/// Objects of a plugin-defined kind; the pointer is to the kind's interface class.
using ObjectFactory = std::function<std::shared_ptr<void>(const ParamSet&)>;
/// Linear solvers of the equilibrium iterations (`solver: {type: ...}`, thesis 7.3.2).
using SolverFactory = std::function<std::unique_ptr<LinearSolver>(const ParamSet&)>;

/// Element connectivity the kernel checks before calling the factory.
struct ElementShape {
  int nodes = 2;               ///< number of nodes in `nodes:` (1 for `node:`)
  bool coincident_ok = false;  ///< joints: the nodes may coincide
  bool carries_mass = false;   ///< gives mass (eigen and dynamic analyses need one such)
};

/// A name's parameter schema, given as the schema or as a function that builds it (a
/// plugin registering many names passes its schema functions, so that a run builds the
/// schemas of the types it names only: issue 23, start-up). A function is called once, at
/// the first get() — validating a run file's entity, `describe`, `reference` — and its
/// schema kept; every copy of a SchemaSource shares it.
class SchemaSource {
 public:
  SchemaSource(ParamSchema schema);  // NOLINT(google-explicit-constructor): a schema as given
  template <class Make, std::enable_if_t<std::is_invocable_r_v<ParamSchema, Make&>, int> = 0>
  SchemaSource(Make make)  // NOLINT(google-explicit-constructor): a function building it
      : state_(std::make_shared<State>()) {
    state_->make = std::move(make);
  }
  const ParamSchema& get() const;
  /// False until the schema is built (a function not called yet).
  bool built() const;

 private:
  struct State {
    std::mutex building;  ///< held while `make` runs (no system call when uncontended)
    std::function<ParamSchema()> make;
    ParamSchema schema;
    std::atomic<bool> built{false};
  };
  std::shared_ptr<State> state_;
};

struct RegistryEntry {
  std::string name;
  PluginKind kind = PluginKind::element;
  std::string description;
  SchemaSource schema_source = ParamSchema{};
  /// The parameters (built at the first call when the plugin registered a schema function).
  const ParamSchema& schema() const { return schema_source.get(); }
  std::string library;      ///< path of the library that registered it
  ElementShape shape;       ///< elements only
  std::string object_kind;  ///< objects only: the plugin-defined kind ("joint_curve")
  std::string interface;    ///< objects only: typeid name of the kind's interface class
  bool is_default = false;  ///< the kind's default (integrator, solver), declared by its plugin
  std::variant<ElementFactory, MaterialFactory, SectionFactory, IntegratorFactory, ObjectFactory,
               SolverFactory>
      factory;
  /// "element", ..., or the object kind as the engineer reads it ("joint curve").
  std::string kind_name() const;
};

class Registry;

/// Where names not registered yet come from: a loader's index of the plugin libraries it
/// has not loaded (the app's plugin index). The registry asks it when a lookup misses and
/// before it lists names; it loads the library, which registers its names as usual.
class RegistrySource {
 public:
  virtual ~RegistrySource() = default;
  /// Load the library that provides the name; false when none does.
  virtual bool provide(PluginKind kind, const std::string& object_kind,
                       const std::string& name) = 0;
  /// Load the library that declared the default of `kind`; false when none did.
  virtual bool provide_default(PluginKind kind) = 0;
  /// Load every library not loaded yet.
  virtual void provide_all() = 0;
  /// The library not loaded yet that provides the name; empty when none.
  virtual std::string provider(PluginKind kind, const std::string& object_kind,
                               const std::string& name) const = 0;
};

class Registry {
 public:
  /// `schema`: a ParamSchema, or a function returning one, called when the schema is first
  /// needed (SchemaSource).
  void add_element(std::string name, std::string description, ElementShape shape,
                   SchemaSource schema, ElementFactory factory);
  void add_material(std::string name, std::string description, SchemaSource schema,
                    MaterialFactory factory);
  void add_section(std::string name, std::string description, SchemaSource schema,
                   SectionFactory factory);
  void add_integrator(std::string name, std::string description, SchemaSource schema,
                      IntegratorFactory factory);
  /// An object of a plugin-defined kind, made by `factory` as a std::unique_ptr or
  /// std::shared_ptr to `Interface` (the class the kind's users build it as, with
  /// ElementContext::build<Interface>).
  template <class Interface, class Factory>
  void add_object(std::string kind, std::string name, std::string description, SchemaSource schema,
                  Factory factory) {
    add_object(std::move(kind), typeid(Interface).name(), std::move(name), std::move(description),
               std::move(schema), [factory](const ParamSet& params) -> std::shared_ptr<void> {
                 std::shared_ptr<Interface> made = factory(params);
                 return made;
               });
  }
  void add_object(std::string kind, std::string interface, std::string name,
                  std::string description, SchemaSource schema, ObjectFactory factory);
  /// Declare `name` (already registered by the caller) the default of its kind: the
  /// integrator of a dynamic analysis without one, the solver without `solver:`. Two
  /// defaults of one kind are refused (PluginError).
  void declare_default(PluginKind kind, const std::string& name);
  void add_solver(std::string name, std::string description, SchemaSource schema,
                  SolverFactory factory);

  /// nullptr when absent.
  const RegistryEntry* find(PluginKind kind, const std::string& name) const;
  /// An object of a plugin-defined kind; nullptr when absent.
  const RegistryEntry* find_object(const std::string& kind, const std::string& name) const;
  /// An entry of a kind named as in a nested-object parameter: "material", "section",
  /// "element", "integrator", "solver" or an object kind.
  const RegistryEntry* find_kind(const std::string& kind, const std::string& name) const;
  /// The names of a kind named so; and the object kinds registered.
  std::vector<std::string> names(const std::string& kind) const;
  std::vector<std::string> object_kinds() const;
  /// The declared default of a kind; nullptr when none.
  const RegistryEntry* default_of(PluginKind kind) const;
  /// All entries with this name, any kind.
  std::vector<const RegistryEntry*> find_all(const std::string& name) const;
  std::vector<const RegistryEntry*> entries() const;
  std::vector<std::string> names(PluginKind kind) const;

  /// Set by the loader while a library registers; stamped on the entries it adds.
  void set_current_library(std::string path) { current_library_ = std::move(path); }
  /// Names not registered yet are asked of `source` (nullptr: none); it outlives the registry.
  /// The lookups above then load libraries: a registry with a source is not to be used by
  /// two threads at once.
  void set_source(RegistrySource* source) { source_ = source; }
  /// The entries registered so far, without asking the source.
  std::vector<const RegistryEntry*> registered() const;

 private:
  void add(RegistryEntry entry);
  void provide_all() const {
    if (source_) source_->provide_all();
  }
  /// (kind, object kind, name)
  std::map<std::tuple<int, std::string, std::string>, RegistryEntry> entries_;
  std::string current_library_;
  RegistrySource* source_ = nullptr;
};

}  // namespace chord
