# Linear solvers of the equilibrium iterations: `frontal` (the kernel's frontal solver,
# kernel/src/frontal_solver.cpp, registered here like any plugin) and `sparse` (Eigen's
# sparse direct solvers with fill-reducing orderings).
chord_add_plugin(chord_solvers SOURCES solvers_plugin.cpp sparse_solver.cpp)
