#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <chord/app/decimal_fast_path.hpp>
#include <chord/app/file_text.hpp>
#include <chord/app/output_file.hpp>
#include <chord/app/plot_thinning.hpp>
#include <chord/app/plots.hpp>
#include <chord/app/svg_chart.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string_view>

extern char** environ;

namespace chord {
namespace {

std::vector<std::string> split_csv(std::string_view line) {
  std::vector<std::string> out;
  while (!line.empty()) {
    const auto comma = line.find(',');
    out.emplace_back(line.substr(0, comma));
    if (comma == std::string_view::npos) return out;
    line.remove_prefix(comma + 1);
    if (line.empty()) out.emplace_back();  // a last empty cell
  }
  return out;
}

/// The lines of a text (without their '\n'), one after the other: next() is false at the end.
class Lines {
 public:
  explicit Lines(std::string_view text) : rest_(text) {}
  bool next(std::string_view& line) {
    if (rest_.empty()) return false;
    const auto end = rest_.find('\n');
    line = rest_.substr(0, end);
    rest_.remove_prefix(end == std::string_view::npos ? rest_.size() : end + 1);
    return true;
  }

 private:
  std::string_view rest_;
};

// No text from a run file or a results folder reaches the script as code (issue 20, defect
// 4): gnuplot runs in the plots folder on fixed file names (quoted() only ever quotes names
// chord makes up), and labels are single-quoted strings — gnuplot substitutes backquotes
// (`command`) in double-quoted strings but not in single-quoted ones — with control
// characters (a newline would end the command) replaced by '?'.

/// A gnuplot single-quoted string (a quote is doubled, control characters replaced).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += '?';
    else
      out += c;
  }
  return out + "'";
}

/// A label (title, axis name): the same single-quoted string.
std::string label(const std::string& s) { return quoted(s); }

/// Safe file name part of a column name.
std::string file_part(const std::string& name) {
  std::string out;
  for (char c : name)
    out +=
        (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_') ? c : '_';
  return out;
}

/// Emit the commands that draw `body` (set labels, plot) as `stem`.png in the plots folder
/// (gnuplot's working directory), `stem` made by file_part.
void png_commands(std::ostream& gp, const std::string& stem, const std::string& body) {
  gp << "set terminal @PNG size " << kPlotWidth << "," << kPlotHeight << " noenhanced\n"
     << "set output " << quoted(stem + ".png") << "\n"
     << body << "unset output\n\n";
}

/// One picture: the gnuplot commands of its PNG and the panels of its SVG.
struct Picture {
  std::string stem, gnuplot_body;
  std::vector<SvgPanel> panels;
};

/// Run gnuplot in `folder` on its plots.gp, its output to `log`; true on exit status 0.
bool run_gnuplot(const std::filesystem::path& gnuplot, const std::filesystem::path& folder,
                 const std::filesystem::path& log, std::string& message) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, folder.c_str());
  const std::string program = gnuplot.string(), file = "plots.gp";
  std::vector<char*> argv{const_cast<char*>(program.c_str()), const_cast<char*>(file.c_str()),
                          nullptr};
  pid_t pid = 0;
  const int rc = posix_spawn(&pid, program.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    message = "cannot start " + program;
    return false;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    message = "gnuplot failed (see " + log.string() + ")";
    return false;
  }
  return true;
}

/// The value of attribute `name` in `tag` ("" when absent).
std::string attribute(const std::string& tag, const std::string& name) {
  const auto at = tag.find(" " + name + "=\"");
  if (at == std::string::npos) return {};
  const auto begin = at + name.size() + 3;
  return tag.substr(begin, tag.find('"', begin) - begin);
}

template <class T>
void append_values(const std::string& xml, std::size_t block, std::vector<double>& out) {
  std::uint64_t bytes = 0;
  if (block + sizeof bytes > xml.size()) return;
  std::memcpy(&bytes, xml.data() + block, sizeof bytes);
  if (block + sizeof bytes + bytes > xml.size()) return;
  for (std::size_t i = 0; i < bytes / sizeof(T); ++i) {
    T v{};
    std::memcpy(&v, xml.data() + block + sizeof bytes + i * sizeof(T), sizeof(T));
    out.push_back(static_cast<double>(v));
  }
}

