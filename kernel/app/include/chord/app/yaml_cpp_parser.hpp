#pragma once
/// \file yaml_cpp_parser.hpp
/// yaml-cpp's parser, in a library of its own (libchord_yaml_parser.so, beside
/// libchord_app.so) that yaml_reader.cpp loads only when a run file is outside the fast
/// scanner's plain subset (plain_yaml_scanner.hpp): a run of a plain file does not map
/// yaml-cpp at all (start-up, issue 23: a library costs about 10 page faults and its
/// relocations at every start). The events go to yaml-cpp's header-only EventHandler, so
/// nothing else of the application needs yaml-cpp's library.

#include <cstddef>
#include <string>

namespace YAML {
class EventHandler;
}

namespace chord {

/// The entry point's name and type in libchord_yaml_parser.so.
inline constexpr const char* yaml_cpp_parse_symbol = "chord_yaml_cpp_parse";
inline constexpr const char* yaml_cpp_parser_library = "libchord_yaml_parser.so";
using YamlCppParse = void(const std::string& text, const std::string& name,
                          YAML::EventHandler* const* handlers, std::size_t count);

}  // namespace chord
