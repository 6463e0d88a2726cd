// Plots (`chord plot DIR` and at the end of `chord run`): SVG written by chord (the default)
// and PNG drawn by gnuplot when asked, valid and of the expected size and not blank, one per
// tracked quantity; the PNGs skipped with a note without gnuplot. Also the run report that
// shows them.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "png_image.hpp"
#include "run_chord.hpp"
#include "vtk_xml.hpp"

using namespace chord_test;

namespace {

constexpr int kWidth = 800, kHeight = 560;  // kernel/include/chord/plots.hpp

bool have_gnuplot() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

std::string run_config(const std::string& config, const std::string& name,
                       const std::string& environment = "") {
  const std::string dir = output_path(name);
  std::filesystem::remove_all(dir);
  const RunResult r = run_chord("run '" + config + "' --out '" + dir + "' --quiet", environment);
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return dir;
}

/// A plot is a PNG of the plot size with a drawing on it: more than 1 % of the pixels
/// unlike the background (axes, labels, the curve) and less than half (not a filled or
/// inverted image).
void expect_png_plot(const std::string& path) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(std::filesystem::exists(path));
  const PngImage img = decode_png(read_text(path));
  EXPECT_EQ(img.width, kWidth);
  EXPECT_EQ(img.height, kHeight);
  const long drawn = img.pixels_unlike_background();
  EXPECT_GT(drawn, kWidth * kHeight / 100);
  EXPECT_LT(drawn, kWidth * kHeight / 2);
}

/// An SVG of the plot size, well-formed XML, with drawn paths.
void expect_svg_plot(const std::string& path) {
  SCOPED_TRACE(path);
  ASSERT_TRUE(std::filesystem::exists(path));
  const auto root = XmlReader(read_text(path)).parse();
  EXPECT_EQ(root->name, "svg");
  EXPECT_EQ(root->attribute("width"), std::to_string(kWidth));
  EXPECT_EQ(root->attribute("height"), std::to_string(kHeight));
  EXPECT_GT(read_text(path).find("<path"), 0u);
}

}  // namespace

/// `config` with extra output keys (the catalogue's runs end with their `output:` map).
std::string with_output(const std::string& config, const std::string& name,
                        const std::string& keys) {
  return write_file(name, read_text(source_path(config)) + keys);
}

TEST(Plots, StaticRunDrawsLoadFactorAgainstEachTrackedQuantity) {
  // SVG by default, written by chord: no gnuplot needed.
  const std::string dir =
      run_config(source_path("configs/lee_frame_5.yaml"), "plots_lee", "PATH=/nonexistent");
  for (const char* name : {"node3.uy", "node3.ux", "node2.ux", "reaction.node1.uy", "deformed"}) {
    expect_svg_plot(dir + "/plots/" + name + ".svg");
    EXPECT_FALSE(std::filesystem::exists(dir + "/plots/" + name + ".png")) << name;
  }
  // The curve goes through every row of history.csv (a move to the first, lines to the rest).
  const std::string svg = read_text(dir + "/plots/node3.uy.svg");
  const std::string curve = svg.substr(svg.rfind("<path d=\"M"));
  const std::string history = read_text(dir + "/history.csv");
  EXPECT_EQ(std::count(curve.begin(), curve.begin() + curve.find('"', 9), 'L'),
            std::count(history.begin(), history.end(), '\n') - 2);
  // The deformed shape is drawn from the last state's lines: 5 elements of 9 points each.
  const std::string deformed = read_text(dir + "/plots/deformed.svg");
  EXPECT_EQ(std::count(deformed.begin(), deformed.end(), 'L'), 2 * 5 * 8) << deformed;
  EXPECT_FALSE(std::filesystem::exists(dir + "/plots/plots.gp"));  // the PNGs' script
  const std::string report = read_text(dir + "/report.md");
  EXPECT_NE(report.find("![node3.uy](plots/node3.uy.svg)"), std::string::npos) << report;
  EXPECT_NE(report.find("![deformed](plots/deformed.svg)"), std::string::npos) << report;
  EXPECT_NE(report.find("steps.pvd"), std::string::npos);
  EXPECT_NE(report.find("| quartic | 5 | 5 |"), std::string::npos);
  EXPECT_NE(report.find("```yaml\ntitle: Lee's frame"), std::string::npos);
}

