#pragma once
/// \file context.hpp
/// What a plugin factory may ask of the model while it builds an object.

#include <Eigen/Core>
#include <chord/errors.hpp>
#include <chord/material.hpp>
#include <chord/params.hpp>
#include <chord/section.hpp>
#include <chord/value.hpp>
#include <functional>
#include <memory>
#include <string>
#include <typeinfo>
#include <vector>

namespace chord {

/// An element connected to a node (from the run file's connectivity).
struct NodeConnection {
  long element_id = 0;
  std::string type;
};

/// Given to element factories.
class ElementContext {
 public:
  virtual ~ElementContext() = default;
  virtual int dimension() const = 0;
  /// The element's connectivity (model node indices) as given in the run file.
  virtual const std::vector<int>& nodes() const = 0;
  /// Initial coordinates of a model node (z = 0 in 2D).
  virtual Eigen::Vector3d coordinates(int node) const = 0;
  /// Id of the element being built.
  virtual long element_id() const { return 0; }
  /// Every element of the run file connected to a node, this one included (e.g. to find
  /// nodes where exactly two plastic-hinge elements meet, thesis 3.2.4.3).
  virtual std::vector<NodeConnection> connections(int /*node*/) const { return {}; }
  /// Model node index of a node_ref parameter (validated by the kernel).
  virtual int node_parameter(const ParamSet& params, const std::string& name) const = 0;
  /// Sections and materials by name (validated by the kernel for *_ref parameters).
  virtual const Section& section(const std::string& name) const = 0;
  virtual std::unique_ptr<UniaxialMaterial> material(const std::string& name) const = 0;
  /// An object built once per model and shared by every element that asks with the same
  /// key (e.g. a section's interaction surface, computed once per section, thesis 3.2.1.1):
  /// `make` runs for the first request only. Keys should start with the plugin's name.
  virtual std::shared_ptr<const void> shared(
      const std::string& /*key*/, const std::function<std::shared_ptr<const void>()>& make) const {
    return make();
  }
  /// An object of a registered kind from a nested run-file spec {type: NAME, ...} (the value
  /// of an `object`, `objects` or `object_map` parameter, or any spec the plugin found),
  /// validated against NAME's schema (errors at the spec's file:line:column, naming
  /// `entity`) and made by NAME's factory. `kind` is "material", "section" or a
  /// plugin-defined kind; `Interface` the class its objects implement (UniaxialMaterial for
  /// materials; for a plugin-defined kind, the class it was registered with).
  template <class Interface>
  std::shared_ptr<Interface> build(const std::string& kind, const Value& spec,
                                   const std::string& entity) const {
    return std::static_pointer_cast<Interface>(
        build_object(kind, spec, entity, typeid(Interface).name()));
  }
  /// What build() calls; `interface` is typeid(Interface).name(). The default refuses.
  virtual std::shared_ptr<void> build_object(const std::string& /*kind*/, const Value& spec,
                                             const std::string& entity,
                                             const char* /*interface*/) const {
    throw InputError(spec.mark(), entity, "nested objects cannot be built in this context");
  }
};

/// Given to section factories.
class SectionContext {
 public:
  virtual ~SectionContext() = default;
  virtual std::unique_ptr<UniaxialMaterial> material(const std::string& name) const = 0;
};

}  // namespace chord
