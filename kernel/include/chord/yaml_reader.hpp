#pragma once
/// \file yaml_reader.hpp
/// Reads a YAML run file into a Value tree that keeps each node's file:line:column.

#include <chord/value.hpp>

#include <string>

namespace chord {

/// Parse a YAML file. Throws InputError (with the place) on unreadable files, YAML syntax
/// errors and duplicate keys.
Value read_yaml_file(const std::string& path);
/// Parse YAML text; `name` is used as the file name in marks.
Value read_yaml_text(const std::string& text, const std::string& name);

}  // namespace chord
