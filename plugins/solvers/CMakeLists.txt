# Linear solvers of the equilibrium iterations: `frontal` (the kernel's frontal solver,
# kernel/src/frontal_solver.cpp, registered here like any plugin) and `sparse` (Eigen's
# sparse direct solvers with fill-reducing orderings). The kernel's frontal-solver tests
# (tests/unit/test_frontal_solver.cpp) compare against the sparse solver: they link
# chord_solvers_objects.
chord_plugin_objects(chord_solvers SOURCES src/sparse_solver.cpp)
chord_add_plugin(chord_solvers SOURCES src/solvers_plugin.cpp LIBRARIES chord_solvers_objects)

# CHOLMOD (Debian: libsuitesparse-dev) adds the `cholmod` solver: supernodal LLᵀ. The
# SparseSolver class holds a CHOLMOD factorization then, so whatever includes its header
# gets the definition and the library (PUBLIC).
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  target_include_directories(chord_solvers_objects SYSTEM PUBLIC ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(chord_solvers_objects PUBLIC ${CHOLMOD_LIBRARY})
  target_compile_definitions(chord_solvers_objects PUBLIC CHORD_HAVE_CHOLMOD)
  message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY} (the cholmod solver)")
else()
  message(STATUS "CHOLMOD not found: no cholmod solver (install libsuitesparse-dev)")
endif()