/// The values of the DataArray whose tag contains `at`: ASCII between the '>' and the next
/// "</DataArray>", or appended raw binary (vtk_output.cpp: UInt64 block headers).
std::vector<double> array_numbers(const std::string& xml, std::size_t at) {
  std::vector<double> out;
  if (at == std::string::npos) return out;
  const auto start = xml.rfind('<', at);  // `at` may point inside the tag (at its Name)
  const std::string tag = xml.substr(start, xml.find('>', at) - start);
  if (attribute(tag, "format") == "appended") {
    const auto marker = xml.find('_', xml.find("<AppendedData"));
    if (marker == std::string::npos || attribute(tag, "offset").empty()) return out;
    const std::size_t block = marker + 1 + std::stoul(attribute(tag, "offset"));
    const std::string type = attribute(tag, "type");
    if (type == "Float64") append_values<double>(xml, block, out);
    if (type == "Int64") append_values<std::int64_t>(xml, block, out);
    if (type == "UInt8") append_values<std::uint8_t>(xml, block, out);
    for (double& x : out)
      if (!std::isfinite(x)) x = 0.0;  // nan/inf: drawn at the initial position
    return out;
  }
  const auto begin = xml.find('>', at), end = xml.find("</DataArray>", at);
  if (begin == std::string::npos || end == std::string::npos || end < begin) return out;
  std::istringstream is(xml.substr(begin + 1, end - begin - 1));
  std::string token;
  while (is >> token) {
    try {
      out.push_back(std::stod(token));
    } catch (const std::exception&) {
      out.push_back(0.0);  // nan/inf: drawn at the initial position
    }
  }
  return out;
}

/// The lines of a .vtu file written by vtk_output.cpp: each cell's points at the initial
/// position and moved by `scale`·displacement; its field data; whether it lies in z = 0.
struct DrawnLines {
  std::vector<std::vector<std::array<double, 3>>> initial, moved;
  std::map<std::string, double> globals;
  bool planar = true;
  double extent = 0.0;  ///< largest coordinate range
};

DrawnLines read_drawn_lines(const std::filesystem::path& vtu, double scale_of_extent) {
  DrawnLines lines;
  const std::optional<std::string> text = file_text(vtu);
  if (!text) return lines;
  const std::string& xml = *text;
  const auto field_end = xml.find("</FieldData>");
  for (auto at = xml.find("<DataArray"); at != std::string::npos && at < field_end;
       at = xml.find("<DataArray", at + 1)) {
    const auto name = xml.find("Name=\"", at) + 6;
    const std::vector<double> v = array_numbers(xml, at);
    if (!v.empty()) lines.globals[xml.substr(name, xml.find('"', name) - name)] = v[0];
  }
  const std::vector<double> points =
      array_numbers(xml, xml.find("<DataArray", xml.find("<Points>")));
  const std::vector<double> moves = array_numbers(xml, xml.find("Name=\"displacement\""));
  const std::vector<double> connectivity = array_numbers(xml, xml.find("Name=\"connectivity\""));
  const std::vector<double> offsets = array_numbers(xml, xml.find("Name=\"offsets\""));
  if (points.empty() || moves.size() != points.size()) return lines;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < points.size(); ++i) {
    lo[i % 3] = std::min(lo[i % 3], points[i]);
    hi[i % 3] = std::max(hi[i % 3], points[i]);
  }
  for (int k = 0; k < 3; ++k) lines.extent = std::max(lines.extent, hi[k] - lo[k]);
  double largest = 0.0;
  for (double m : moves) largest = std::max(largest, std::abs(m));
  // Mode shapes (normalised to 1) are drawn at a tenth of the structure's size.
  const double scale =
      scale_of_extent > 0.0 && largest > 0.0 ? scale_of_extent * lines.extent / largest : 1.0;
  std::size_t begin = 0;
  for (double o : offsets) {
    const auto end = static_cast<std::size_t>(o);
    if (end <= begin + 1 || end > connectivity.size()) {
      begin = end;
      continue;  // vertices (masses) are not drawn
    }
    std::vector<std::array<double, 3>> a, b;
    for (std::size_t c = begin; c < end; ++c) {
      const auto p = static_cast<std::size_t>(connectivity[c]);
      if (3 * p + 2 >= points.size()) break;
      std::array<double, 3> x{points[3 * p], points[3 * p + 1], points[3 * p + 2]}, y = x;
      for (int k = 0; k < 3; ++k)
        y[static_cast<std::size_t>(k)] += scale * moves[3 * p + static_cast<std::size_t>(k)];
      if (x[2] != 0.0 || y[2] != 0.0) lines.planar = false;
      a.push_back(x);
      b.push_back(y);
    }
    lines.initial.push_back(a);
    lines.moved.push_back(b);
    begin = end;
  }
  return lines;
}

