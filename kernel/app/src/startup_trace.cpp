#include <sys/resource.h>
#include <time.h>

#include <chord/app/startup_trace.hpp>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace chord {

namespace {

long long nanoseconds(clockid_t clock) {
  timespec t{};
  ::clock_gettime(clock, &t);
  return static_cast<long long>(t.tv_sec) * 1000000000LL + t.tv_nsec;
}

}  // namespace

bool StartupTrace::requested() {
  const char* value = std::getenv("CHORD_TRACE_STARTUP");
  return value && *value && std::strcmp(value, "0") != 0;
}

void StartupTrace::initial_state(const Model& /*model*/, const StructureState& /*state*/) {
  if (written_) return;
  written_ = true;
  const long long monotonic = nanoseconds(CLOCK_MONOTONIC);
  // The process's CPU time to the nanosecond (getrusage's user/system split is sampled at
  // the scheduler's ticks), its page faults from getrusage.
  const long long cpu = nanoseconds(CLOCK_PROCESS_CPUTIME_ID);
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  // One fprintf: no stream state, no locale; stderr is unbuffered.
  std::fprintf(stderr,
               "chord startup: first iteration at monotonic %lld ns; since the fork %.3f ms CPU, "
               "%ld minor page faults\n",
               monotonic, static_cast<double>(cpu) * 1e-6, usage.ru_minflt);
}

}  // namespace chord
