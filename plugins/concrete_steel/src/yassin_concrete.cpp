/// \file yassin_concrete.cpp
/// The cyclic rules of Mohd Yassin (1994) for uniaxial concrete (see yassin_concrete.hpp).

#include <algorithm>
#include <chord_concrete_steel/yassin_concrete.hpp>
#include <utility>

namespace chord::concrete_steel {

YassinConcrete::YassinConcrete(std::shared_ptr<const CompressionEnvelope> envelope, double lambda,
                               double ft, double Ets, double G)
    : envelope_(std::move(envelope)),
      Ec_(envelope_->initial_modulus()),
      lambda_(lambda),
      tension_{Ec_, ft, Ets},
      G_(G) {
  // R: s = Ec e meets s = s_cu + lambda Ec (e - eps_cu).
  const double eps_cu = envelope_->crushing_strain();
  const double s_cu = envelope_->at(eps_cu).stress;
  focal_strain_ = (s_cu - lambda_ * Ec_ * eps_cu) / (Ec_ * (1.0 - lambda_));
}

YassinConcrete::ReloadingLine YassinConcrete::reloading_line(double min_strain) const {
  const double s_m = min_strain < 0.0 ? envelope_->at(min_strain).stress : 0.0;
  const double slope = (s_m - Ec_ * focal_strain_) / (min_strain - focal_strain_);
  return {slope, s_m, min_strain - s_m / slope};
}

MaterialResponse YassinConcrete::trial(double strain_increment) {
  const State& c = committed_;
  trial_ = c;
  State& t = trial_;
  t.strain = c.strain + strain_increment;
  const double e = t.strain;
  const ReloadingLine line = reloading_line(c.min_strain);
  const double eps_0 = line.zero_stress_strain;
  double tangent = Ec_;

  if (e <= eps_0) {          // compression side
    if (e < c.min_strain) {  // beyond the most compressive strain: the envelope
      const CurvePoint p = envelope_->at(e);
      t.min_strain = e;
      t.stress = p.stress;
      tangent = p.tangent;
    } else {
      // Elastic predictor from the committed point, or from (eps_0, 0) after crack closure.
      const double start_strain = c.strain > eps_0 ? eps_0 : c.strain;
      const double start_stress = c.strain > eps_0 ? 0.0 : c.stress;
      double s = start_stress + Ec_ * (e - start_strain);
      const double upper = 0.5 * line.slope * (e - eps_0);
      const double lower = line.envelope_stress + line.slope * (e - c.min_strain);
      if (s > upper) {
        s = upper;
        tangent = 0.5 * line.slope;
      }
      if (s < lower) {
        s = lower;
        tangent = line.slope;
      }
      t.stress = s;
    }
  } else {  // tension side
    const double x = e - eps_0;
    if (x >= c.max_crack) {
      const CurvePoint p = tension_.at(x);
      t.max_crack = x;
      t.stress = p.stress;
      tangent = p.tangent;
    } else {  // secant to the tension origin
      const double secant = tension_.at(c.max_crack).stress / c.max_crack;
      t.stress = secant * x;
      tangent = secant;
    }
  }
  return {t.stress, tangent};
}

}  // namespace chord::concrete_steel
