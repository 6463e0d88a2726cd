#pragma once
/// \file version.hpp
/// The plugin ABI tag: what must agree between chord and a plugin library for objects to
/// cross between them. Derived, not typed by hand: the hash of the SDK headers (generated at
/// configure time, abi_tag.hpp), the compiler and its version, Eigen's alignment settings
/// (which change the layout of fixed-size members) and the address-sanitizer build (which
/// changes Eigen's allocator). A plugin exports the tag of the headers and compiler it was
/// built with; the loader refuses any other.

#include <Eigen/Core>
#include <chord/abi_tag.hpp>

#if defined(__SANITIZE_ADDRESS__)
#define CHORD_ABI_SANITIZED 1
#else
#define CHORD_ABI_SANITIZED 0
#endif

#define CHORD_ABI_STRINGIFY_(x) #x
#define CHORD_ABI_STRINGIFY(x) CHORD_ABI_STRINGIFY_(x)

/// e.g. "sdk 3f2a9c1d4e5b6a7f; cxx 12.2.0; eigen align 16/16; asan 0"
#define CHORD_ABI_TAG                                                                  \
  "sdk " CHORD_SDK_HASH "; cxx " __VERSION__                                           \
  "; eigen align " CHORD_ABI_STRINGIFY(EIGEN_MAX_ALIGN_BYTES) "/" CHORD_ABI_STRINGIFY( \
      EIGEN_MAX_STATIC_ALIGN_BYTES) "; asan " CHORD_ABI_STRINGIFY(CHORD_ABI_SANITIZED)

#define CHORD_VERSION_STRING "0.1.0"
