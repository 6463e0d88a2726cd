#pragma once
/// \file errors.hpp
/// Exceptions that cross the kernel–plugin boundary, and the exit codes they map to.

#include <stdexcept>
#include <string>

namespace chord {

/// Where a value came from in a run file (1-based line and column; 0 = unknown).
struct SourceMark {
  std::string file;
  int line = 0;
  int column = 0;
  /// "file:line:column" (or just "file" when the position is unknown).
  std::string str() const;
};

/// Exit codes of the command line (config-format.md, "Command line").
enum ExitCode : int {
  exit_success = 0,
  exit_stopped = 1,    ///< the analysis stopped early
  exit_bad_input = 2,  ///< run file or data file wrong
  exit_plugin = 3,     ///< plugin missing, not a plugin, ABI mismatch, duplicate name
  exit_internal = 4,   ///< an unexpected fault inside chord (a bug)
};

/// Bad input: carries the place in the run file and the entity it concerns.
class InputError : public std::runtime_error {
 public:
  InputError(SourceMark mark, std::string entity, const std::string& message);
  const SourceMark& mark() const { return mark_; }
  const std::string& entity() const { return entity_; }
  /// The bare message, without place and entity.
  const std::string& detail() const { return detail_; }

 private:
  SourceMark mark_;
  std::string entity_;
  std::string detail_;
};

/// A plugin library could not be loaded or registered.
class PluginError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The numerical solution failed in a way the drivers may recover from
/// (by step reduction) or report (singular front pivot, NaN in element forces).
class SolutionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace chord
