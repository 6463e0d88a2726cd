/// \file step_record.cpp
#include <chord/step_record.hpp>
#include <iomanip>
#include <sstream>

namespace chord {

std::string log_number(double x, int precision) {
  std::ostringstream os;
  os << std::setprecision(precision) << x;
  return os.str();
}

void write_converged_step(ResultsWriter& results, const OutputSettings& output,
                          const Equilibrium& equilibrium, const Model& model, HistoryRow& row,
                          const DrawnState& drawn) {
  if (row.step % output.every == 0) {
    for (const Track& t : output.track) row.tracked.push_back(equilibrium.tracked(t));
    results.write_step(row);
  }
  results.write_state(row, model, drawn);
}

}  // namespace chord
