#pragma once
/// \file piecewise_cubic_curve.hpp
/// The functional representation of the multisurface model's basic curves (thesis
/// 4.2.2.1, fig. 4.8): cubic polynomials over adjacent intervals and a straight line at the
/// end, with continuous values and slopes at the common points. The thesis uses five cubics
/// and a line (seven points); any number of points >= 2 is accepted here.
///
/// Points p0..p(n-1) with strictly increasing x: a cubic (Hermite form: value and slope at
/// both ends) on [x(k), x(k+1)] for k = 0..n-3, then the line through the last two points,
/// used from x(n-2) onwards (so the last two points fix the terminal slope, e.g. the
/// hardening modulus of the bounding surface). The slopes at the joints are given per point
/// or chosen by the shape-preserving rule of Fritsch and Butland (the PCHIP rule): a
/// weighted harmonic mean of the adjacent chord slopes, zero where the data turn, so a
/// monotone data set gives a monotone curve without overshoot. Header-only, so unit tests
/// can use it without loading the plugin.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace chord::materials {

struct CurvePoint {
  double x = 0.0;
  double y = 0.0;
  std::optional<double> slope;  ///< dy/dx at the point; automatic when absent
};

class PiecewiseCubicCurve {
 public:
  PiecewiseCubicCurve() = default;

  /// Throws std::invalid_argument (with a message naming the point) for bad data.
  explicit PiecewiseCubicCurve(const std::vector<CurvePoint>& points) {
    const std::size_t n = points.size();
    if (n < 2) throw std::invalid_argument("needs at least 2 points, found " + std::to_string(n));
    for (std::size_t k = 0; k < n; ++k)
      if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y) ||
          (points[k].slope && !std::isfinite(*points[k].slope)))
        throw std::invalid_argument("point " + std::to_string(k + 1) + " is not finite");
    for (std::size_t k = 0; k + 1 < n; ++k)
      if (!(points[k + 1].x > points[k].x))
        throw std::invalid_argument("the x values must increase strictly (points " +
                                    std::to_string(k + 1) + " and " + std::to_string(k + 2) + ")");
    const double line_slope =
        (points[n - 1].y - points[n - 2].y) / (points[n - 1].x - points[n - 2].x);
    for (std::size_t k = n - 2; k < n; ++k)
      if (points[k].slope && std::abs(*points[k].slope - line_slope) >
                                 1e-9 * std::max(1.0, std::abs(line_slope)))
        throw std::invalid_argument("point " + std::to_string(k + 1) +
                                    ": the slope of the last two points is that of the final "
                                    "straight line and cannot be given differently");

    // Joints x(0..n-2) with values and slopes; the last one starts the line.
    const std::size_t m = n - 1;  // number of joints
    x_.resize(m);
    y_.resize(m);
    std::vector<double> d(m);
    for (std::size_t k = 0; k < m; ++k) {
      x_[k] = points[k].x;
      y_[k] = points[k].y;
    }
    // Chord slopes delta(k) over [x(k), x(k+1)], k = 0..n-2 (the last one is the line's).
    std::vector<double> h(n - 1), delta(n - 1);
    for (std::size_t k = 0; k + 1 < n; ++k) {
      h[k] = points[k + 1].x - points[k].x;
      delta[k] = (points[k + 1].y - points[k].y) / h[k];
    }
    d[m - 1] = line_slope;
    for (std::size_t k = 1; k + 1 < m; ++k) {  // interior joints: Fritsch-Butland
      if (points[k].slope) {
        d[k] = *points[k].slope;
      } else if (delta[k - 1] * delta[k] <= 0.0) {
        d[k] = 0.0;
      } else {
        const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
        d[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
      }
    }
    if (m >= 2) {  // first joint: one-sided three-point rule, limited to keep the shape
      if (points[0].slope) {
        d[0] = *points[0].slope;
      } else {
        double d0 = ((2.0 * h[0] + h[1]) * delta[0] - h[0] * delta[1]) / (h[0] + h[1]);
        if (d0 * delta[0] <= 0.0)
          d0 = 0.0;
        else if (delta[0] * delta[1] <= 0.0 && std::abs(d0) > 3.0 * std::abs(delta[0]))
          d0 = 3.0 * delta[0];
        d[0] = d0;
      }
    }
    slope_ = d;
    // Cubic coefficients on each piece in t = x - x(k): y = y(k) + d(k) t + c2 t^2 + c3 t^3.
    c2_.assign(m, 0.0);
    c3_.assign(m, 0.0);
    for (std::size_t k = 0; k + 1 < m; ++k) {
      const double hk = h[k];
      c2_[k] = (3.0 * delta[k] - 2.0 * d[k] - d[k + 1]) / hk;
      c3_[k] = (d[k] + d[k + 1] - 2.0 * delta[k]) / (hk * hk);
    }
    last_x_ = points[n - 1].x;
  }

  /// Value; below the first point the first piece is extended.
  double value(double x) const {
    const std::size_t k = piece(x);
    const double t = x - x_[k];
    return y_[k] + t * (slope_[k] + t * (c2_[k] + t * c3_[k]));
  }
  /// Slope dy/dx (continuous; at a joint both pieces agree).
  double slope(double x) const {
    const std::size_t k = piece(x);
    const double t = x - x_[k];
    return slope_[k] + t * (2.0 * c2_[k] + 3.0 * t * c3_[k]);
  }
  /// Value and slope of piece k (0-based; the last piece is the line) at x, for checks of
  /// continuity at the joints.
  double piece_value(std::size_t k, double x) const {
    const double t = x - x_[k];
    return y_[k] + t * (slope_[k] + t * (c2_[k] + t * c3_[k]));
  }
  double piece_slope(std::size_t k, double x) const {
    const double t = x - x_[k];
    return slope_[k] + t * (2.0 * c2_[k] + 3.0 * t * c3_[k]);
  }

  /// Joints x(0..n-2): the starts of the pieces (the last starts the straight line).
  const std::vector<double>& joints() const { return x_; }
  std::size_t pieces() const { return x_.size(); }
  /// Where the straight line starts; beyond it value(x) = value(start) + slope·(x - start).
  double line_start() const { return x_.back(); }
  double line_slope() const { return slope_.back(); }
  /// The x of the last given point (it lies on the line).
  double last_point_x() const { return last_x_; }

  /// True when the curve never decreases (checked piece by piece, exactly: the slope of
  /// a cubic is a quadratic, its minimum is at an end or at its vertex).
  bool non_decreasing() const {
    for (std::size_t k = 0; k < x_.size(); ++k) {
      if (slope_[k] < 0.0) return false;
      if (k + 1 == x_.size()) break;
      const double hk = x_[k + 1] - x_[k];
      if (piece_slope(k, x_[k + 1]) < -1e-12 * std::max(1.0, std::abs(slope_[k]))) return false;
      if (c3_[k] != 0.0) {
        const double tv = -c2_[k] / (3.0 * c3_[k]);
        if (tv > 0.0 && tv < hk && piece_slope(k, x_[k] + tv) < 0.0) return false;
      }
    }
    return true;
  }

 private:
  std::size_t piece(double x) const {
    const auto it = std::upper_bound(x_.begin(), x_.end(), x);
    return it == x_.begin() ? 0 : static_cast<std::size_t>(it - x_.begin()) - 1;
  }

  std::vector<double> x_, y_, slope_, c2_, c3_;
  double last_x_ = 0.0;
};

}  // namespace chord::materials
