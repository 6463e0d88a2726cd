#include <algorithm>
#include <cctype>
#include <chord/core/curve.hpp>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace chord {

Curve::Curve(std::vector<double> times, std::vector<double> values)
    : times_(std::move(times)), values_(std::move(values)) {
  if (times_.empty() || times_.size() != values_.size())
    throw std::invalid_argument("a curve needs at least one point");
  for (std::size_t i = 1; i < times_.size(); ++i)
    if (!(times_[i] > times_[i - 1]))
      throw std::invalid_argument("curve times must increase: t = " + std::to_string(times_[i]) +
                                  " after t = " + std::to_string(times_[i - 1]));
}

Curve Curve::harmonic(double amplitude, double omega, double phase) {
  Curve c;
  c.amplitude_ = amplitude;
  c.omega_ = omega;
  c.phase_ = phase;
  return c;
}

double Curve::peak() const {
  double peak = std::abs(amplitude_);
  for (double v : values_) peak = std::max(peak, std::abs(v));
  return peak;
}

double Curve::value(double time) const {
  if (times_.empty()) return amplitude_ * std::sin(omega_ * time + phase_);
  if (time <= times_.front()) return values_.front();
  if (time >= times_.back()) return values_.back();
  const auto it = std::upper_bound(times_.begin(), times_.end(), time);
  const std::size_t i = static_cast<std::size_t>(it - times_.begin());
  const double w = (time - times_[i - 1]) / (times_[i] - times_[i - 1]);
  return values_[i - 1] + w * (values_[i] - values_[i - 1]);
}

}  // namespace chord
