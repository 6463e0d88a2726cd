#pragma once
/// \file curve.hpp
/// Load curves of time-history analysis (thesis 7.2, B.1.12.2): piecewise linear factors
/// against time, given as points or read from a ground-motion record (PEER AT2, both header
/// styles, or a plain two-column file), with a scale factor.

#include <chord/errors.hpp>
#include <string>
#include <vector>

namespace chord {

class Curve {
 public:
  Curve() = default;
  /// Times must increase strictly; throws std::invalid_argument otherwise.
  Curve(std::vector<double> times, std::vector<double> values);
  /// A harmonic curve amplitude·sin(omega·t + phase) (times/values empty).
  static Curve harmonic(double amplitude, double omega, double phase);
  /// Linear interpolation; before the first point the first value, after the last the last.
  double value(double time) const;
  bool is_harmonic() const { return times_.empty(); }
  /// The largest |value| the curve takes.
  double peak() const;
  /// First and last times of a sampled curve (0 for a harmonic one).
  double start() const { return times_.empty() ? 0.0 : times_.front(); }
  double end() const { return times_.empty() ? 0.0 : times_.back(); }
  std::size_t size() const { return times_.size(); }
  const std::vector<double>& times() const { return times_; }
  const std::vector<double>& values() const { return values_; }

 private:
  std::vector<double> times_, values_;
  double amplitude_ = 0.0, omega_ = 0.0, phase_ = 0.0;
};

}  // namespace chord