/// `file` entries of a .pvd collection, in order.
std::vector<std::string> collection_files(const std::filesystem::path& pvd) {
  std::vector<std::string> out;
  const std::optional<std::string> text = file_text(pvd);
  if (!text) return out;
  Lines lines(*text);
  std::string_view line;
  while (lines.next(line)) {
    const auto at = line.find("file=\"");
    if (at == std::string_view::npos) continue;
    const auto end = line.find('"', at + 6);
    out.emplace_back(line.substr(at + 6, end == std::string_view::npos ? end : end - at - 6));
  }
  return out;
}

std::string blocks(const std::vector<std::vector<std::array<double, 3>>>& lines) {
  std::ostringstream os;
  os << std::setprecision(10);
  for (const auto& line : lines) {
    for (const auto& p : line) os << p[0] << ',' << p[1] << ',' << p[2] << '\n';
    os << "\n\n";  // two blank lines: separate data sets (one blank would join them in splot)
  }
  return os.str();
}

/// A shape's lines as SVG curves: in its plane, or projected as gnuplot's default 3D view
/// (`set view 60,30`: turned 30° about z, then tilted 60° about the screen's x axis).
std::vector<SvgCurve> svg_lines(const std::vector<std::vector<std::array<double, 3>>>& lines,
                                bool planar, const SvgCurve& style) {
  constexpr double kDegree = 3.14159265358979323846 / 180.0;
  const double cz = std::cos(30 * kDegree), sz = std::sin(30 * kDegree);
  const double cx = std::cos(60 * kDegree), sx = std::sin(60 * kDegree);
  std::vector<SvgCurve> out;
  for (const auto& line : lines) {
    SvgCurve c = style;
    for (const auto& p : line) {
      if (planar) {
        c.points.push_back({p[0], p[1]});
        continue;
      }
      const double u = p[0] * cz - p[1] * sz, depth = p[0] * sz + p[1] * cz;
      c.points.push_back({u, p[2] * sx + depth * cx});
    }
    out.push_back(std::move(c));
  }
  return out;
}

