#pragma once
/// \file version.hpp
/// The plugin ABI version: bump whenever a header in chord/ changes a class layout or a
/// virtual interface. Plugins built against another version are refused at load time.

#define CHORD_ABI_VERSION 1
#define CHORD_VERSION_STRING "0.1.0"
