#include <chord/app/text_checks.hpp>
#include <cstdio>

namespace chord {

void reject_control_characters(const Value& v, const std::string& entity) {
  const std::string& text = v.text();
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c != 0x7f) continue;
    char code[8];
    std::snprintf(code, sizeof code, "0x%02x", c);
    throw InputError(v.mark(), entity,
                     std::string("control character ") + code + " at character " +
                         std::to_string(i + 1) +
                         ": not allowed here (a path or a title is one "
                         "line of printable text)");
  }
}

}  // namespace chord
