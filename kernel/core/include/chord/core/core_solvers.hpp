#pragma once
/// \file core_solvers.hpp
/// The core's own linear solver, registered like any plugin's: `frontal` (thesis 7.3.2),
/// the default.

#include <chord/registry.hpp>

namespace chord {

/// Register `frontal` (the library column of `chord plugins` says "chord core").
void register_core_solvers(Registry& registry);

}  // namespace chord
