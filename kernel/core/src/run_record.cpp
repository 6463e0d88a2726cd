/// \file run_record.cpp
#include <chord/core/run_record.hpp>
#include <iomanip>
#include <sstream>

namespace chord {

std::string log_number(double x, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << x;
  return os.str();
}

}  // namespace chord
