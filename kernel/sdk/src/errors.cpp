#include <chord/errors.hpp>

namespace chord {

std::string SourceMark::str() const {
  if (file.empty() && line == 0) return "<input>";
  if (line == 0) return file;
  return file + ":" + std::to_string(line) + ":" + std::to_string(column);
}

namespace {
std::string compose(const SourceMark& mark, const std::string& entity, const std::string& message) {
  std::string text = mark.str() + ": ";
  if (!entity.empty()) text += entity + ": ";
  return text + message;
}
}  // namespace

InputError::InputError(SourceMark mark, std::string entity, const std::string& message)
    : std::runtime_error(compose(mark, entity, message)),
      mark_(std::move(mark)),
      entity_(std::move(entity)),
      detail_(message) {}

}  // namespace chord