/// The initial (grey, dashed) and the moved shape of a .vtu.
void shape_picture(const std::filesystem::path& folder, const std::string& stem,
                   const DrawnLines& lines, const std::string& title,
                   std::map<std::filesystem::path, std::string>* data,
                   std::vector<Picture>& pictures) {
  if (lines.moved.empty()) return;
  const std::string before = stem + "_initial.csv", after = stem + ".csv";
  if (data) {  // gnuplot's data (PNG)
    (*data)[folder / before] = blocks(lines.initial);
    (*data)[folder / after] = blocks(lines.moved);
  }
  std::ostringstream body;  // gnuplot's commands (PNG)
  if (data) {
    body << "set title " << label(title) << "\n";
    if (lines.planar)
      body << "set size ratio -1\nset xlabel 'x'\nset ylabel 'y'\nplot " << quoted(before)
           << " using 1:2 with lines linecolor rgb '#a0a0a0' dashtype 2, " << quoted(after)
           << " using 1:2 with lines linestyle 1\nset size noratio\n";
    else
      body << "set view equal xyz\nset xlabel 'x'\nset ylabel 'y'\nset zlabel 'z'\nsplot "
           << quoted(before) << " using 1:2:3 with lines linecolor rgb '#a0a0a0' dashtype 2, "
           << quoted(after) << " using 1:2:3 with lines linestyle 1\nset view noequal\n";
  }
  SvgPanel panel;
  panel.title = title;
  panel.equal_scale = true;
  if (lines.planar) {
    panel.x_label = "x";
    panel.y_label = "y";
  } else {
    panel.numbered = false;  // a projection: the numbers of no axis
    panel.title += " (3D view)";
  }
  SvgCurve initial;
  initial.colour = "#a0a0a0";
  initial.width = 1.0;
  initial.dashed = true;
  panel.curves = svg_lines(lines.initial, lines.planar, initial);
  for (SvgCurve& c : svg_lines(lines.moved, lines.planar, SvgCurve{}))
    panel.curves.push_back(std::move(c));
  pictures.push_back(Picture{stem, body.str(), {std::move(panel)}});
}

/// The numbers of a CSV line into `out` (empty or unreadable cells: NaN). With `wanted`,
/// only the cells it marks are read (the others are NaN): a long history has many rows.
void csv_numbers(std::string_view line, std::vector<double>& out,
                 const std::vector<bool>* wanted = nullptr) {
  out.clear();
  const char* at = line.data();
  const char* const end = at + line.size();
  while (true) {
    const char* comma = std::find(at, end, ',');
    double v = std::nan("");
    const bool read = !wanted || (out.size() < wanted->size() && (*wanted)[out.size()]);
    if (read && comma > at && !decimal_fast_path(at, comma, v) &&
        std::from_chars(at, comma, v).ec != std::errc())
      v = std::nan("");
    out.push_back(v);
    if (comma == end) break;
    at = comma + 1;
  }
}

/// Load factor against each tracked column (static), each tracked column against time
/// (time histories and dynamics), from history.csv.
void history_pictures(const std::filesystem::path& history, const std::filesystem::path& folder,
                      std::map<std::filesystem::path, std::string>* data,
                      std::vector<Picture>& pictures) {
  const std::optional<std::string> csv = file_text(history);
  if (!csv) return;
  Lines lines(*csv);
  std::string_view header_line, line;
  lines.next(header_line);
  const std::vector<std::string> header = split_csv(header_line);
  std::vector<std::string> first;
  long rows = 0;
  while (lines.next(line))
    if (!line.empty() && rows++ == 0) first = split_csv(line);
  if (rows == 0 || header.size() < 7) return;
  const bool static_run = first.size() > 3 && !first[3].empty();
  struct Curve {
    std::string stem, title, x_label, y_label;
    std::size_t x, y;  // 0-based columns
  };
  std::vector<Curve> curves;
  if (static_run && header.size() == 7)
    curves.push_back({"load_factor", "load factor against step", "step", "load factor", 0, 3});
  for (std::size_t c = 7; c < header.size(); ++c) {
    if (static_run)
      curves.push_back({file_part(header[c]), "load factor against " + header[c], header[c],
                        "load factor", c, 3});
    else
      curves.push_back(
          {file_part(header[c]), header[c] + " against time", "time", header[c], 2, c});
  }
  // A long run is drawn from thinned copies of its curves (plot_thinning.hpp); a short one
  // keeps every point (the thinner keeps all when there are few).
  std::vector<CurveThinner> thinned(curves.size(), CurveThinner(rows, kMaxPlotPoints));
  lines = Lines(*csv);
  lines.next(line);  // the header
  long row = 0;
  std::vector<double> cells;
  std::vector<bool> wanted(header.size(), false);
  for (const Curve& c : curves) wanted[c.x] = wanted[c.y] = true;
  while (lines.next(line)) {
    if (line.empty()) continue;
    csv_numbers(line, cells, &wanted);
    auto cell = [&](std::size_t i) { return i < cells.size() ? cells[i] : std::nan(""); };
    for (std::size_t k = 0; k < curves.size(); ++k)
      thinned[k].add(row, cell(curves[k].x), cell(curves[k].y));
    ++row;
  }
  const bool thin = rows > kMaxPlotPoints;
  for (std::size_t k = 0; k < curves.size(); ++k) {
    const Curve& c = curves[k];
    const std::vector<std::pair<double, double>> points = thinned[k].points();
    if (thin && data) {
      std::ostringstream text;
      text << std::setprecision(12);
      for (const auto& [x, y] : points) text << x << ',' << y << '\n';
      (*data)[folder / (c.stem + "_points.csv")] = text.str();
    }
    std::ostringstream body;  // gnuplot's commands (PNG)
    if (data) {
      body << "set title " << label(c.title) << "\nset xlabel " << label(c.x_label)
           << "\nset ylabel " << label(c.y_label) << "\nplot ";
      if (thin)
        body << quoted(c.stem + "_points.csv") << " using 1:2";
      else
        body << quoted("../history.csv") << " skip 1 using " << c.x + 1 << ":" << c.y + 1;
      body << (static_run ? " with linespoints linestyle 1\n" : " with lines linestyle 1\n");
    }
    SvgPanel panel;
    panel.title = c.title;
    panel.x_label = c.x_label;
    panel.y_label = c.y_label;
    SvgCurve curve;
    curve.dots = static_run;
    for (const auto& [x, y] : points) curve.points.push_back({x, y});
    panel.curves.push_back(std::move(curve));
    pictures.push_back(Picture{c.stem, body.str(), {std::move(panel)}});
  }
}