TEST(Plots, PngWhenAskedDrawnByGnuplot) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (Debian gnuplot-nox)";
  const std::string run =
      with_output("configs/lee_frame_5.yaml", "plots_png.yaml", "  plot_formats: [svg, png]\n");
  const std::string dir = run_config(run, "plots_png");
  for (const char* name : {"node3.uy", "node3.ux", "node2.ux", "reaction.node1.uy", "deformed"}) {
    expect_png_plot(dir + "/plots/" + name + ".png");
    expect_svg_plot(dir + "/plots/" + name + ".svg");
  }
  // The script of the PNGs is kept to redraw them: node3.uy is history.csv column 8, drawn
  // against the load factor (column 4).
  EXPECT_NE(read_text(dir + "/plots/plots.gp").find("using 8:4"), std::string::npos);
  // The deformed shape is drawn from the last state's lines: 5 elements of 9 points each.
  const std::string shape = read_text(dir + "/plots/deformed.csv");
  EXPECT_EQ(std::count(shape.begin(), shape.end(), '\n'), 5 * (9 + 2));
  // Each picture once in the report, as its SVG.
  const std::string report = read_text(dir + "/report.md");
  EXPECT_NE(report.find("![node3.uy](plots/node3.uy.svg)"), std::string::npos) << report;
  EXPECT_EQ(report.find("node3.uy.png"), std::string::npos) << report;

  const std::string png_only =
      with_output("configs/lee_frame_5.yaml", "plots_png_only.yaml", "  plot_formats: png\n");
  const std::string dir2 = run_config(png_only, "plots_png_only");
  expect_png_plot(dir2 + "/plots/node3.uy.png");
  EXPECT_FALSE(std::filesystem::exists(dir2 + "/plots/node3.uy.svg"));
  EXPECT_NE(read_text(dir2 + "/report.md").find("![node3.uy](plots/node3.uy.png)"),
            std::string::npos);
}

TEST(Plots, UnknownPlotFormatIsBadInput) {
  const std::string run =
      with_output("configs/lee_frame_5.yaml", "plots_bad_format.yaml", "  plot_formats: [jpg]\n");
  const RunResult r = run_chord("check '" + run + "'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("plots_bad_format.yaml:"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("unknown plot format 'jpg' (expected svg or png)"), std::string::npos)
      << r.output;
}

TEST(Plots, DynamicRunDrawsTrackedQuantitiesAgainstTime) {
  const std::string dir =
      run_config(source_path("configs/dynamic/cantilever_tip_mass.yaml"), "plots_dynamic");
  expect_svg_plot(dir + "/plots/velocity.node2.uy.svg");
  EXPECT_NE(read_text(dir + "/plots/velocity.node2.uy.svg").find(">time</text>"),
            std::string::npos);
}

TEST(Plots, PlotCommandDrawsTheModesOfAnEigenRun) {
  if (!have_gnuplot()) GTEST_SKIP() << "gnuplot is not installed (Debian gnuplot-nox)";
  const std::string dir = output_path("plots_modes");
  std::filesystem::remove_all(dir);
  const RunResult run = run_chord("run '" + source_path("configs/dynamic/dome_eigen.yaml") +
                                  "' --out '" + dir + "' --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::filesystem::remove_all(dir + "/plots");
  const RunResult plot = run_chord("plot '" + dir + "'");
  EXPECT_EQ(plot.exit_code, 0) << plot.output;
  EXPECT_NE(plot.output.find("modes.png"), std::string::npos) << plot.output;
  expect_png_plot(dir + "/plots/modes.png");
  expect_svg_plot(dir + "/plots/modes.svg");
  expect_png_plot(dir + "/plots/mode1.png");  // the first mode shape, in 3D
  expect_svg_plot(dir + "/plots/mode1.svg");
}

TEST(Plots, PlotCommandRejectsAMissingFolder) {
  const RunResult r = run_chord("plot '" + output_path("no_such_results") + "'");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("not a results folder"), std::string::npos) << r.output;
}

TEST(Plots, WithoutGnuplotThePngsAreSkippedWithANote) {
  // The chord executable is run by its full path; PATH without gnuplot hides the tool.
  const std::string run = with_output("configs/lee_frame_5.yaml", "plots_no_gnuplot.yaml",
                                      "  plot_formats: [svg, png]\n");
  const std::string dir = run_config(run, "plots_no_gnuplot", "PATH=/nonexistent");
  expect_svg_plot(dir + "/plots/node3.uy.svg");
  EXPECT_FALSE(std::filesystem::exists(dir + "/plots/node3.uy.png"));
  EXPECT_NE(read_text(dir + "/progress.log").find("PNG plots skipped: gnuplot is not installed"),
            std::string::npos);
  EXPECT_NE(read_text(dir + "/report.md").find("gnuplot is not installed"), std::string::npos);
  std::filesystem::remove_all(dir + "/plots");
  const RunResult plot = run_chord("plot '" + dir + "'", "PATH=/nonexistent");
  EXPECT_EQ(plot.exit_code, 1);
  EXPECT_NE(plot.output.find("gnuplot is not installed"), std::string::npos) << plot.output;
  expect_svg_plot(dir + "/plots/node3.uy.svg");  // the SVGs are drawn all the same
}

TEST(Plots, SwitchedOffInTheRunFile) {
  const std::string run =
      write_file("plots_off.yaml", read_text(source_path("configs/lee_frame_5.yaml")) +
                                       "  plots: false\n  report: false\n");
  const std::string dir = run_config(run, "plots_off");
  EXPECT_FALSE(std::filesystem::exists(dir + "/plots"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/report.md"));
}
