#pragma once
/// \file yaml_reader.hpp
/// Reads a YAML run file into a Value tree that keeps each node's file:line:column.

#include <chord/value.hpp>
#include <string>

namespace chord {

/// Size limits of a run file (docs/robustness.md), refused with exit 2 before the tree is
/// built: the file's size, and the number of values once YAML aliases are expanded (an
/// alias of an alias of ... is a few lines that stand for billions of values).
inline constexpr long long max_run_file_bytes = 1LL << 30;
inline constexpr long max_run_file_values = 20'000'000;

/// Parse a YAML file. Throws InputError (with the place) on unreadable files, YAML syntax
/// errors and duplicate keys.
Value read_yaml_file(const std::string& path);
/// Parse YAML text; `name` is used as the file name in marks.
Value read_yaml_text(const std::string& text, const std::string& name);

}  // namespace chord
