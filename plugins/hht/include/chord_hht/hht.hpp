#pragma once
/// \file hht.hpp
/// The `hht` integrator (Hilber, Hughes & Taylor 1977): schema and factory. The scheme is the
/// time_schemes library's (chord_time_schemes/newmark_scheme.hpp).

#include <chord/integrator.hpp>
#include <chord/params.hpp>
#include <chord_time_schemes/newmark_scheme.hpp>
#include <memory>

namespace chord::dynamics {

const char* hht_description();

ParamSchema hht_schema();

std::unique_ptr<TimeIntegrator> make_hht(const ParamSet& p);

}  // namespace chord::dynamics
