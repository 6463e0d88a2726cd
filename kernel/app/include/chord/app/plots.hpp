#pragma once
/// \file plots.hpp
/// Plots of a results folder (`chord plot DIR`, and at the end of `chord run`) in DIR/plots/:
/// SVG written by chord itself (svg_chart.hpp; the default of a run), PNG drawn by gnuplot
/// when asked (output.plot_formats) from the script chord writes beside them (plots/plots.gp,
/// always written, to adjust and re-run by hand).
///   static (history.csv with load factors): load factor against each tracked column;
///   time history and dynamics: each tracked column against time;
///   eigen (modes.csv): the periods and the frequencies of the modes as bar charts;
///   deformed.png: the last state of steps.pvd (true scale) over the initial shape;
///   mode1.png: the first mode of modes.pvd, drawn at a tenth of the structure's size.

#include <filesystem>
#include <string>
#include <vector>

namespace chord {

/// The formats to draw.
struct PlotFormats {
  bool svg = true;   ///< by chord, no process
  bool png = false;  ///< by gnuplot (a pngcairo image costs 8–25 ms)
};

struct PlotOutcome {
  bool drawn = false;                        ///< some pictures were written
  std::vector<std::filesystem::path> files;  ///< the pictures written (SVG first, then PNG)
  std::string message;  ///< why nothing (or not every format) was drawn; empty when all were
};

/// Pixel size of the plots.
inline constexpr int kPlotWidth = 800;
inline constexpr int kPlotHeight = 560;

/// The gnuplot executable on PATH; empty when there is none.
std::filesystem::path find_gnuplot();

/// Draw the plots of `results` (history.csv and/or modes.csv) in `formats`; `gnuplot` (empty
/// when not installed) draws the PNGs.
PlotOutcome write_plots(const std::filesystem::path& results, const PlotFormats& formats,
                        const std::filesystem::path& gnuplot);

}  // namespace chord
