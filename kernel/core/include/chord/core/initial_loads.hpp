#pragma once
/// \file initial_loads.hpp
/// What every analysis does first: plan the element assembly order (thesis 7.3.2.1) and
/// apply the initial loads in full, statically, before the phases or stages (7.5.1.9).

#include <chord/core/analysis_observer.hpp>
#include <chord/core/model.hpp>
#include <chord/core/newton_iteration.hpp>
#include <chord/core/run_record.hpp>
#include <chord/core/structure_state.hpp>
#include <vector>

namespace chord {

/// Automatic element order, logged with its maximum nodal front (also put in `summary`).
std::vector<std::size_t> plan_assembly_order(const Model& model, AnalysisObserver& observer,
                                             RunSummary& summary);

/// Apply the model's initial loads (load control 0 → 1 with step reduction) and make them
/// the base load of what follows. False (with summary.message) when they cannot be applied.
bool apply_initial_loads(NewtonIteration& newton, StructureState& state, const Model& model,
                         const SolutionSettings& solution, AnalysisObserver& observer,
                         RunSummary& summary);

}  // namespace chord
