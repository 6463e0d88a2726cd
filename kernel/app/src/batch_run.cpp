// One run of a batch: execute it in-process, keep its outputs, write and read its record.
#include <chord/app/batch.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/run_analysis.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

namespace chord {
namespace fs = std::filesystem;

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '\\')
      out += "\\\\";
    else if (c == '\n')
      out += "\\n";
    else if (c == '\t')
      out += "\\t";
    else
      out += c;
  }
  return out;
}

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '\\' || i + 1 == s.size()) {
      out += s[i];
      continue;
    }
    const char c = s[++i];
    out += c == 'n' ? '\n' : c == 't' ? '\t' : c;
  }
  return out;
}

std::string number_text(double x) {
  if (!std::isfinite(x)) return "";
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", x);
  return buffer;
}

std::vector<std::string> split(const std::string& line, char by) {
  std::vector<std::string> cells;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, by)) cells.push_back(cell);
  if (!line.empty() && line.back() == by) cells.emplace_back();
  return cells;
}

/// Kept outputs and the last time from a run's history.csv (empty texts when unavailable).
void read_outputs(const BatchPlan& plan, const fs::path& folder, RunRecord& record,
                  const std::vector<bool>& wanted) {
  std::ifstream in(folder / "history.csv");
  std::string line;
  if (!in || !std::getline(in, line)) return;
  const std::vector<std::string> names = split(line, ',');
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  };
  const int time = column("time");
  struct Acc {
    int a = -1, b = -1;
    double max = -INFINITY, min = INFINITY, max_abs = 0.0, final = NAN;
    bool any = false;
  };
  std::vector<Acc> acc(plan.outputs.size());
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    acc[k].a = column(plan.outputs[k].track);
    acc[k].b = plan.outputs[k].minus.empty() ? -2 : column(plan.outputs[k].minus);
  }
  double last_time = NAN;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    auto cell = [&](int i) {
      if (i < 0 || static_cast<std::size_t>(i) >= cells.size() || cells[i].empty())
        return std::numeric_limits<double>::quiet_NaN();
      return std::strtod(cells[i].c_str(), nullptr);
    };
    last_time = cell(time);
    for (std::size_t k = 0; k < acc.size(); ++k) {
      Acc& a = acc[k];
      if (a.a < 0 || a.b == -1) continue;
      double x = cell(a.a) - (a.b >= 0 ? cell(a.b) : 0.0);
      if (!std::isfinite(x)) continue;
      x /= plan.outputs[k].divide_by;
      a.any = true;
      a.max = std::max(a.max, x);
      a.min = std::min(a.min, x);
      a.max_abs = std::max(a.max_abs, std::abs(x));
      a.final = x;
    }
  }
  record.end_time = number_text(last_time);
  record.outputs.resize(plan.outputs.size());
  for (std::size_t k = 0; k < acc.size(); ++k) {
    if (!wanted[k] || !acc[k].any) continue;
    const std::string& of = plan.outputs[k].of;
    record.outputs[k] = number_text(of == "max"     ? acc[k].max
                                    : of == "min"   ? acc[k].min
                                    : of == "final" ? acc[k].final
                                                    : acc[k].max_abs);
  }
}

}  // namespace

std::string RunRecord::serialize(const BatchPlan& plan) const {
  std::ostringstream os;
  os << "chord-batch-record 1\n"
     << "status\t" << escape(status) << "\n"
     << "message\t" << escape(message) << "\n"
     << "end_time\t" << end_time << "\n"
     << "wall_seconds\t" << number_text(wall_seconds) << "\n";
  for (std::size_t k = 0; k < plan.outputs.size(); ++k)
    os << "output\t" << escape(plan.outputs[k].name) << "\t"
       << (k < outputs.size() ? outputs[k] : std::string()) << "\n";
  return os.str();
}

std::optional<RunRecord> RunRecord::parse(const std::string& text, const BatchPlan& plan) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line) || line != "chord-batch-record 1") return std::nullopt;
  RunRecord r;
  r.outputs.assign(plan.outputs.size(), "");
  std::map<std::string, std::string> outputs;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, '\t');
    if (cells.size() < 2) continue;
    if (cells[0] == "status") r.status = unescape(cells[1]);
    if (cells[0] == "message") r.message = unescape(cells[1]);
    if (cells[0] == "end_time") r.end_time = cells[1];
    if (cells[0] == "wall_seconds") r.wall_seconds = std::strtod(cells[1].c_str(), nullptr);
    if (cells[0] == "output" && cells.size() >= 3) outputs[unescape(cells[1])] = cells[2];
  }
  if (r.status.empty()) return std::nullopt;
  for (std::size_t k = 0; k < plan.outputs.size(); ++k)
    if (const auto it = outputs.find(plan.outputs[k].name); it != outputs.end())
      r.outputs[k] = it->second;
  return r;
}

fs::path run_folder(const fs::path& out, const PlannedRun& run) { return out / "runs" / run.id; }

void write_record(const BatchPlan& plan, const fs::path& folder, const RunRecord& record) {
  std::error_code ec;
  fs::create_directories(folder, ec);
  const fs::path tmp = folder / "batch_record.txt.tmp";
  {
    std::ofstream out(tmp);
    out << record.serialize(plan);
  }
  fs::rename(tmp, folder / "batch_record.txt", ec);
}

RunRecord execute_run(const BatchPlan& plan, const PlannedRun& run, const fs::path& folder,
                      const Registry& registry) {
  const auto start = std::chrono::steady_clock::now();
  RunRecord record;
  std::error_code ec;
  fs::remove_all(folder, ec);  // a partial earlier attempt
  fs::create_directories(folder, ec);
  {
    // What this run changes in the base run file, for the record.
    std::ofstream o(folder / "overrides.txt");
    o << "# base run file: " << plan.base_file << "\n";
    for (const Override& x : run.overrides) {
      std::string path;
      for (const std::string& p : x.path) path += (path.empty() ? "" : ".") + p;
      o << path << ": " << x.value.text() << "\n";
    }
  }
  try {
    const Value root = run_file_of(plan, run);
    RunSummary summary;
    run_analysis(root, plan.base_file, folder, true, registry, &summary, false);
    record.status = summary.status;
    record.message = summary.message;
  } catch (const std::exception& e) {
    record.status = "failed";
    record.message = e.what();
  }
  read_outputs(plan, folder, record, std::vector<bool>(plan.outputs.size(), true));
  record.outputs.resize(plan.outputs.size());
  record.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_record(plan, folder, record);
  return record;
}

std::optional<RunRecord> finished_record(const BatchPlan& plan, const fs::path& folder) {
  const std::optional<std::string> text = file_text(folder / "batch_record.txt");
  if (!text) return std::nullopt;
  std::optional<RunRecord> r = RunRecord::parse(*text, plan);
  if (!r) return r;
  std::vector<bool> missing(plan.outputs.size());
  bool any = false;
  for (std::size_t k = 0; k < plan.outputs.size(); ++k) {
    missing[k] = text->find("output\t" + escape(plan.outputs[k].name) + "\t") == std::string::npos;
    any = any || missing[k];
  }
  if (any) {
    RunRecord again = *r;
    read_outputs(plan, folder, again, missing);
    for (std::size_t k = 0; k < plan.outputs.size(); ++k)
      if (missing[k]) r->outputs[k] = again.outputs[k];
  }
  return r;
}

}  // namespace chord
