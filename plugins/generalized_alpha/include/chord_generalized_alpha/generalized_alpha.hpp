#pragma once
/// \file generalized_alpha.hpp
/// The `generalized_alpha` integrator (Chung & Hulbert 1993): schema and factory.
/// The scheme is the time_schemes library's (chord_time_schemes/newmark_scheme.hpp).

#include <chord/integrator.hpp>
#include <chord/params.hpp>
#include <chord_time_schemes/newmark_scheme.hpp>
#include <memory>

namespace chord::dynamics {

const char* generalized_alpha_description();

ParamSchema generalized_alpha_schema();

std::unique_ptr<TimeIntegrator> make_generalized_alpha(const ParamSet& p);

}  // namespace chord::dynamics
