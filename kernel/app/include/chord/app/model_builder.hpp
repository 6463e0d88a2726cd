#pragma once
/// \file model_builder.hpp
/// Builds a Model from a run file through the registry: materials, sections, nodes,
/// elements, restraints and loads, each checked with file:line:column and entity.

#include <chord/core/model.hpp>
#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <string>
#include <vector>

namespace chord {

/// The top-level keys of a run file.
const std::vector<std::string>& run_file_keys();

/// Check the top-level keys, then build the model. Throws InputError.
Model build_model(const Value& root, const Registry& registry);

/// `dimension:` of a run file (2 when absent); validated.
int read_dimension(const Value& root);

/// Resolve a node/freedom pair of a run-file map ({node: 3, dof: uy}) to a global freedom.
int read_freedom(const Value& map, const Model& model, const std::string& entity,
                 const char* node_key = "node", const char* dof_key = "dof");

}  // namespace chord
