#pragma once
/// \file text_checks.hpp
/// Checks of run-file text that ends up in file names, the run report or plot scripts
/// (issue 20): no control characters (a newline in a path or title is a typing accident or
/// an attempt to inject commands).

#include <chord/value.hpp>
#include <string>

namespace chord {

/// Throws InputError at `v` naming `entity` when its text holds a control character
/// (bytes 0x00-0x1f, 0x7f), with the character's position.
void reject_control_characters(const Value& v, const std::string& entity);

}  // namespace chord
