#pragma once
/// \file plot_thinning.hpp
/// Plotted curves thinned to what a picture can show (issue 20, defect 8): a plot is 800
/// pixels wide, so a million-step history.csv is drawn from a few thousand of its points.
/// history.csv itself stays complete.

#include <limits>
#include <utility>
#include <vector>

namespace chord {

/// Curves with more points than this are thinned.
inline constexpr long kMaxPlotPoints = 4000;

/// The points (x, y) of one curve, given in order, thinned: the rows are split into
/// consecutive buckets and each keeps its points of smallest and largest x and y (so peaks,
/// troughs and turning points stay in the picture), in their order; the first and the last
/// point are always kept. At most 4 points per bucket plus 2.
class CurveThinner {
 public:
  /// `rows` points will be given, drawn with at most about `points`.
  CurveThinner(long rows, long points);
  /// The point of row `row` (0-based, increasing); non-finite points are left out.
  void add(long row, double x, double y);
  /// The kept points, in row order.
  std::vector<std::pair<double, double>> points() const;

 private:
  struct Kept {
    long row = -1;
    double x = 0.0, y = 0.0;
  };
  struct Bucket {
    Kept min_x, max_x, min_y, max_y;
  };
  long per_bucket_;
  Kept first_, last_;
  std::vector<Bucket> buckets_;
  std::vector<std::pair<double, double>> all_;  ///< every point, when none is thinned out
};

}  // namespace chord
