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

double milliseconds(const timeval& t) {
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_usec) * 1e-3;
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
  rusage usage{};
  ::getrusage(RUSAGE_SELF, &usage);
  // One fprintf: no stream state, no locale; stderr is unbuffered.
  std::fprintf(stderr,
               "chord startup: first iteration at monotonic %lld ns; since the fork %.3f ms CPU "
               "(user %.3f, system %.3f), %ld minor page faults\n",
               monotonic, milliseconds(usage.ru_utime) + milliseconds(usage.ru_stime),
               milliseconds(usage.ru_utime), milliseconds(usage.ru_stime), usage.ru_minflt);
}

}  // namespace chord
