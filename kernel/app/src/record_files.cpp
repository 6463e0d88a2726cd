/// \file record_files.cpp
/// Ground-motion records and curve files (PEER AT2, two columns) read into curves.
#include <algorithm>
#include <cctype>
#include <chord/app/record_files.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace chord {

namespace {

std::ifstream open(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(SourceMark{path, 0, 0}, "ground motion", "cannot open the file");
  return in;
}

/// The value after "KEY=" (case-insensitive), or nullptr.
const char* value_after(const std::string& upper, const std::string& line, const char* key) {
  const auto at = upper.find(key);
  if (at == std::string::npos) return nullptr;
  const auto equals = upper.find('=', at);
  return equals == std::string::npos ? nullptr : line.c_str() + equals + 1;
}

/// "NPTS= 1559, DT= .02000 SEC" or "NPTS=  12000, dt=  .00500".
bool header_values(const std::string& line, long& npts, double& dt) {
  std::string upper = line;
  for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const char* n = value_after(upper, line, "NPTS");
  const char* d = value_after(upper, line, "DT");
  if (!n || !d) return false;
  char* end = nullptr;
  npts = std::strtol(n, &end, 10);
  if (end == n) return false;
  dt = std::strtod(d, &end);
  return end != d;
}

}  // namespace

Curve read_peer_at2(const std::string& path, double scale) {
  std::ifstream in = open(path);
  return read_peer_at2(in, path, scale);
}

Curve read_peer_at2(std::istream& in, const std::string& path, double scale) {
  std::string line;
  int line_number = 0;
  long npts = -1;
  double dt = 0.0;
  while (line_number < 4 && std::getline(in, line)) {
    ++line_number;
    if (header_values(line, npts, dt)) break;
  }
  if (npts < 0)
    throw InputError(SourceMark{path, std::max(line_number, 1), 1}, "ground motion",
                     "not a PEER AT2 record: no 'NPTS= n, DT= dt' line among the first four");
  if (npts < 2 || !(dt > 0.0))
    throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                     "NPTS must be at least 2 and DT positive");
  if (!std::isfinite(dt * static_cast<double>(npts)))
    throw InputError(
        SourceMark{path, line_number, 1}, "ground motion",
        "DT = " + std::to_string(dt) + " is too large (the record's duration overflows)");
  if (npts > max_curve_points)
    throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                     "NPTS = " + std::to_string(npts) + " is more than the limit of " +
                         std::to_string(max_curve_points) + " points (docs/robustness.md)");
  std::vector<double> times, values;
  // Reserve no more than a modest block: the header is checked against the count below.
  times.reserve(static_cast<std::size_t>(std::min(npts, 1L << 16)));
  values.reserve(static_cast<std::size_t>(std::min(npts, 1L << 16)));
  while (std::getline(in, line)) {
    ++line_number;
    std::istringstream ss(line);
    std::string token;
    while (ss >> token) {
      char* end = nullptr;
      const double x = std::strtod(token.c_str(), &end);
      if (*end != '\0' || !std::isfinite(x) || !std::isfinite(x * scale))
        throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                         "'" + token + "' is not a number");
      if (static_cast<long>(values.size()) == npts)
        throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                         "more values than NPTS = " + std::to_string(npts));
      times.push_back(dt * static_cast<double>(values.size()));
      values.push_back(x * scale);
    }
  }
  if (static_cast<long>(values.size()) != npts)
    throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                     "the header says NPTS = " + std::to_string(npts) + " but the file has " +
                         std::to_string(values.size()) + " values");
  return Curve(std::move(times), std::move(values));
}

Curve read_two_column(const std::string& path, double scale) {
  std::ifstream in = open(path);
  return read_two_column(in, path, scale);
}

Curve read_two_column(std::istream& in, const std::string& path, double scale) {
  std::string line;
  int line_number = 0;
  std::vector<double> times, values;
  while (std::getline(in, line)) {
    ++line_number;
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream ss(line);
    double t = 0.0, v = 0.0;
    if (!(ss >> t >> v) || !std::isfinite(t) || !std::isfinite(v * scale))
      throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                       "expected two finite numbers (time, value)");
    if (static_cast<long>(times.size()) == max_curve_points)
      throw InputError(SourceMark{path, line_number, 1}, "ground motion",
                       "more than the limit of " + std::to_string(max_curve_points) +
                           " points (docs/robustness.md)");
    if (!times.empty() && !(t > times.back()))
      throw InputError(
          SourceMark{path, line_number, 1}, "ground motion",
          "time goes back: " + std::to_string(t) + " after " + std::to_string(times.back()));
    times.push_back(t);
    values.push_back(v * scale);
  }
  if (times.size() < 2)
    throw InputError(SourceMark{path, line_number, 1}, "ground motion", "fewer than two points");
  return Curve(std::move(times), std::move(values));
}

}  // namespace chord
