#include <algorithm>
#include <charconv>
#include <chord/app/results.hpp>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace chord {

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out;
}

namespace {
/// x as `%.12g` writes it (std::to_chars, general format, precision 12: the same characters
/// without a stream and its locale a number), "null" when not finite (JSON).
void append_number(std::string& out, double x) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x, std::chars_format::general, 12);
  out.append(buffer, end.ptr);
}

std::string number(double x) {
  std::string out;
  append_number(out, x);
  return out;
}

void append_integer(std::string& out, long long x) {
  char buffer[24];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x);
  out.append(buffer, end.ptr);
}
}  // namespace

ResultsWriter::ResultsWriter(std::filesystem::path directory,
                             const std::vector<std::string>& track_names, bool quiet)
    : directory_(std::move(directory)),
      quiet_(quiet),
      display_(std::cout, ProgressDisplay::mode_for_stdout(quiet)) {
  std::error_code ec;
  std::filesystem::create_directories(directory_, ec);
  if (ec)
    throw OutputFolderError("cannot create the results folder '" + directory_.string() +
                            "': " + ec.message());
  try {
    history_ = OutputFile(directory_ / "history.csv", OutputFile::Mode::truncate);
    progress_ = OutputFile(directory_ / "progress.log", OutputFile::Mode::truncate);
  } catch (const OutputError& e) {
    throw OutputFolderError(std::string(e.what()) + " (the results folder is not usable)");
  }
  // A summary or report of an earlier run in this folder would describe this one.
  for (const char* stale : {"summary.json", "report.md"})
    std::filesystem::remove(directory_ / stale, ec);
  std::string header = "step,phase,time,load_factor,level,iterations,norm";
  for (const auto& n : track_names) header += ',' + n;
  history_.write(header + '\n');
}

ResultsWriter::ResultsWriter(std::filesystem::path directory, bool quiet,
                             const ResultsCheckpoint& at)
    : directory_(std::move(directory)),
      quiet_(quiet),
      display_(std::cout, ProgressDisplay::mode_for_stdout(quiet)),
      resumed_(at) {
  auto cut = [&](const char* name, std::uint64_t bytes, OutputFile& stream) {
    const std::filesystem::path path = directory_ / name;
    std::error_code ec;
    const auto size = std::filesystem::file_size(path, ec);
    if (ec || size < bytes)
      throw std::runtime_error("cannot resume: '" + path.string() +
                               "' is shorter than at the checkpoint (" + std::to_string(bytes) +
                               " bytes)");
    std::filesystem::resize_file(path, bytes, ec);
    if (ec) throw std::runtime_error("cannot resume: cannot cut back '" + path.string() + "'");
    stream = OutputFile(path, OutputFile::Mode::append);
  };
  cut("history.csv", at.history_bytes, history_);
  cut("progress.log", at.progress_bytes, progress_);
}

