#include <algorithm>
#include <chord/app/file_text.hpp>
#include <chord/app/output_file.hpp>
#include <chord/app/run_report.hpp>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

namespace chord {
namespace {

constexpr std::size_t kMaxListed = 40;  // lines of a kind listed before "... and N more"

bool contains(std::string_view line, const char* word) {
  return line.find(word) != std::string_view::npos;
}

void list(std::ostream& md, const std::vector<std::string>& lines) {
  for (std::size_t i = 0; i < lines.size() && i < kMaxListed; ++i) md << "    " << lines[i] << "\n";
  if (lines.size() > kMaxListed) md << "    ... and " << lines.size() - kMaxListed << " more\n";
}

}  // namespace

std::filesystem::path write_run_report(const std::filesystem::path& directory, const RunSummary& s,
                                       const ReportInputs& in) {
  std::ostringstream md;
  md << "# " << (s.title.empty() ? in.run_file.stem().string() : s.title) << "\n\n"
     << "Run file `" << in.run_file.string() << "`, " << in.analysis_type << " analysis.\n\n"
     << "## Summary\n\n"
     << "| | |\n|---|---|\n"
     << "| status | **" << s.status << "** — " << s.message << " |\n"
     << "| steps | " << s.steps << " |\n"
     << "| iterations | " << s.iterations << " |\n"
     << "| step reductions | " << s.step_reductions << " |\n";
  if (in.analysis_type == "static")
    md << "| load factor | " << std::setprecision(8) << s.min_load_factor << " to "
       << s.max_load_factor << " |\n";
  md << "| maximum front | " << s.max_front << " nodes |\n"
     << "| wall time | " << std::setprecision(3) << s.wall_seconds << " s |\n\n";

  md << "## Elements\n\n| type | at the start | at the end |\n|---|---|---|\n";
  std::set<std::string> types;
  for (const auto& [t, n] : in.elements_at_start) types.insert(t);
  for (const auto& [t, n] : s.elements) types.insert(t);
  for (const std::string& t : types) {
    const auto a = in.elements_at_start.find(t);
    const auto b = s.elements.find(t);
    md << "| " << t << " | " << (a == in.elements_at_start.end() ? 0 : a->second) << " | "
       << (b == s.elements.end() ? 0 : b->second) << " |\n";
  }
  md << "\n";

  md << "## Plots\n\n";
  // Each picture once: its SVG (chord's own, any browser shows it), else its PNG.
  std::map<std::string, std::filesystem::path> pictures;
  std::error_code ec;
  if (std::filesystem::is_directory(directory / "plots", ec))
    for (const auto& e : std::filesystem::directory_iterator(directory / "plots", ec)) {
      const std::string extension = e.path().extension().string();
      if (extension == ".svg" || (extension == ".png" && !pictures.count(e.path().stem().string())))
        pictures[e.path().stem().string()] = e.path();
    }
  if (!in.plots_note.empty()) md << in.plots_note << "\n\n";
  for (const auto& [stem, p] : pictures)
    md << "![" << stem << "](plots/" << p.filename().string() << ")\n\n";

  md << "## ParaView\n\n";
  bool any_vtk = false;
  for (const char* f : {"steps.pvd", "modes.pvd"})
    if (std::filesystem::exists(directory / f, ec)) {
      md << "Open `" << (directory / f).string() << "` in ParaView (the deflected shape: "
         << "filter Warp By Vector on `displacement`, scale 1).\n\n";
      any_vtk = true;
    }
  if (!any_vtk) md << "No ParaView files (output: vtk: false).\n\n";

  // Warnings and events from the human log.
  std::vector<std::string> warnings, events;
  long reductions = 0;
  if (const std::optional<std::string> log = file_text(directory / "progress.log")) {
    std::string_view rest = *log;
    while (!rest.empty()) {
      const auto end = rest.find('\n');
      const std::string_view line = rest.substr(0, end);
      rest.remove_prefix(end == std::string_view::npos ? rest.size() : end + 1);
      // A converged step's line ("step     1  phase 1 ..." or "step 1  time ..."): numbers
      // only, most of the log; the events and warnings are the other lines.
      if (line.size() > 5 && line.compare(0, 5, "step ") == 0 &&
          (line[5] == ' ' || (line[5] >= '0' && line[5] <= '9')))
        continue;
      if (contains(line, "step terminated at level") || contains(line, "step reduced to level")) {
        ++reductions;
      } else if (contains(line, "warning") || contains(line, "terminated") ||
                 contains(line, "failed") || contains(line, "not positive definite") ||
                 contains(line, "limit point") || contains(line, "skipped")) {
        warnings.emplace_back(line);
      } else if (line.rfind("  element ", 0) == 0 || contains(line, "control switched") ||
                 contains(line, "automatic control:") || contains(line, "stop condition") ||
                 contains(line, "subdivi")) {
        events.emplace_back(line.rfind("  ", 0) == 0 ? line.substr(2) : line);
      }
    }
  }
  md << "## Warnings\n\n";
  if (warnings.empty()) md << "None.\n\n";
  list(md, warnings);
  if (!warnings.empty()) md << "\n";
  md << "## Events\n\n";
  if (reductions > 0) md << s.step_reductions << " step reductions (each one in progress.log).\n\n";
  if (events.empty() && reductions == 0) md << "None.\n\n";
  list(md, events);
  if (!events.empty()) md << "\n";

  md << "## Run file\n\n```yaml\n";
  if (const std::optional<std::string> run = file_text(in.run_file)) {
    md << *run;
    if (!run->empty() && run->back() != '\n') md << "\n";  // each line ends with one
  }
  md << "```\n";

  const std::filesystem::path path = directory / "report.md";
  write_derived_file(path, md.str());  // drawn again from the results
  return path;
}

}  // namespace chord
