#pragma once
/// \file material_params.hpp
/// Parameter schemas, `describe` texts and factories of `concrete`, `confined_concrete` and
/// `menegotto_pinto`. Compression is negative: fc, eps_c0, fcu, eps_cu, fcc are negative.

#include <chord/material.hpp>
#include <chord/params.hpp>
#include <memory>

namespace chord::concrete_steel {

extern const char* const kConcreteDescription;
ParamSchema concrete_schema();
std::unique_ptr<UniaxialMaterial> make_concrete(const ParamSet& params);

extern const char* const kConfinedConcreteDescription;
ParamSchema confined_concrete_schema();
std::unique_ptr<UniaxialMaterial> make_confined_concrete(const ParamSet& params);

extern const char* const kMenegottoPintoDescription;
ParamSchema menegotto_pinto_schema();
std::unique_ptr<UniaxialMaterial> make_menegotto_pinto(const ParamSet& params);

/// Declares `nu` (with the given default) and `G`; shear_modulus() reads them.
ParamSchema& add_shear_modulus_params(ParamSchema& schema, const char* default_nu);
double shear_modulus(const ParamSet& params, double E);

}  // namespace chord::concrete_steel
