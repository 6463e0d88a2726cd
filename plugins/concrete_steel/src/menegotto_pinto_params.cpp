/// \file menegotto_pinto_params.cpp
/// Schema, description and factory of `menegotto_pinto`.

#include <chord/params.hpp>
#include <chord_concrete_steel/material_params.hpp>
#include <chord_concrete_steel/menegotto_pinto.hpp>
#include <memory>

namespace chord::concrete_steel {

const char* const kMenegottoPintoDescription =
    "Giuffre-Menegotto-Pinto steel with isotropic hardening (Menegotto & Pinto 1973; Filippou, "
    "Popov & Bertero 1983): on each branch s* = b e* + (1 - b) e*/(1 + e*^R)^(1/R), e* = "
    "(e - eps_r)/(eps_0 - eps_r), s* = (s - s_r)/(s_0 - s_r), from the last reversal (eps_r, "
    "s_r) to the intersection (eps_0, s_0) of the elastic line (slope E) and the yield "
    "asymptote (slope b E, through +-(fy + shift)); R = R0 (1 - cR1 xi/(cR2 + xi)), xi = "
    "|eps_m - eps_0|/eps_y the plastic excursion, updated at each reversal; isotropic shift "
    "a1 fy ((eps_max - eps_min)/(2 a2 eps_y) - 1) of the compression asymptote (a3, a4 for "
    "tension), none below zero";

ParamSchema menegotto_pinto_schema() {
  ParamSchema schema;
  schema.required("fy", ParamType::real, "initial yield stress").positive();
  schema.required("E", ParamType::real, "Young's modulus").positive();
  schema
      .required("b", ParamType::real,
                "strain-hardening ratio: slope of the yield asymptotes over E, 0 <= b < 1")
      .range(0.0, 1.0);
  schema
      .optional("R0", ParamType::real, "20",
                "curvature parameter of the virgin branch (large: sharp, bilinear-like yield)")
      .positive();
  schema
      .optional("cR1", ParamType::real, "0.925",
                "curvature degradation: R = R0 (1 - cR1 xi/(cR2 + xi)), 0 <= cR1 < 1")
      .range(0.0, 1.0);
  schema.optional("cR2", ParamType::real, "0.15", "curvature degradation (see cR1)").positive();
  schema
      .optional("a1", ParamType::real, "0",
                "isotropic hardening of the compression asymptote: shift a1 fy after a half "
                "strain range of 2 a2 eps_y (0: none)")
      .non_negative();
  schema.optional("a2", ParamType::real, "1", "strain scale of a1, in units of eps_y").positive();
  schema
      .optional("a3", ParamType::real, "0",
                "isotropic hardening of the tension asymptote: shift a3 fy after a half strain "
                "range of 2 a4 eps_y (0: none)")
      .non_negative();
  schema.optional("a4", ParamType::real, "1", "strain scale of a3, in units of eps_y").positive();
  return add_shear_modulus_params(schema, "0.3");
}

std::unique_ptr<UniaxialMaterial> make_menegotto_pinto(const ParamSet& params) {
  MenegottoPintoParameters p;
  p.fy = params.real("fy");
  p.E = params.real("E");
  p.b = params.real("b");
  if (!(p.b < 1.0)) params.fail("b", "must be < 1 (b = 1 is elastic: use type elastic)");
  p.R0 = params.real("R0");
  p.cR1 = params.real("cR1");
  if (!(p.cR1 < 1.0)) params.fail("cR1", "must be < 1 (R must stay positive)");
  p.cR2 = params.real("cR2");
  p.a1 = params.real("a1");
  p.a2 = params.real("a2");
  p.a3 = params.real("a3");
  p.a4 = params.real("a4");
  p.G = shear_modulus(params, p.E);
  return std::make_unique<MenegottoPintoSteel>(p);
}

}  // namespace chord::concrete_steel
