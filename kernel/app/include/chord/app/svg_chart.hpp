#pragma once
/// \file svg_chart.hpp
/// Line and bar charts written as SVG text by chord itself (the default plots, issue 23): no
/// process is started, a chart costs well under a millisecond, and any browser opens it.
/// Each panel has a frame, a grid with numbered ticks at 1-2-5 steps, a title and axis
/// labels; curves are polylines (optionally dashed, optionally with a dot at each point).

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace chord {

struct SvgCurve {
  std::vector<std::array<double, 2>> points;  ///< (x, y); a non-finite point breaks the line
  std::string colour = "#1f5fa8";
  double width = 2.0;
  bool dashed = false;
  bool dots = false;  ///< a dot at every point (gnuplot's "linespoints")
};

struct SvgPanel {
  std::string title, x_label, y_label;
  std::vector<SvgCurve> curves;
  std::vector<std::pair<double, double>> bars;  ///< (x, height): boxes 0.6 wide from y = 0
  bool equal_scale = false;                     ///< one unit is as long on both axes (shapes)
  bool numbered = true;                         ///< ticks and numbers (off for 3D projections)
};

/// One SVG document `width` × `height` pixels holding the panels side by side.
std::string svg_document(const std::vector<SvgPanel>& panels, int width, int height);

}  // namespace chord
