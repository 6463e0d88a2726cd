#pragma once
/// \file concrete_envelopes.hpp
/// Monotonic envelopes of the concrete laws. Sign convention of chord: compression is a
/// negative strain and a negative stress, so fc, eps_c0, fcu and eps_cu are negative numbers
/// and the tension parameters ft, Ets positive.

#include <memory>

namespace chord::concrete_steel {

/// A point of a stress-strain curve: stress and its derivative d(stress)/d(strain).
struct CurvePoint {
  double stress = 0.0;
  double tangent = 0.0;
};

/// The compression envelope of a concrete law (strain <= 0), with the two numbers the
/// Yassin cyclic rules need: the initial modulus and the crushing strain eps_cu.
class CompressionEnvelope {
 public:
  virtual ~CompressionEnvelope() = default;
  /// Stress and tangent on the envelope at `strain` (<= 0).
  virtual CurvePoint at(double strain) const = 0;
  /// Initial modulus Ec (slope at the origin).
  virtual double initial_modulus() const = 0;
  /// Crushing strain eps_cu (< 0), where the unloading slope is lambda * Ec.
  virtual double crushing_strain() const = 0;
};

/// Kent & Park (1971) with the Scott, Park & Priestley (1982) form (the K factor of the
/// confinement already in fc and eps_c0):
///   eps_c0 <= e <= 0:     s = fc (2 e/eps_c0 - (e/eps_c0)^2)               (parabola)
///   eps_cu <= e < eps_c0: s = fc + (fcu - fc) (e - eps_c0)/(eps_cu - eps_c0) (linear softening)
///   e < eps_cu:           s = fcu                                          (residual)
/// Initial modulus Ec = 2 fc / eps_c0.
class KentScottParkEnvelope final : public CompressionEnvelope {
 public:
  KentScottParkEnvelope(double fc, double eps_c0, double fcu, double eps_cu)
      : fc_(fc), eps_c0_(eps_c0), fcu_(fcu), eps_cu_(eps_cu) {}
  CurvePoint at(double strain) const override;
  double initial_modulus() const override { return 2.0 * fc_ / eps_c0_; }
  double crushing_strain() const override { return eps_cu_; }

 private:
  double fc_, eps_c0_, fcu_, eps_cu_;
};

/// Mander, Priestley & Park (1988), eq. 3-6, with Popovics's (1973) curve:
///   x = e/eps_cc, r = Ec/(Ec - Esec), Esec = fcc/eps_cc,
///   s = fcc x r / (r - 1 + x^r)        for eps_cu <= e <= 0,
///   s = fcu (residual, 0 by default)   for e < eps_cu (first hoop fracture: crushing).
class ManderEnvelope final : public CompressionEnvelope {
 public:
  ManderEnvelope(double fcc, double eps_cc, double Ec, double eps_cu, double fcu)
      : fcc_(fcc), eps_cc_(eps_cc), Ec_(Ec), eps_cu_(eps_cu), fcu_(fcu) {}
  CurvePoint at(double strain) const override;
  double initial_modulus() const override { return Ec_; }
  double crushing_strain() const override { return eps_cu_; }
  /// The curve's exponent r = Ec / (Ec - fcc/eps_cc).
  double exponent() const { return Ec_ / (Ec_ - fcc_ / eps_cc_); }

 private:
  double fcc_, eps_cc_, Ec_, eps_cu_, fcu_;
};

/// Tension envelope, as a function of the strain x >= 0 measured from the current tension
/// origin (the zero-stress strain of the compression unloading line):
///   x <= ft/Ec:                 s = Ec x              (uncracked)
///   ft/Ec < x < ft/Ec + ft/Ets: s = ft - Ets (x - ft/Ec) (linear tension softening)
///   beyond:                     s = 0                 (open crack)
struct TensionEnvelope {
  double Ec = 0.0;
  double ft = 0.0;
  double Ets = 0.0;
  CurvePoint at(double x) const;
};

}  // namespace chord::concrete_steel
