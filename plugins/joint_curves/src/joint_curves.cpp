#include <chord_joint_curves/joint_curves.hpp>

namespace chord::joint_curves {

ParamSchema linear_curve_schema() {
  ParamSchema s;
  s.required(
       "stiffness", ParamType::real,
       "force per unit deformation (force/length for ux, uy, uz; moment/radian for rotations)")
      .non_negative();
  return s;
}

std::unique_ptr<JointCurve> make_linear_curve(const ParamSet& p) {
  return std::make_unique<LinearCurve>(p.real("stiffness"));
}

ParamSchema asymmetric_cyclic_schema() {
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

Envelope read_envelope(const ParamSet& p, const std::string& q, const Envelope* fallback,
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

std::unique_ptr<JointCurve> make_asymmetric_cyclic(const ParamSet& p) {
  const Envelope pos = read_envelope(p, "pos", nullptr, false);
  const Envelope neg = read_envelope(p, "neg", &pos, p.has("f2_pos"));
  return std::make_unique<AsymmetricCyclicCurve>(pos, neg);
}

ParamSchema gap_curve_schema() {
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

AsymmetricCyclicCurve gap_curve(double gap, double stiffness, const std::string& closes) {
  const double open = std::numeric_limits<double>::infinity();
  const Envelope closing{stiffness, 0.0, 0.0, gap, stiffness};
  const Envelope free{stiffness, 0.0, 0.0, open, 0.0};
  return AsymmetricCyclicCurve(closes == "negative" ? free : closing,
                               closes == "positive" ? free : closing);
}

std::unique_ptr<JointCurve> make_gap_curve(const ParamSet& p) {
  return gap_curve(p.real("gap"), p.real("stiffness"), p.string("closes")).fresh_copy();
}

}  // namespace chord::joint_curves