/// The periods and the frequencies of the modes (modes.csv) as two bar charts.
void modes_picture(const std::filesystem::path& modes, bool png, std::vector<Picture>& pictures) {
  const std::optional<std::string> text = file_text(modes);
  if (!text) return;
  Lines lines(*text);
  std::string_view line;
  lines.next(line);  // mode,omega,frequency,period
  SvgPanel periods, frequencies;
  periods.title = "periods";
  periods.x_label = frequencies.x_label = "mode";
  periods.y_label = "period";
  frequencies.title = "frequencies";
  frequencies.y_label = "frequency";
  long rows = 0;
  while (lines.next(line)) {
    if (line.empty()) continue;
    ++rows;
    std::vector<double> v;
    csv_numbers(line, v);
    if (v.size() < 4) continue;
    periods.bars.emplace_back(v[0], v[3]);
    frequencies.bars.emplace_back(v[0], v[2]);
  }
  if (rows == 0) return;
  const std::string modes_data = quoted("../modes.csv");
  std::ostringstream body;  // gnuplot's commands (PNG)
  if (png)
    body << "set multiplot layout 1,2\nset style fill solid 0.6\nset boxwidth 0.6\n"
            "set xtics 1\nset xrange [0.4:"
         << rows + 0.6
         << "]\nset yrange [0:*]\nset xlabel 'mode'\n"
            "set title 'periods'\nset ylabel 'period'\nplot "
         << modes_data << " skip 1 using 1:4 with boxes linestyle 1\n"
         << "set title 'frequencies'\nset ylabel 'frequency'\nplot " << modes_data
         << " skip 1 using 1:3 with boxes linestyle 1\nunset multiplot\n"
            "set xrange [*:*]\nset yrange [*:*]\nset xtics autofreq\n";
  pictures.push_back(Picture{"modes", body.str(), {std::move(periods), std::move(frequencies)}});
}

}  // namespace

std::filesystem::path find_gnuplot() {
  const char* path = std::getenv("PATH");
  if (!path) return {};
  std::istringstream dirs(path);
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) continue;
    const std::filesystem::path candidate = std::filesystem::path(dir) / "gnuplot";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

