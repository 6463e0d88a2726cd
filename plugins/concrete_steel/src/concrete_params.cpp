/// \file concrete_params.cpp
/// Schemas, descriptions and factories of `concrete` and `confined_concrete`, with their input
/// checks (compression negative: a positive fc is refused with the sign convention spelt out).

#include <chord/params.hpp>
#include <chord_concrete_steel/concrete_envelopes.hpp>
#include <chord_concrete_steel/mander_confinement.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <chord_concrete_steel/yassin_concrete.hpp>
#include <cmath>
#include <memory>
#include <sstream>
#include <string>

namespace chord::concrete_steel {

const char* const kConcreteDescription =
    "unconfined concrete, compression negative: Kent-Scott-Park envelope (Kent & Park 1971, "
    "Scott, Park & Priestley 1982) s = fc (2 e/eps_c0 - (e/eps_c0)^2) to fc at eps_c0, "
    "linear softening to fcu at eps_cu, fcu beyond; tension s = Ec e to ft (Ec = 2 fc/eps_c0), "
    "then linear softening of slope -Ets to zero; cyclic rules of Yassin (1994): "
    "unloading and reloading lines through the focal point R where s = Ec e meets the line "
    "of slope lambda Ec through (eps_cu, fcu), reloading to the envelope at the most "
    "compressive strain reached, unloading at Ec then along half the reloading slope to the "
    "zero-stress strain eps_0, tension secant to eps_0 after cracking (docs/materials.md)";

const char* const kConfinedConcreteDescription =
    "confined concrete of Mander, Priestley & Park (1988), compression negative: "
    "s = fcc x r/(r - 1 + x^r), x = e/eps_cc, r = Ec/(Ec - fcc/eps_cc), eps_cc = eps_c0 (1 + "
    "5 (fcc/fc - 1)); fcc given, or from the effective lateral confining stress fl (equal: "
    "fcc = fc (-1.254 + 2.254 sqrt(1 + 7.94 fl/fc) - 2 fl/fc)), fl_x/fl_y (rectangular, "
    "five-parameter surface), or circular hoops fl = ke rho_s fyh/2; crushing at eps_cu (given, "
    "or Priestley's 0.004 + 1.4 rho_s fyh eps_su/fcc), residual fcu beyond; tension and "
    "cyclic rules as `concrete` (Yassin 1994)";

ParamSchema& add_shear_modulus_params(ParamSchema& schema, const char* default_nu) {
  schema
      .optional("nu", ParamType::real, default_nu,
                "Poisson's ratio, gives the shear modulus G = E/(2(1+nu)) when G is not given "
                "(E the initial modulus)")
      .range(-1.0, 0.5)
      .optional_no_default("G", ParamType::real, "shear modulus (torsion); overrides nu when given")
      .positive();
  return schema;
}

double shear_modulus(const ParamSet& params, double E) {
  if (params.has("G")) return params.real("G");
  const double nu = params.real("nu");
  if (!(nu > -1.0)) params.fail("nu", "must be > -1");
  return E / (2.0 * (1.0 + nu));
}

namespace {

std::string text(double x) {
  std::ostringstream os;
  os.precision(6);
  os << x;
  return os.str();
}

double negative(const ParamSet& params, const std::string& name) {
  const double v = params.real(name);
  if (!(v < 0.0))
    params.fail(name, "must be negative (compression is negative in chord: e.g. " + name + ": -" +
                          text(std::abs(v) > 0.0 ? std::abs(v) : 1.0) + ")");
  return v;
}

/// The parameters both concretes share: cyclic ratio and tension.
void add_cyclic_and_tension(ParamSchema& schema) {
  schema
      .optional("lambda", ParamType::real, "0.1",
                "ratio of the unloading slope at eps_cu to the initial modulus Ec (fixes the "
                "focal point R of the Yassin unloading/reloading lines), 0 < lambda < 1")
      .range(0.0, 1.0)
      .optional_no_default("ft", ParamType::real,
                           "tensile strength, positive (default 0.1 |fc|; 0: no tension)")
      .non_negative()
      .optional_no_default("Ets", ParamType::real,
                           "slope of the linear tension softening, positive (default ft/0.002: "
                           "zero stress 0.002 past cracking)")
      .positive();
}

struct Tension {
  double lambda, ft, Ets;
};

Tension tension_params(const ParamSet& params, double fc) {
  const double lambda = params.real("lambda");
  if (!(lambda > 0.0 && lambda < 1.0)) params.fail("lambda", "must be between 0 and 1 (exclusive)");
  const double ft = params.has("ft") ? params.real("ft") : 0.1 * std::abs(fc);
  const double Ets = params.has("Ets") ? params.real("Ets") : (ft > 0.0 ? ft / 0.002 : 1.0);
  return {lambda, ft, Ets};
}

/// The focal point R must lie on the tension side of the initial tangent: s_cu > lambda Ec
/// eps_cu (signed), or the unloading lines would not reach zero stress.
void check_focal_point(const ParamSet& params, const CompressionEnvelope& envelope, double lambda) {
  const double Ec = envelope.initial_modulus();
  const double eps_cu = envelope.crushing_strain();
  const double s_cu = envelope.at(eps_cu).stress;
  if (!(s_cu > lambda * Ec * eps_cu))
    params.fail("lambda",
                "too small for this envelope: the unloading line at eps_cu (slope "
                "lambda Ec) must reach zero stress, i.e. lambda > |s(eps_cu)|/(Ec |eps_cu|) = " +
                    text(s_cu / (Ec * eps_cu)));
}

}  // namespace

ParamSchema concrete_schema() {
  ParamSchema schema;
  schema
      .required("fc", ParamType::real,
                "peak compressive stress f'c, negative (compression is negative), e.g. -30")
      .optional("eps_c0", ParamType::real, "-0.002",
                "strain at the peak stress, negative; gives Ec = 2 fc/eps_c0")
      .optional_no_default("fcu", ParamType::real,
                           "residual (crushing) stress reached at eps_cu, fc <= fcu <= 0 "
                           "(default 0.2 fc)")
      .optional("eps_cu", ParamType::real, "-0.0035",
                "strain at which the linear softening reaches fcu, negative, beyond eps_c0");
  add_cyclic_and_tension(schema);
  return add_shear_modulus_params(schema, "0.2");
}

std::unique_ptr<UniaxialMaterial> make_concrete(const ParamSet& params) {
  const double fc = negative(params, "fc");
  const double eps_c0 = negative(params, "eps_c0");
  const double eps_cu = negative(params, "eps_cu");
  if (!(eps_cu < eps_c0))
    params.fail("eps_cu", "must be beyond eps_c0 = " + text(eps_c0) + " (more negative)");
  const double fcu = params.has("fcu") ? params.real("fcu") : 0.2 * fc;
  if (!(fcu <= 0.0 && fcu >= fc))
    params.fail("fcu", "must lie between fc = " + text(fc) + " and 0 (compression negative)");
  const Tension tension = tension_params(params, fc);
  auto envelope = std::make_shared<KentScottParkEnvelope>(fc, eps_c0, fcu, eps_cu);
  check_focal_point(params, *envelope, tension.lambda);
  const double G = shear_modulus(params, envelope->initial_modulus());
  return std::make_unique<YassinConcrete>(std::move(envelope), tension.lambda, tension.ft,
                                          tension.Ets, G);
}

ParamSchema confined_concrete_schema() {
  ParamSchema schema;
  schema
      .required("fc", ParamType::real,
                "unconfined compressive strength f'co, negative (compression is negative)")
      .optional("eps_c0", ParamType::real, "-0.002",
                "strain at the unconfined strength, negative (Mander: -0.002)")
      .required("Ec", ParamType::real,
                "initial modulus (Mander et al.: 5000 sqrt(|f'co|) in MPa); must exceed the "
                "secant modulus fcc/eps_cc")
      .positive()
      .optional_no_default("fcc", ParamType::real,
                           "confined strength f'cc, negative, beyond fc; or give the confinement "
                           "by fl, by fl_x and fl_y, or by rho_s and fyh")
      .optional_no_default("fl", ParamType::real,
                           "effective lateral confining stress f'l, equal on both axes, positive: "
                           "fcc = fc (-1.254 + 2.254 sqrt(1 + 7.94 fl/fc) - 2 fl/fc)")
      .positive()
      .optional_no_default("fl_x", ParamType::real,
                           "effective lateral confining stress along one axis of a rectangular "
                           "core (ke rho_x fyh), positive; with fl_y; fcc from Mander's "
                           "five-parameter failure surface")
      .positive()
      .optional_no_default("fl_y", ParamType::real,
                           "effective lateral confining stress along the other axis, positive")
      .positive()
      .optional_no_default("rho_s", ParamType::real,
                           "volumetric ratio of the transverse steel; circular hoops/spirals give "
                           "fl = ke rho_s fyh/2 when no fcc, fl, fl_x is given; also for "
                           "Priestley's eps_cu")
      .positive()
      .optional_no_default("fyh", ParamType::real, "yield stress of the transverse steel, positive")
      .positive()
      .optional("ke", ParamType::real, "0.95",
                "confinement effectiveness coefficient of circular hoops (Mander et al. eq. 15)")
      .range(0.0, 1.0)
      .optional_no_default("eps_cu", ParamType::real,
                           "crushing strain (first hoop fracture), negative; default Priestley's "
                           "-(0.004 + 1.4 rho_s fyh eps_su/|fcc|), needing rho_s and fyh")
      .optional("eps_su", ParamType::real, "0.1",
                "strain of the transverse steel at its maximum stress (Priestley's eps_cu)")
      .positive()
      .optional("fcu", ParamType::real, "0",
                "residual stress beyond eps_cu, fcc <= fcu <= 0 (0: crushed)");
  add_cyclic_and_tension(schema);
  return add_shear_modulus_params(schema, "0.2");
}

std::unique_ptr<UniaxialMaterial> make_confined_concrete(const ParamSet& params) {
  const double fc = negative(params, "fc");
  const double eps_c0 = negative(params, "eps_c0");
  const double Ec = params.real("Ec");
  const double fco = -fc;
  // Confined strength: exactly one way.
  const int ways = static_cast<int>(params.has("fcc")) + static_cast<int>(params.has("fl")) +
                   static_cast<int>(params.has("fl_x") || params.has("fl_y"));
  if (ways > 1)
    params.fail(
        params.has("fcc") ? "fcc" : "fl",
        "give the confinement one way only: fcc, or fl, or fl_x and fl_y, or rho_s and fyh");
  const bool hoops = params.has("rho_s") && params.has("fyh");
  if ((params.has("rho_s") || params.has("fyh")) && !hoops)
    params.fail(params.has("rho_s") ? "rho_s" : "fyh", "rho_s and fyh go together");
  double fcc = 0.0;
  if (params.has("fcc")) {
    fcc = negative(params, "fcc");
    if (!(fcc <= fc)) params.fail("fcc", "must be at least the unconfined fc = " + text(fc));
  } else if (params.has("fl")) {
    fcc = -mander_confined_strength(fco, params.real("fl"));
  } else if (params.has("fl_x") || params.has("fl_y")) {
    if (!(params.has("fl_x") && params.has("fl_y")))
      params.fail(params.has("fl_x") ? "fl_x" : "fl_y", "fl_x and fl_y go together");
    fcc = -mander_confined_strength(fco, params.real("fl_x"), params.real("fl_y"));
  } else if (hoops) {
    fcc = -mander_confined_strength(
        fco,
        circular_confining_stress(params.real("rho_s"), params.real("fyh"), params.real("ke")));
  } else {
    params.fail("fcc", "missing: give fcc, or fl, or fl_x and fl_y, or rho_s and fyh");
  }
  const double eps_cc = mander_peak_strain(eps_c0, fc, fcc);
  double eps_cu = 0.0;
  if (params.has("eps_cu")) {
    eps_cu = negative(params, "eps_cu");
  } else {
    if (!hoops) params.fail("eps_cu", "missing: give eps_cu, or rho_s and fyh for Priestley's");
    eps_cu = -priestley_ultimate_strain(params.real("rho_s"), params.real("fyh"),
                                        params.real("eps_su"), -fcc);
  }
  if (!(eps_cu < eps_cc))
    params.fail(params.has("eps_cu") ? "eps_cu" : "rho_s",
                "the crushing strain " + text(eps_cu) + " must be beyond the strain eps_cc = " +
                    text(eps_cc) + " at the confined strength");
  if (!(Ec > fcc / eps_cc))
    params.fail("Ec", "must exceed the secant modulus fcc/eps_cc = " + text(fcc / eps_cc));
  const double fcu = params.real("fcu");
  if (!(fcu <= 0.0 && fcu >= fcc))
    params.fail("fcu", "must lie between fcc = " + text(fcc) + " and 0 (compression negative)");
  const Tension tension = tension_params(params, fc);
  auto envelope = std::make_shared<ManderEnvelope>(fcc, eps_cc, Ec, eps_cu, fcu);
  check_focal_point(params, *envelope, tension.lambda);
  return std::make_unique<YassinConcrete>(std::move(envelope), tension.lambda, tension.ft,
                                          tension.Ets, shear_modulus(params, Ec));
}

}  // namespace chord::concrete_steel
