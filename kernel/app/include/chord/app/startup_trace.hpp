#pragma once
/// \file startup_trace.hpp
/// CHORD_TRACE_STARTUP=1 (issue 23): one line on stderr when a run reaches its first
/// iteration (the initial state is ready, the first step starts), with the process's CPU time
/// and minor page faults so far — both counted by the kernel from the fork, so they include
/// the exec, the dynamic loader and every static initializer — and the CLOCK_MONOTONIC time,
/// from which a launcher that read the same clock before its fork gets the wall time from the
/// fork (tools/bench/startup.py). Off by default; when off it costs one getenv.

#include <chord/app/run_listener.hpp>

namespace chord {

class StartupTrace final : public RunListener {
 public:
  /// True when the environment asks for the trace (CHORD_TRACE_STARTUP set, not "0").
  static bool requested();

  void initial_state(const Model& model, const StructureState& state) override;

 private:
  bool written_ = false;
};

}  // namespace chord
