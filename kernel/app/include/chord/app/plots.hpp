#pragma once
/// \file plots.hpp
/// Plots of a results folder drawn by gnuplot (`chord plot DIR`, and at the end of
/// `chord run`): PNG and SVG in DIR/plots/ with the gnuplot script that drew them
/// (plots/plots.gp, to adjust and re-run by hand).
///   static (history.csv with load factors): load factor against each tracked column;
///   time history and dynamics: each tracked column against time;
///   eigen (modes.csv): the periods and the frequencies of the modes as bar charts;
///   deformed.png: the last state of steps.pvd (true scale) over the initial shape;
///   mode1.png: the first mode of modes.pvd, drawn at a tenth of the structure's size.

#include <filesystem>
#include <string>
#include <vector>

namespace chord {

struct PlotOutcome {
  bool drawn = false;                        ///< gnuplot ran and wrote every file
  std::vector<std::filesystem::path> files;  ///< PNG and SVG files, in pairs
  std::string message;                       ///< why nothing was drawn, or gnuplot's complaint
};

/// Pixel size of the plots.
inline constexpr int kPlotWidth = 800;
inline constexpr int kPlotHeight = 560;

/// The gnuplot executable on PATH; empty when there is none.
std::filesystem::path find_gnuplot();

/// Draw the plots of `results` (history.csv and/or modes.csv) with `gnuplot`.
PlotOutcome write_plots(const std::filesystem::path& results, const std::filesystem::path& gnuplot);

}  // namespace chord
