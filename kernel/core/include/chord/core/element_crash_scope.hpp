#pragma once
/// \file element_crash_scope.hpp
/// Which element the calling thread computes, for the application's crash report
/// (chord/app/crash_guard.hpp: a plugin crashing inside an element is named, issue 20).
/// A signal handler has no other way to learn what was running: this thread-local is the
/// one piece of process-wide state the core keeps.

#include <cstddef>

namespace chord {

/// The element the calling thread computes (-1: none).
extern thread_local long crash_guard_element;

/// Marks element `e` as computing on this thread for its lifetime.
struct ElementCrashScope {
  explicit ElementCrashScope(std::size_t e) : previous(crash_guard_element) {
    crash_guard_element = static_cast<long>(e);
  }
  ~ElementCrashScope() { crash_guard_element = previous; }
  ElementCrashScope(const ElementCrashScope&) = delete;
  ElementCrashScope& operator=(const ElementCrashScope&) = delete;
  long previous;
};

}  // namespace chord
