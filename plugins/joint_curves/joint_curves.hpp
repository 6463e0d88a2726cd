#pragma once
/// \file joint_curves.hpp
/// Joint force–displacement curves (thesis 5.3.1): `linear` (curve type 1), the trilinear
/// `asymmetric_cyclic` curve with bounding-line cyclic rules (curve type 3, fig. 5.6) and
/// `gap`, the contact curve of fig. 5.7.d built as a special asymmetric curve. The reading
/// of fig. 5.6 is in docs/derivations/joint-curves.md. Header-only so unit tests can drive
/// the curves directly; joint_curves_plugin.cpp only registers them.

#include <algorithm>
#include <chord/params.hpp>
#include <chord_joint/joint_curve.hpp>
#include <limits>
#include <memory>
#include <string>

namespace chord::joint_curves {

/// Curve type 1: F = k·d.
class LinearCurve final : public JointCurve {
 public:
  explicit LinearCurve(double stiffness) : k_(stiffness) {}
  JointCurveResponse trial(double increment) override {
    trial_ = committed_ + increment;
    return {k_ * trial_, k_};
  }
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  std::unique_ptr<JointCurve> fresh_copy() const override {
    return std::make_unique<LinearCurve>(k_);
  }

 private:
  double k_;
  double committed_ = 0.0;
  double trial_ = 0.0;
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
class AsymmetricCyclicCurve final : public JointCurve {
 public:
  AsymmetricCyclicCurve(Envelope positive, Envelope negative) : pos_(positive), neg_(negative) {}

  JointCurveResponse trial(double increment) override {
    const double dc = committed_.d;
    const double fc = committed_.f;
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
    trial_ = {d, f};
    return {f, k};
  }
  void commit() override { committed_ = trial_; }
  void revert() override { trial_ = committed_; }
  bool save_state(StateWriter& out) const override {
    out(committed_, trial_);
    return true;
  }
  void load_state(StateReader& in) override { in(committed_, trial_); }
  std::unique_ptr<JointCurve> fresh_copy() const override {
    return std::make_unique<AsymmetricCyclicCurve>(pos_, neg_);
  }

 private:
  struct State {
    double d = 0.0;
    double f = 0.0;
    template <class Archive, class Self>
    static void io(Archive& ar, Self& self) {
      ar(self.d, self.f);
    }
  };
  Envelope pos_;
  Envelope neg_;
  State committed_;
  State trial_;
};

// --------------------------------------------------------------------------------------------
// Schemas and factories

inline ParamSchema linear_curve_schema() {
  ParamSchema s;
  s.required(
       "stiffness", ParamType::real,
       "force per unit deformation (force/length for ux, uy, uz; moment/radian for rotations)")
      .non_negative();
  return s;
}

inline std::unique_ptr<JointCurve> make_linear_curve(const ParamSet& p) {
  return std::make_unique<LinearCurve>(p.real("stiffness"));
}

inline ParamSchema asymmetric_cyclic_schema() {
  ParamSchema s;
  for (const char* side : {"pos", "neg"}) {
    const std::string q = side;
    const std::string where =
        q == "pos" ? "positive-force quadrant" : "negative-force quadrant (magnitude)";
    const std::string fallback = q == "pos" ? "" : "; default: the positive value";
    auto add = [&](const std::string& key, const std::string& meaning, bool required) {
      if (required)
        s.required(key + "_" + q, ParamType::real, meaning + ", " + where);
      else
        s.optional_no_default(key + "_" + q, ParamType::real, meaning + ", " + where + fallback);
    };
    add("k1", "stiffness of the first line (also the unloading/reloading stiffness)", q == "pos");
    s.positive();
    add("f1", "force at the end of the first line", q == "pos");
    s.non_negative();
    add("k2", "stiffness of the second line, the bounding line for cycling (<= k1)", q == "pos");
    s.non_negative();
    if (q == "pos")
      s.optional_no_default("f2_pos", ParamType::real,
                            "force at the end of the second line, positive-force quadrant; "
                            "absent: no third line");
    else
      s.optional_no_default("f2_neg", ParamType::real,
                            "force at the end of the second line, negative-force quadrant "
                            "(magnitude); default: as f2_pos");
    s.non_negative();
    s.optional_no_default("k3_" + q, ParamType::real,
                          "stiffness of the third line (<= k1), " + where +
                              (q == "pos" ? "; default: k2_pos" : "; default: as k3_pos"));
    s.non_negative();
  }
  return s;
}

inline Envelope read_envelope(const ParamSet& p, const std::string& q, const Envelope* fallback,
                              bool fallback_has_f2) {
  auto get = [&](const std::string& key, double otherwise) {
    const std::string name = key + "_" + q;
    return p.has(name) ? p.real(name) : otherwise;
  };
  Envelope e;
  e.k1 = get("k1", fallback ? fallback->k1 : 0.0);
  e.f1 = get("f1", fallback ? fallback->f1 : 0.0);
  e.k2 = get("k2", fallback ? fallback->k2 : 0.0);
  if (e.k2 > e.k1) p.fail("k2_" + q, "must not exceed k1_" + q + " (the bounding line is flatter)");
  const bool has_f2 = p.has("f2_" + q) || (fallback && fallback_has_f2);
  if (has_f2) {
    const double f2 = get("f2", fallback ? fallback->f2() : 0.0);
    if (f2 < e.f1) p.fail("f2_" + q, "must be at least f1_" + q);
    if (f2 > e.f1 && !(e.k2 > 0.0))
      p.fail("f2_" + q, "cannot be reached with k2_" + q + " = 0 (give f2 = f1 or omit it)");
    e.d2 = f2 == e.f1 ? e.d1() : e.d1() + (f2 - e.f1) / e.k2;
  }
  e.k3 = get("k3", fallback ? fallback->k3 : e.k2);
  if (e.k3 > e.k1) p.fail("k3_" + q, "must not exceed k1_" + q);
  return e;
}

inline std::unique_ptr<JointCurve> make_asymmetric_cyclic(const ParamSet& p) {
  const Envelope pos = read_envelope(p, "pos", nullptr, false);
  const Envelope neg = read_envelope(p, "neg", &pos, p.has("f2_pos"));
  return std::make_unique<AsymmetricCyclicCurve>(pos, neg);
}

inline ParamSchema gap_curve_schema() {
  ParamSchema s;
  s.required("gap", ParamType::real, "free travel before contact (length or rotation)")
      .non_negative();
  s.required("stiffness", ParamType::real, "contact stiffness once the gap is closed").positive();
  s.optional("closes", ParamType::string, "both",
             "direction of travel that closes the gap: both (a gap on either side), positive "
             "(contact at +gap, free for any negative travel) or negative (contact at -gap)")
      .allowed({"both", "positive", "negative"});
  return s;
}

/// Fig. 5.7.d as an asymmetric curve: zero force (k2 = 0, f1 = 0) up to the gap, then the
/// contact stiffness; unloading moves back along the zero-force line (the bound).
inline AsymmetricCyclicCurve gap_curve(double gap, double stiffness, const std::string& closes) {
  const double open = std::numeric_limits<double>::infinity();
  const Envelope closing{stiffness, 0.0, 0.0, gap, stiffness};
  const Envelope free{stiffness, 0.0, 0.0, open, 0.0};
  return AsymmetricCyclicCurve(closes == "negative" ? free : closing,
                               closes == "positive" ? free : closing);
}

inline std::unique_ptr<JointCurve> make_gap_curve(const ParamSet& p) {
  return gap_curve(p.real("gap"), p.real("stiffness"), p.string("closes")).fresh_copy();
}

}  // namespace chord::joint_curves