double ResultsWriter::wall_seconds() const {
  return (resumed_ ? resumed_->wall_seconds : 0.0) +
         std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

ResultsCheckpoint ResultsWriter::checkpoint() {
  ResultsCheckpoint at;  // every write went through at once (output_file.hpp)
  at.wall_seconds = wall_seconds();
  at.history_bytes = std::filesystem::file_size(directory_ / "history.csv");
  at.progress_bytes = std::filesystem::file_size(directory_ / "progress.log");
  if (vtk_) {
    at.vtk_collection = vtk_->collection_text();
    at.vtk_files = vtk_->files();
    at.vtk_last_step = last_written_;
    at.vtk_last_time = last_written_time_;
    at.seen_load_factor = last_seen_.has_load_factor;
    at.seen_load_factor_value = last_seen_.load_factor;
    at.last_increment = last_increment_;
    at.largest_increment = largest_increment_;
  }
  return at;
}

void ResultsWriter::write_step(const HistoryRow& row) {
  std::string& line = history_line_;  // kept between steps: no allocation once it has grown
  line.clear();
  append_integer(line, row.step);
  line += ',';
  append_integer(line, row.phase);
  line += ',';
  append_number(line, row.time);
  line += ',';
  if (row.has_load_factor) append_number(line, row.load_factor);
  line += ',';
  append_integer(line, row.level);
  line += ',';
  append_integer(line, row.iterations);
  line += ',';
  append_number(line, row.norm);
  for (double x : row.tracked) {
    line += ',';
    append_number(line, x);
  }
  line += '\n';
  history_.write(line);
}

void ResultsWriter::enable_vtk(const VtkThinning& thinning, int segments) {
  vtk_thinning_ = thinning;
  vtk_segments_ = segments;
  vtk_ = std::make_unique<VtkSeries>(directory_ / "vtk", "step", directory_ / "steps.pvd", segments,
                                     !resumed_.has_value());
  if (resumed_) {
    vtk_->restore(resumed_->vtk_collection, resumed_->vtk_files);
    last_written_ = resumed_->vtk_last_step;
    last_written_time_ = resumed_->vtk_last_time;
    last_seen_.has_load_factor = resumed_->seen_load_factor;
    last_seen_.load_factor = resumed_->seen_load_factor_value;
    last_increment_ = resumed_->last_increment;
    largest_increment_ = resumed_->largest_increment;
  }
}

bool ResultsWriter::load_factor_turned(const HistoryRow& row) {
  if (!row.has_load_factor || !last_seen_.has_load_factor || row.step == 0) return false;
  const double increment = row.load_factor - last_seen_.load_factor;
  largest_increment_ = std::max(largest_increment_, std::abs(increment));
  // Changes within round-off of the largest increment have no direction (a plateau).
  if (std::abs(increment) <= 1e-6 * largest_increment_) return false;
  const bool turned = last_increment_ != 0.0 && (increment > 0) != (last_increment_ > 0);
  last_increment_ = increment;
  return turned;
}

void ResultsWriter::write_state(const HistoryRow& row, const Model& model,
                                const DrawnState& state) {
  if (!vtk_) return;
  bool wanted = vtk_thinning_.due_after(row.step, row.time, last_written_, last_written_time_);
  if (vtk_thinning_.keeps_notable()) {
    const bool turned = vtk_thinning_.load_turns() && load_factor_turned(row);
    wanted = wanted || row.notable || turned;
  }
  last_seen_ = SeenStep{row.step, row.phase, row.time, row.load_factor, row.has_load_factor};
  if (wanted) write_vtk(last_seen_, model, state);
}

void ResultsWriter::end_segment(const Model& model, const DrawnState& state) {
  if (!vtk_ || !vtk_thinning_.keeps_notable() || last_seen_.step < 0 ||
      last_written_ == last_seen_.step)
    return;
  write_vtk(last_seen_, model, state);
}

void ResultsWriter::write_vtk(const SeenStep& s, const Model& model, const DrawnState& state) {
  std::vector<std::pair<std::string, double>> globals{{"step", static_cast<double>(s.step)},
                                                      {"phase", static_cast<double>(s.phase)},
                                                      {"time", s.time}};
  if (s.has_load_factor) globals.emplace_back("load_factor", s.load_factor);
  vtk_->write(model, s.step, s.time, globals, state);
  last_written_ = s.step;
  last_written_time_ = s.time;
}

void ResultsWriter::log(const std::string& line) {
  log_file_only(line);
  if (quiet_) return;
  display_.interrupt();
  std::cout << line << '\n' << std::flush;
  display_.resume();
}

void ResultsWriter::log_file_only(const std::string& line) { progress_.write(line + '\n'); }

void ResultsWriter::write_summary(const RunSummary& s) {
  std::ostringstream os;
  os << "{\n"
     << "  \"status\": \"" << s.status << "\",\n"
     << "  \"message\": \"" << json_escape(s.message) << "\",\n"
     << "  \"title\": \"" << json_escape(s.title) << "\",\n"
     << "  \"steps\": " << s.steps << ",\n"
     << "  \"max_load_factor\": " << number(s.max_load_factor) << ",\n"
     << "  \"min_load_factor\": " << number(s.min_load_factor) << ",\n"
     << "  \"elements\": {";
  bool first = true;
  for (const auto& [type, count] : s.elements) {
    os << (first ? "" : ", ") << '"' << json_escape(type) << "\": " << count;
    first = false;
  }
  os << "},\n"
     << "  \"max_front\": " << s.max_front << ",\n"
     << "  \"iterations\": " << s.iterations << ",\n"
     << "  \"step_reductions\": " << s.step_reductions << ",\n"
     << "  \"subdivisions\": " << s.subdivisions << ",\n";
  // Only when an element gave a reason: runs without one keep the summary they had.
  if (!s.subdivisions_by_reason.empty()) {
    os << "  \"subdivisions_by_reason\": {";
    first = true;
    for (const auto& [reason, count] : s.subdivisions_by_reason) {
      os << (first ? "" : ", ") << '"' << json_escape(reason) << "\": " << count;
      first = false;
    }
    os << "},\n";
  }
  if (!s.phases_cut_short.empty()) {  // only then: other runs keep the summary they had
    os << "  \"phases_cut_short\": [";
    first = true;
    for (const std::string& message : s.phases_cut_short) {
      os << (first ? "" : ", ") << '"' << json_escape(message) << '"';
      first = false;
    }
    os << "],\n";
  }
  os << "  \"nodes\": " << s.nodes << ",\n"
     << "  \"wall_seconds\": " << number(s.wall_seconds) << "\n}\n";
  write_file_atomically(directory_ / "summary.json", os.str());
}

}  // namespace chord
