# Linear solvers of the equilibrium iterations (the default, `frontal`, is the core's own,
# kernel/core/src/core_solvers.cpp): `sparse` (Eigen's
# sparse direct solvers with fill-reducing orderings).
chord_add_plugin(chord_solvers SOURCES solvers_plugin.cpp sparse_solver.cpp)

# CHOLMOD (Debian: libsuitesparse-dev) adds the `cholmod` solver: supernodal LLᵀ.
find_path(CHOLMOD_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(CHOLMOD_LIBRARY cholmod)
if(CHOLMOD_INCLUDE_DIR AND CHOLMOD_LIBRARY)
  target_include_directories(chord_solvers SYSTEM PRIVATE ${CHOLMOD_INCLUDE_DIR})
  target_link_libraries(chord_solvers PRIVATE ${CHOLMOD_LIBRARY})
  target_compile_definitions(chord_solvers PRIVATE CHORD_HAVE_CHOLMOD)
  message(STATUS "CHOLMOD: ${CHOLMOD_LIBRARY} (the cholmod solver)")
else()
  message(STATUS "CHOLMOD not found: no cholmod solver (install libsuitesparse-dev)")
endif()