PlotOutcome write_plots(const std::filesystem::path& results_in, const PlotFormats& formats,
                        const std::filesystem::path& gnuplot) {
  PlotOutcome outcome;
  const std::filesystem::path results = std::filesystem::absolute(results_in);
  const std::filesystem::path folder = results / "plots";
  std::map<std::filesystem::path, std::string> gnuplot_data;  // files gnuplot reads, by path
  std::map<std::filesystem::path, std::string>* data = formats.png ? &gnuplot_data : nullptr;
  std::vector<Picture> pictures;
  history_pictures(results / "history.csv", folder, data, pictures);
  modes_picture(results / "modes.csv", formats.png, pictures);
  // Shapes: the last written state of steps.pvd over the initial one; the first mode.
  if (const auto files = collection_files(results / "steps.pvd"); !files.empty()) {
    const DrawnLines lines = read_drawn_lines(results / files.back(), 0.0);
    std::ostringstream title;
    title << std::setprecision(6) << "deformed shape (true scale), step "
          << (lines.globals.count("step") ? lines.globals.at("step") : 0.0);
    if (lines.globals.count("load_factor"))
      title << ", load factor " << lines.globals.at("load_factor");
    else if (lines.globals.count("time"))
      title << ", time " << lines.globals.at("time");
    shape_picture(folder, "deformed", lines, title.str(), data, pictures);
  }
  if (const auto files = collection_files(results / "modes.pvd"); !files.empty()) {
    const DrawnLines lines = read_drawn_lines(results / files.front(), 0.1);
    std::ostringstream title;
    title << std::setprecision(6) << "mode 1";
    if (lines.globals.count("period")) title << ", period " << lines.globals.at("period");
    shape_picture(folder, "mode1", lines, title.str(), data, pictures);
  }
  if (pictures.empty()) {
    outcome.message =
        "nothing to plot in " + results.string() + " (no history.csv rows or modes.csv)";
    return outcome;
  }
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) {
    outcome.message = "cannot create " + folder.string() + ": " + ec.message();
    return outcome;
  }

  // Pictures are drawn again from the results (`chord plot`): written in place, no fsync.
  if (formats.svg)
    for (const Picture& p : pictures) {
      const std::filesystem::path svg = folder / (p.stem + ".svg");
      write_derived_file(svg, svg_document(p.panels, kPlotWidth, kPlotHeight));
      outcome.files.push_back(svg);
    }
  outcome.drawn = !outcome.files.empty();
  if (!formats.png) return outcome;

  // The PNGs: gnuplot's script and its data, kept to adjust and redraw by hand.
  std::ostringstream gp;
  gp << "# gnuplot script written by chord (the PNG plots); run it again in this folder: "
        "gnuplot plots.gp\n"
     << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) { PNG = 'pngcairo' } else { PNG = 'png' }\n"
     << "set datafile separator ','\nset grid\nset key off\n"
     << "set style line 1 linecolor rgb '#1f5fa8' linewidth 2 pointtype 7 pointsize 0.5\n\n";
  for (const Picture& p : pictures) png_commands(gp, p.stem, p.gnuplot_body);
  for (const auto& [path, text] : gnuplot_data) write_derived_file(path, text);
  write_derived_file(folder / "plots.gp", gp.str());
  if (gnuplot.empty()) {
    outcome.message = "PNG plots skipped: gnuplot is not installed (Debian: gnuplot-nox)";
    return outcome;
  }
  std::vector<std::filesystem::path> pngs;
  for (const Picture& p : pictures) pngs.push_back(folder / (p.stem + ".png"));
  for (const auto& f : pngs) std::filesystem::remove(f, ec);
  if (!run_gnuplot(gnuplot, folder, folder / "gnuplot.log", outcome.message)) return outcome;
  for (const auto& f : pngs)
    if (!std::filesystem::is_regular_file(f, ec) || std::filesystem::file_size(f, ec) == 0) {
      outcome.message = "gnuplot did not write " + f.string() + " (see plots/gnuplot.log)";
      return outcome;
    }
  outcome.files.insert(outcome.files.end(), pngs.begin(), pngs.end());
  outcome.drawn = true;
  return outcome;
}

}  // namespace chord
