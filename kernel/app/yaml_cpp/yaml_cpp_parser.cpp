// libchord_yaml_parser.so: yaml-cpp's parser over a run file's text (yaml_cpp_parser.hpp).

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/parser.h>

#include <chord/app/yaml_cpp_parser.hpp>
#include <chord/errors.hpp>
#include <istream>
#include <streambuf>

namespace {

/// An input stream over `text` without copying it.
class TextBuffer : public std::streambuf {
 public:
  explicit TextBuffer(const std::string& text) {
    char* begin = const_cast<char*>(text.data());
    setg(begin, begin, begin + text.size());
  }
};

}  // namespace

/// Gives the events of the text's documents, in order, to handlers[0 .. count): a handler's
/// exceptions pass through; a syntax error is an InputError at its place in `name`.
extern "C" __attribute__((visibility("default"))) void chord_yaml_cpp_parse(
    const std::string& text, const std::string& name, YAML::EventHandler* const* handlers,
    std::size_t count) {
  try {
    TextBuffer buffer(text);
    std::istream in(&buffer);
    YAML::Parser parser(in);
    for (std::size_t i = 0; i < count; ++i) parser.HandleNextDocument(*handlers[i]);
  } catch (const YAML::Exception& e) {
    throw chord::InputError(chord::SourceMark{name, e.mark.line + 1, e.mark.column + 1}, "",
                            "YAML syntax: " + e.msg);
  }
}
