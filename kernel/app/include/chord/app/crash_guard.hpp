#pragma once
/// \file crash_guard.hpp
/// A plugin that crashes inside an element (segmentation fault, abort) ends the run with
/// summary.json "failed" naming the element and its plugin, and exit code 3, instead of a
/// bare signal (issue 20). While an element computes, the assembler marks it
/// (ElementCrashScope); a signal handler, installed for the run by CrashGuard, writes the
/// summary with async-signal-safe calls only (open, write, rename, _exit) from texts made
/// before the run. This is the one piece of process-wide state in the kernel: a signal
/// handler has no other way to learn what was running.

#include <chord/core/element_crash_scope.hpp>
#include <chord/core/model.hpp>
#include <chord/registry.hpp>
#include <cstddef>
#include <filesystem>
#include <string>

namespace chord {

/// For its lifetime: SIGSEGV, SIGBUS, SIGFPE, SIGILL and SIGABRT write `directory`/
/// summary.json (status failed, the element and plugin named) and end the process with
/// exit code 3 (4 when no element was computing: a fault in chord itself).
class CrashGuard {
 public:
  CrashGuard(const Model& model, const Registry& registry, const std::filesystem::path& directory,
             const std::string& title);
  ~CrashGuard();
  CrashGuard(const CrashGuard&) = delete;
  CrashGuard& operator=(const CrashGuard&) = delete;
};

}  // namespace chord
