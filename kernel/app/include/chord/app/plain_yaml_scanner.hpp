#pragma once
/// \file plain_yaml_scanner.hpp
/// A fast reader of the plain YAML that run files are written in (issue 23): block maps of
/// plain keys, block sequences, flow collections (also over several lines), plain scalars,
/// comments. It gives the parser events yaml-cpp gives, with the same marks, and stops at
/// anything else (quoted scalars, anchors, tags, multi-line scalars, tabs, syntax errors, ...)
/// so that the caller reads the text with yaml-cpp instead: the fast path never decides what
/// a text means.

#include <string>

namespace YAML {
class EventHandler;
}

namespace chord {

/// Emits to `handler` yaml-cpp's events for the whole of `text` and returns true when the
/// text is in the plain subset; returns false (some events may have been emitted) at the
/// first thing outside it. Exceptions thrown by `handler` pass through.
bool scan_plain_yaml(const std::string& text, YAML::EventHandler& handler);

}  // namespace chord
