/// \file run_record.cpp
#include <charconv>
#include <chord/core/run_record.hpp>
#include <iomanip>
#include <sstream>

namespace chord {

std::string log_number(double x, int precision) {
  // As `os << std::setprecision(precision) << x` writes it (printf's %.*g), without a stream.
  char buffer[64];
  const auto end =
      std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, precision);
  if (end.ec != std::errc()) {
    std::ostringstream os;  // a precision too large for the buffer
    os << std::setprecision(precision) << x;
    return os.str();
  }
  return std::string(buffer, end.ptr);
}

}  // namespace chord
