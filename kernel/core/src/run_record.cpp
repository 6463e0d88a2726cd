/// \file run_record.cpp
#include <algorithm>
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

void append_field(std::string& line, std::string_view text, int width) {
  if (static_cast<std::size_t>(std::max(width, 0)) > text.size())
    line.append(static_cast<std::size_t>(width) - text.size(), ' ');
  line.append(text);
}

void append_field(std::string& line, long value, int width) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value);
  append_field(line, std::string_view(buffer, static_cast<std::size_t>(end.ptr - buffer)), width);
}

std::string progress_step_line(const HistoryRow& row, int step_width, std::string_view segment,
                               std::string_view quantity, double value, int value_width) {
  std::string line = "step ";
  append_field(line, row.step, step_width);
  line += "  ";
  line += segment;
  line += ' ';
  append_field(line, row.phase);
  line += "  level ";
  append_field(line, row.level);
  line += "  ";
  line += quantity;
  line += ' ';
  append_field(line, log_number(value, 8), value_width);
  line += "  iterations ";
  append_field(line, row.iterations, 2);
  line += "  norm ";
  line += log_number(row.norm, 3);
  return line;
}

}  // namespace chord
