#pragma once
/// \file newmark.hpp
/// The `newmark` integrator: schema and factory (thesis 6.2, eq. 6.1–6.6); the scheme is
/// the time_schemes library's (chord_time_schemes/newmark_scheme.hpp).

#include <chord/integrator.hpp>
#include <chord/params.hpp>
#include <chord_time_schemes/newmark_scheme.hpp>
#include <memory>
#include <string>

namespace chord::dynamics {

const char* newmark_description();

ParamSchema newmark_schema();

std::unique_ptr<TimeIntegrator> make_newmark(const ParamSet& p);

}  // namespace chord::dynamics
