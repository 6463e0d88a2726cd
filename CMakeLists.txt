cmake_minimum_required(VERSION 3.25)
project(chord VERSION 0.1.0 LANGUAGES CXX)

# chord: nonlinear static and dynamic analysis of framed structures.
# Thin kernel (kernel/) + run-time plugins (plugins/) loaded with Boost.DLL.

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CHORD_WERROR "Treat warnings as errors" ON)
option(CHORD_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(CHORD_BUILD_TESTS "Build the test suite" ON)
# libFuzzer executables of tests/fuzz (needs clang: configure a separate build with
# CC=clang CXX=clang++ -DCHORD_FUZZ=ON; docs/robustness.md). The replay tests are always built.
option(CHORD_FUZZ "Build the libFuzzer targets (clang)" OFF)
# Micro-benchmarks under tools/bench (Google Benchmark): OFF by default, to keep the default
# build short; tools/bench/run turns them on in the build it is given.
option(CHORD_BENCHMARKS "Build the micro-benchmarks of tools/bench (needs Google Benchmark)" OFF)
option(CHORD_MPI "Build the MPI path of chord batch when an MPI library is found" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Threads REQUIRED)
# Threads for element state determination (kernel/src/assembler.cpp); without OpenMP the
# elements are computed one after the other.
find_package(OpenMP COMPONENTS CXX)
# Optional: MPI for `mpirun -np N chord batch` (docs/batch.md); without it batch runs on
# local worker processes only.
# FindMPI stops the configuration when a compiler wrapper exists without its headers (e.g.
# openmpi-bin without libopenmpi-dev), so check first that the wrapper can include mpi.h.
if(CHORD_MPI)
  find_program(CHORD_MPICXX NAMES mpicxx mpic++ mpiCC)
  set(_chord_mpi_usable FALSE)
  if(CHORD_MPICXX)
    file(WRITE "${CMAKE_BINARY_DIR}/chord_mpi_check.cpp" "#include <mpi.h>\n")
    execute_process(COMMAND "${CHORD_MPICXX}" -E "${CMAKE_BINARY_DIR}/chord_mpi_check.cpp"
                    RESULT_VARIABLE _chord_mpi_rc OUTPUT_QUIET ERROR_QUIET)
    if(_chord_mpi_rc EQUAL 0)
      set(_chord_mpi_usable TRUE)
    endif()
  endif()
  if(_chord_mpi_usable)
    find_package(MPI COMPONENTS CXX)
  endif()
endif()
if(MPI_CXX_FOUND)
  message(STATUS "chord batch: MPI found (${MPI_CXX_LIBRARIES}), the MPI path is built")
else()
  message(STATUS "chord batch: no MPI, local worker processes only")
endif()

# Build-tree layout mirrors the install layout: bin/chord, lib/libchord_sdk.so, libchord_core.so, libchord_app.so,
# lib/chord/plugins/*.so (the built-in plugin folder, found relative to the executable).
include(GNUInstallDirs)
set(CHORD_PLUGIN_SUBDIR "${CMAKE_INSTALL_LIBDIR}/chord/plugins")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CHORD_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/${CHORD_PLUGIN_SUBDIR}")

add_library(chord_warnings INTERFACE)
target_compile_options(chord_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual)
if(CHORD_WERROR)
  target_compile_options(chord_warnings INTERFACE -Werror)
endif()
# How chord's shared libraries are linked (start-up, issue 23; docs/performance.md): calls
# and references from a library to its own functions are bound when it is linked
# (-Bsymbolic-functions: no PLT entry, no symbol lookup by the dynamic loader at start or at
# the first call; nothing in chord replaces a function of another library by interposition;
# data keep their default binding, so typeinfo and inline statics stay one per process), and
# the linker optimizes the hash tables (-O1). The read-only data share the code's segment
# (-z noseparate-code; also for the executable): two mappings a library instead of four, so
# fewer mmap calls and page faults at every start (a 64 KiB fault-around window no longer
# stops at a segment's end: 229 -> 212 faults to Lee's frame's first iteration), at the price
# of headers and constants mapped executable, as before binutils 2.31. Functions of other
# libraries are bound at load (-z now): the executable's lazy binding cost more (the
# resolver's trampoline saves the vector registers at each first call) than binding all of
# its PLT entries at once: 0.26 ms less CPU and 9 page faults fewer of Lee's frame's one-step
# run, 0.3 ms of the portal pushover, though 0.13 M instructions more; the plugins are
# loaded with RTLD_NOW anyway. With -z now the relocated data are read-only after loading
# (full RELRO). Measured and not kept: -z norelro (11 page faults and 0.1-0.4 ms of CPU fewer
# a start, at the price of a writable GOT: chord reads run files others write, so the
# hardening stays).
add_library(chord_shared_linking INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  target_link_options(chord_shared_linking INTERFACE -Wl,-O1 -Wl,-Bsymbolic-functions
                      -Wl,-z,noseparate-code -Wl,-z,now)
endif()
# The UBSan checks null, alignment and vptr are left out: they triple the compile time of the
# Eigen-heavy files (measured: 96 s -> 40 s for one test file) and ASan reports a null access
# as a SEGV with its stack anyway. -O1 -g1: sanitizer reports with file:line at a third of the
# compile time of -O2 -g.
set(CHORD_SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize=null,alignment,vptr
    -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
if(CHORD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CHORD_FUZZ=ON needs clang (CC=clang CXX=clang++), found ${CMAKE_CXX_COMPILER_ID}")
  endif()
  # Coverage instrumentation of everything the targets reach (kernel and plugins).
  add_compile_options(-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address)
endif()
if(CHORD_SANITIZE)
  add_compile_options(${CHORD_SANITIZE_FLAGS} -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports false "may be used uninitialized" inside libstdc++'s <regex> and
  # <functional> when the sanitizers change its inlining (GCC bug 105562 and relatives);
  # the Release build keeps the warning as an error.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(chord_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

include(cmake/ChordPlugin.cmake)

# Before the libraries: every plugin folder registers its own unit tests (plugins/*/tests).
if(CHORD_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(kernel)
add_subdirectory(plugins)

if(CHORD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(tools/bench)
endif()

if(CHORD_BUILD_TESTS)
  add_subdirectory(tests)
endif()
