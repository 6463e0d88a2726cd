#pragma once
/// \file registry.hpp
/// Names → factories, each with its parameter schema. Plugins register into a Registry
/// given to them at load time; the kernel never names an element, material, section,
/// integrator or linear solver itself.

#include <chord/context.hpp>
#include <chord/element.hpp>
#include <chord/integrator.hpp>
#include <chord/joint_curve.hpp>
#include <chord/linear_solver.hpp>
#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace chord {

enum class PluginKind { element, material, section, integrator, joint_curve, solver };
std::string to_string(PluginKind kind);

using ElementFactory =
    std::function<std::unique_ptr<Element>(const ElementContext&, const ParamSet&)>;
using MaterialFactory = std::function<std::unique_ptr<UniaxialMaterial>(const ParamSet&)>;
using SectionFactory =
    std::function<std::unique_ptr<Section>(const SectionContext&, const ParamSet&)>;
using IntegratorFactory = std::function<std::unique_ptr<TimeIntegrator>(const ParamSet&)>;
/// Joint curves (thesis 5.3.1): one per local freedom of a joint element.
using JointCurveFactory = std::function<std::unique_ptr<JointCurve>(const ParamSet&)>;
/// Linear solvers of the equilibrium iterations (`solver: {type: ...}`, thesis 7.3.2).
using SolverFactory = std::function<std::unique_ptr<LinearSolver>(const ParamSet&)>;

/// Element connectivity the kernel checks before calling the factory.
struct ElementShape {
  int nodes = 2;               ///< number of nodes in `nodes:` (1 for `node:`)
  bool coincident_ok = false;  ///< joints: the nodes may coincide
};

struct RegistryEntry {
  std::string name;
  PluginKind kind = PluginKind::element;
  std::string description;
  ParamSchema schema;
  std::string library;  ///< path of the library that registered it
  ElementShape shape;   ///< elements only
  std::variant<ElementFactory, MaterialFactory, SectionFactory, IntegratorFactory,
               JointCurveFactory, SolverFactory>
      factory;
};

class Registry {
 public:
  void add_element(std::string name, std::string description, ElementShape shape,
                   ParamSchema schema, ElementFactory factory);
  void add_material(std::string name, std::string description, ParamSchema schema,
                    MaterialFactory factory);
  void add_section(std::string name, std::string description, ParamSchema schema,
                   SectionFactory factory);
  void add_integrator(std::string name, std::string description, ParamSchema schema,
                      IntegratorFactory factory);
  void add_joint_curve(std::string name, std::string description, ParamSchema schema,
                       JointCurveFactory factory);
  void add_solver(std::string name, std::string description, ParamSchema schema,
                  SolverFactory factory);

  /// nullptr when absent.
  const RegistryEntry* find(PluginKind kind, const std::string& name) const;
  /// All entries with this name, any kind.
  std::vector<const RegistryEntry*> find_all(const std::string& name) const;
  std::vector<const RegistryEntry*> entries() const;
  std::vector<std::string> names(PluginKind kind) const;

  /// Set by the loader while a library registers; stamped on the entries it adds.
  void set_current_library(std::string path) { current_library_ = std::move(path); }

 private:
  void add(RegistryEntry entry);
  std::map<std::pair<int, std::string>, RegistryEntry> entries_;
  std::string current_library_;
};

}  // namespace chord
