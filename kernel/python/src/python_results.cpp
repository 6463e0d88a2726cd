/// \file python_results.cpp
#include "python_results.hpp"

#include <pybind11/stl.h>

namespace py = pybind11;

namespace chord::python {
namespace {

/// Numbers cross as (bytes of doubles, rows, columns): the package makes numpy arrays of them
/// (or lists, when numpy is missing), so the module itself needs no numpy.
py::tuple array_of(const double* data, std::size_t rows, std::size_t columns) {
  return py::make_tuple(
      py::bytes(reinterpret_cast<const char*>(data), rows * columns * sizeof(double)), rows,
      columns);
}
py::tuple array_of(const std::vector<double>& v) { return array_of(v.data(), v.size(), 1); }
template <class Matrix>
py::tuple matrix_of(const Matrix& m) {  // row-major
  return array_of(m.data(), static_cast<std::size_t>(m.rows()), static_cast<std::size_t>(m.cols()));
}

}  // namespace

py::dict snapshot_dict(const StateSnapshot& s) {
  py::dict d;
  d["step"] = s.step;
  d["time"] = s.time;
  d["load_factor"] = s.has_load_factor ? py::object(py::float_(s.load_factor)) : py::none();
  d["dofs"] = s.freedom_names;
  d["node_ids"] = s.node_ids;
  d["positions"] = matrix_of(s.positions);
  d["displacements"] = matrix_of(s.displacements);
  d["reactions"] = matrix_of(s.reactions);
  py::list elements;
  for (std::size_t e = 0; e < s.element_ids.size(); ++e) {
    py::dict element;
    element["id"] = s.element_ids[e];
    element["type"] = s.element_types[e];
    element["nodes"] = s.element_nodes[e];
    py::dict report;
    for (const auto& [name, value] : s.reports[e]) report[py::str(name)] = value;
    element["report"] = report;
    Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> shape(
        static_cast<Eigen::Index>(s.deflected[e].size()), 3);
    for (std::size_t i = 0; i < s.deflected[e].size(); ++i)
      shape.row(static_cast<Eigen::Index>(i)) = s.deflected[e][i].transpose();
    element["deflected"] = matrix_of(shape);
    elements.append(element);
  }
  d["elements"] = elements;
  return d;
}

py::dict summary_dict(const RunSummary& s) {
  py::dict d;
  d["status"] = s.status;
  d["message"] = s.message;
  d["title"] = s.title;
  d["steps"] = s.steps;
  d["max_load_factor"] = s.max_load_factor;
  d["min_load_factor"] = s.min_load_factor;
  d["elements"] = s.elements;
  d["max_front"] = s.max_front;
  d["iterations"] = s.iterations;
  d["step_reductions"] = s.step_reductions;
  d["subdivisions"] = s.subdivisions;
  py::dict by_reason;  // summary.json's subdivisions_by_reason (geometric splits apart)
  for (const auto& [reason, count] : s.subdivisions_by_reason) by_reason[py::str(reason)] = count;
  d["subdivisions_by_reason"] = by_reason;
  py::list cut_short;  // summary.json's phases_cut_short (static phases handed over early)
  for (const std::string& message : s.phases_cut_short) cut_short.append(py::str(message));
  d["phases_cut_short"] = cut_short;
  d["nodes"] = s.nodes;
  d["wall_seconds"] = s.wall_seconds;
  return d;
}

/// What a finished run recorded, as Python objects (the package's Result reads this dict).
py::dict run_dict(const CapturedRun& run) {
  const RunCapture& c = *run.capture;
  const std::lock_guard lock(run.capture->mutex());
  py::dict d;
  d["exit_code"] = run.exit_code;
  d["directory"] = run.directory;
  d["interrupted"] = c.interrupted;
  d["columns"] = c.columns;
  py::dict history;
  for (std::size_t i = 0; i < c.columns.size() && i < c.history.size(); ++i)
    history[py::str(c.columns[i])] = array_of(c.history[i]);
  d["history"] = history;
  d["summary"] = summary_dict(c.summary);
  d["state_steps"] = c.state_steps;
  py::list states;
  for (const Vector& u : c.states)
    states.append(array_of(u.data(), static_cast<std::size_t>(u.size()), 1));
  d["states"] = states;
  d["dimension"] = c.dimension;
  d["final"] = c.final_state ? py::object(snapshot_dict(*c.final_state)) : py::none();
  return d;
}

}  // namespace chord::python
