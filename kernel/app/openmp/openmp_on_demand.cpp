/// \file openmp_on_demand.cpp
/// The OpenMP entry points the core's code calls (the assembler's parallel loop, Eigen's
/// matrix products, NewtonIteration's thread count), for the `chord` executable only: it is
/// compiled with OpenMP but not linked with libgomp, so that a serial run — every run with
/// `threads: 1`, the default — neither maps libgomp nor runs its start-up (issue 23: about
/// ten page faults, an environment scan and a read of /sys at every start). libgomp is
/// opened when more than one thread is asked for (omp_set_num_threads), or used when
/// another library has brought it already (CHOLMOD behind the solvers plugin), so that the
/// run's thread count reaches it as before. Until then a parallel region runs on the
/// calling thread, a team of one, which is what libgomp does with one thread.
///
/// The binding is process-wide, as libgomp's own state is: set by the analysing thread
/// before any parallel region, read by the threads of a region.

#include <dlfcn.h>
#include <link.h>

#include <atomic>
#include <cstring>
#include <string>

namespace {

/// libgomp's functions, once bound.
struct Gomp {
  void (*parallel)(void (*)(void*), void*, unsigned, unsigned) = nullptr;
  int (*get_max_threads)() = nullptr;
  int (*get_num_threads)() = nullptr;
  int (*get_thread_num)() = nullptr;
  void (*set_num_threads)(int) = nullptr;
};

constexpr const char* libgomp_soname = "libgomp.so.1";

std::atomic<const Gomp*> bound{nullptr};
std::atomic<int> requested_threads{1};  ///< omp_set_num_threads while libgomp is not bound

template <class F>
bool resolve(void* handle, const char* name, F& function) {
  function = reinterpret_cast<F>(dlsym(handle, name));
  return function != nullptr;
}

/// The functions of the library `handle`, or nullptr when one is missing.
const Gomp* bind(void* handle) {
  if (!handle) return nullptr;
  static Gomp gomp;
  if (!resolve(handle, "GOMP_parallel", gomp.parallel) ||
      !resolve(handle, "omp_get_max_threads", gomp.get_max_threads) ||
      !resolve(handle, "omp_get_num_threads", gomp.get_num_threads) ||
      !resolve(handle, "omp_get_thread_num", gomp.get_thread_num) ||
      !resolve(handle, "omp_set_num_threads", gomp.set_num_threads))
    return nullptr;
  bound.store(&gomp, std::memory_order_release);
  return &gomp;
}

/// The path of a libgomp already in the process; empty when none (no file is opened).
std::string loaded_libgomp() {
  std::string path;
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void* out) {
        const char* name = info->dlpi_name;
        const char* slash = name ? std::strrchr(name, '/') : nullptr;
        if (!slash || std::strcmp(slash + 1, libgomp_soname) != 0) return 0;
        *static_cast<std::string*>(out) = name;
        return 1;
      },
      &path);
  return path;
}

/// libgomp, bound now if `threads` > 1 or if it is in the process already.
const Gomp* libgomp_for(int threads) {
  if (const Gomp* gomp = bound.load(std::memory_order_acquire)) return gomp;
  if (threads > 1) return bind(dlopen(libgomp_soname, RTLD_NOW | RTLD_LOCAL));
  if (const std::string path = loaded_libgomp(); !path.empty())
    return bind(dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NOLOAD));
  return nullptr;
}

const Gomp* current() { return bound.load(std::memory_order_acquire); }

}  // namespace

extern "C" {

// The signatures of libgomp's ABI (GOMP_4.0 and OMP_1.0, as the compiler calls them).

void GOMP_parallel(void (*function)(void*), void* data, unsigned num_threads,
                   unsigned flags) noexcept {
  // num_threads 0: the default, omp_set_num_threads's (1 until more are asked for).
  const Gomp* gomp = num_threads > 1 ? libgomp_for(static_cast<int>(num_threads)) : current();
  if (gomp) return gomp->parallel(function, data, num_threads, flags);
  function(data);  // a team of one: the calling thread
}

int omp_get_max_threads() noexcept {
  const Gomp* gomp = current();
  return gomp ? gomp->get_max_threads() : requested_threads.load(std::memory_order_relaxed);
}

int omp_get_num_threads() noexcept {
  const Gomp* gomp = current();
  return gomp ? gomp->get_num_threads() : 1;
}

int omp_get_thread_num() noexcept {
  const Gomp* gomp = current();
  return gomp ? gomp->get_thread_num() : 0;
}

void omp_set_num_threads(int threads) noexcept {
  requested_threads.store(threads < 1 ? 1 : threads, std::memory_order_relaxed);
  if (const Gomp* gomp = libgomp_for(threads)) gomp->set_num_threads(threads);
}

}  // extern "C"
