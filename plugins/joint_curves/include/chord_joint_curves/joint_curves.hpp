#pragma once
/// \file joint_curves.hpp
/// Joint force–displacement curves (thesis 5.3.1): `linear` (curve type 1), the trilinear
/// `asymmetric_cyclic` curve with bounding-line cyclic rules (curve type 3, fig. 5.6) and
/// `gap`, the contact curve of fig. 5.7.d built as a special asymmetric curve. The reading
/// of fig. 5.6 is in docs/derivations/joint-curves.md. Header-only so unit tests can drive
/// the curves directly; joint_curves_plugin.cpp only registers them.

#include <algorithm>
#include <chord_joint_curve/joint_curve.hpp>
#include <chord/params.hpp>
#include <chord/trial_committed.hpp>
#include <limits>
#include <memory>
#include <string>

namespace chord::joint_curves {

/// Curve type 1: F = k·d.
class LinearCurve final : public JointCurve {
 public:
  explicit LinearCurve(double stiffness) : k_(stiffness) {}
  JointCurveResponse trial(double increment) override {
    state_.trial = state_.committed + increment;
    return {k_ * state_.trial, k_};
  }
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }
  std::unique_ptr<JointCurve> fresh_copy() const override {
    return std::make_unique<LinearCurve>(k_);
  }

 private:
  double k_;
  TrialCommitted<double> state_;  ///< the local deformation d
};

/// One force quadrant of the trilinear envelope (fig. 5.6.a), as magnitudes: slope k1 up
/// to force f1 (at d1 = f1/k1), slope k2 up to displacement d2 (force f2), then slope k3.
/// d2 = +infinity: no third line.
struct Envelope {
  double k1 = 1.0;
  double f1 = 0.0;
  double k2 = 0.0;
  double d2 = std::numeric_limits<double>::infinity();
  double k3 = 0.0;

  double d1() const { return f1 / k1; }
  double f2() const { return f1 + k2 * (d2 - d1()); }
  /// The bounding lines of this quadrant (second line, then third), at displacement
  /// magnitude d, extended below d1 along the second line.
  double bound(double d) const { return d <= d2 ? f1 + k2 * (d - d1()) : f2() + k3 * (d - d2); }
  double bound_slope(double d) const { return d <= d2 ? k2 : k3; }
};

/// Curve type 3 (fig. 5.6): trilinear in each force quadrant; unloading and reloading are
/// elastic with the first-line stiffness of the force's quadrant; the second and third lines
/// of each quadrant are fixed bounding lines: the force never exceeds them (a force that
/// would cross zero by the bound is held at zero). Requires k2, k3 <= k1 in each quadrant.
/// The state of an AsymmetricCyclicCurve: deformation and force.
struct CurveState {
  double d = 0.0;
  double f = 0.0;
  template <class Archive, class Self>
  static void io(Archive& ar, Self& self) {
    ar(self.d, self.f);
  }
};

class AsymmetricCyclicCurve final : public JointCurve {
 public:
  AsymmetricCyclicCurve(Envelope positive, Envelope negative) : pos_(positive), neg_(negative) {}

  JointCurveResponse trial(double increment) override {
    const double dc = state_.committed.d;
    const double fc = state_.committed.f;
    const double d = dc + increment;
    // Elastic path from the committed point, changing slope where the force crosses zero.
    double f = fc;
    double k = fc > 0.0 ? pos_.k1 : fc < 0.0 ? neg_.k1 : (increment >= 0.0 ? pos_.k1 : neg_.k1);
    if (increment >= 0.0) {
      const double to_zero = fc < 0.0 ? -fc / neg_.k1 : 0.0;
      if (increment <= to_zero) {
        f = fc + neg_.k1 * increment;
      } else {
        f = std::max(fc, 0.0) + pos_.k1 * (increment - to_zero);
        k = pos_.k1;
      }
    } else {
      const double to_zero = fc > 0.0 ? fc / pos_.k1 : 0.0;
      if (-increment <= to_zero) {
        f = fc + pos_.k1 * increment;
      } else {
        f = std::min(fc, 0.0) + neg_.k1 * (increment + to_zero);
        k = neg_.k1;
      }
    }
    // Bounding lines (fig. 5.6.b): upper max(B+, 0), lower min(B-, 0).
    const double upper_line = pos_.bound(d);
    const double lower_line = -neg_.bound(-d);
    const double upper = std::max(upper_line, 0.0);
    const double lower = std::min(lower_line, 0.0);
    if (f > upper) {
      f = upper;
      k = upper_line > 0.0 ? pos_.bound_slope(d) : 0.0;
    } else if (f < lower) {
      f = lower;
      k = lower_line < 0.0 ? neg_.bound_slope(-d) : 0.0;
    }
    state_.trial = {d, f};
    return {f, k};
  }
  void commit() override { state_.commit(); }
  void revert() override { state_.revert(); }
  bool save_state(StateWriter& out) const override { return state_.save(out); }
  void load_state(StateReader& in) override { state_.load(in); }
  std::unique_ptr<JointCurve> fresh_copy() const override {
    return std::make_unique<AsymmetricCyclicCurve>(pos_, neg_);
  }

 private:
  Envelope pos_;
  Envelope neg_;
  TrialCommitted<CurveState> state_;
};

// --------------------------------------------------------------------------------------------
// Schemas and factories

ParamSchema linear_curve_schema();

std::unique_ptr<JointCurve> make_linear_curve(const ParamSet& p);

ParamSchema asymmetric_cyclic_schema();

Envelope read_envelope(const ParamSet& p, const std::string& q, const Envelope* fallback,
                       bool fallback_has_f2);

std::unique_ptr<JointCurve> make_asymmetric_cyclic(const ParamSet& p);

ParamSchema gap_curve_schema();

/// Fig. 5.7.d as an asymmetric curve: zero force (k2 = 0, f1 = 0) up to the gap, then the
/// contact stiffness; unloading moves back along the zero-force line (the bound).
AsymmetricCyclicCurve gap_curve(double gap, double stiffness, const std::string& closes);

std::unique_ptr<JointCurve> make_gap_curve(const ParamSet& p);

}  // namespace chord::joint_curves
