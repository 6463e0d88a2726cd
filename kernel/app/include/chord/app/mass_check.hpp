#pragma once
/// \file mass_check.hpp
/// An eigen analysis needs mass (thesis 7.5.1.1: K·φ = ω²·M·φ): checked with the run file,
/// so that `chord check` reports a model without any (issue 20) instead of the run stopping.

#include <chord/core/model.hpp>
#include <chord/registry.hpp>
#include <chord/value.hpp>
#include <string>

namespace chord {

/// Throws InputError at the run file's analysis type when no element gives mass at a free
/// freedom (the elements' inertia tangents at rest, as run_eigen_analysis assembles them).
/// "lumped_mass or cubic_mass elements": the registered elements that declare they carry mass
/// (ElementShape::carries_mass), for messages; "elements that carry mass" when none does.
std::string mass_elements(const Registry& registry);

/// The message names the registered elements that declare they carry mass.
void require_mass_for_eigen(Model& model, const Value& root, const Registry& registry);

}  // namespace chord
