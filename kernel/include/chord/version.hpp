#pragma once
/// \file version.hpp
/// The plugin ABI version: bump whenever a header in chord/ changes a class layout or a
/// virtual interface. Plugins built against another version are refused at load time.

#define CHORD_ABI_VERSION 5

// Objects cross the kernel–plugin boundary (Eigen vectors allocated on one side, freed on
// the other), so a plugin must also agree on the address-sanitizer build, which changes
// Eigen's allocator. The exported ABI tag carries it in its lowest bit.
#if defined(__SANITIZE_ADDRESS__)
#define CHORD_ABI_SANITIZED 1
#else
#define CHORD_ABI_SANITIZED 0
#endif
#define CHORD_ABI_TAG (CHORD_ABI_VERSION * 2 + CHORD_ABI_SANITIZED)
#define CHORD_VERSION_STRING "0.1.0"
