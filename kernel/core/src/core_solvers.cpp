/// \file core_solvers.cpp
#include <chord/core/core_solvers.hpp>
#include <chord/core/frontal_solver.hpp>

namespace chord {

void register_core_solvers(Registry& registry) {
  registry.set_current_library("chord core (built in)");
  registry.add_solver(
      "frontal",
      "frontal solver (Irons; thesis 7.3.2), the default: elements assembled in the order "
      "chosen at the start (front minimisation), each node eliminated after its last element, "
      "blocked in panels; memory grows with elements x front. Best for frames, whose fronts "
      "stay narrow",
      ParamSchema{}, [](const ParamSet&) -> std::unique_ptr<LinearSolver> {
        return std::make_unique<FrontalSolver>();
      });
  registry.declare_default(PluginKind::solver, "frontal");
  registry.set_current_library("");
}

}  // namespace chord
