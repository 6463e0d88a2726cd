#pragma once
/// \file describe.hpp
/// Human-readable descriptions of registered names and run-file blocks (`chord describe`).

#include <chord/params.hpp>
#include <chord/registry.hpp>
#include <ostream>
#include <string>

namespace chord {

/// Print one schema as a parameter table.
void describe_schema(std::ostream& out, const ParamSchema& schema);
/// Print every entry named `name` (any kind) or a kernel block (phase, solution, output).
/// False when nothing has that name.
bool describe(std::ostream& out, const Registry& registry, const std::string& name);
/// The generated part of docs/run-file-reference.md: every registered name and kernel
/// block with its parameters, as Markdown (`chord reference`).
void reference_markdown(std::ostream& out, const Registry& registry);

}  // namespace chord
