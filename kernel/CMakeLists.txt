# The kernel, as three libraries with one dependency direction (docs/architecture.md):
#   sdk/   chord_sdk   what a plugin compiles against and links (elements, materials,
#                      sections, integrators, solvers, the registry, parameters, values,
#                      state archives, the plugin macro); the only kernel library a plugin sees
#   core/  chord_core  the numerics: model, assembly, frontal reduction and element ordering,
#                      the Newton iteration, the increment loop and its strategies,
#                      subdivision, eigenvalues; depends on the SDK and Eigen only
#   app/   chord_app   run files, results, VTK, plots, report, progress, checkpoint files,
#                      batch/IDA/MPI, plugin loading, the `chord` executable
# tools/check-layering (run by ctest) checks that nothing crosses the other way.

# --- plugin SDK ----------------------------------------------------------------------------
file(GLOB CHORD_SDK_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/chord/*.hpp")
file(GLOB CHORD_SDK_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/sdk/src/*.cpp")
# The ABI tag a plugin must match (chord/version.hpp): a hash of the SDK headers, generated
# at build time whenever one of them changes (sdk/abi_tag.cmake), joined at compile time by
# the compiler's version, Eigen's alignment and the sanitizer build.
set(CHORD_SDK_GENERATED "${CMAKE_CURRENT_BINARY_DIR}/sdk/include")
set(CHORD_ABI_HEADER "${CHORD_SDK_GENERATED}/chord/abi_tag.hpp")
add_custom_command(OUTPUT "${CHORD_ABI_HEADER}"
  COMMAND ${CMAKE_COMMAND} "-DHEADERS=${CHORD_SDK_HEADERS}"
          "-DTEMPLATE=${CMAKE_CURRENT_SOURCE_DIR}/sdk/abi_tag.hpp.in" "-DOUT=${CHORD_ABI_HEADER}"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/sdk/abi_tag.cmake"
  DEPENDS ${CHORD_SDK_HEADERS} sdk/abi_tag.cmake sdk/abi_tag.hpp.in
  COMMENT "ABI tag of the plugin SDK" VERBATIM)
add_custom_target(chord_abi_tag DEPENDS "${CHORD_ABI_HEADER}")

# Compiled once (an object library) into libchord_sdk.so and into the link-only copy the
# executable is linked with (below).
add_library(chord_sdk_objects OBJECT ${CHORD_SDK_SOURCES})
target_include_directories(chord_sdk_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<BUILD_INTERFACE:${CHORD_SDK_GENERATED}>)
target_link_libraries(chord_sdk_objects PUBLIC Eigen3::Eigen PRIVATE chord_warnings)
add_dependencies(chord_sdk_objects chord_abi_tag)
add_library(chord_sdk SHARED $<TARGET_OBJECTS:chord_sdk_objects>)
add_library(chord::sdk ALIAS chord_sdk)
target_include_directories(chord_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/sdk/include>
  $<BUILD_INTERFACE:${CHORD_SDK_GENERATED}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chord_sdk PUBLIC Eigen3::Eigen PRIVATE chord_warnings chord_shared_linking)
add_dependencies(chord_sdk chord_abi_tag)
if(CHORD_SANITIZE)
  # Plugins built against an installed sanitizer SDK get the same flags (same ABI).
  target_compile_options(chord_sdk INTERFACE $<INSTALL_INTERFACE:${CHORD_SANITIZE_FLAGS}>)
  target_link_options(chord_sdk INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
set_target_properties(chord_sdk PROPERTIES OUTPUT_NAME chord_sdk EXPORT_NAME sdk
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
# The executable names the SDK by its path from bin/ ($ORIGIN/../lib/libchord_sdk.so.0 in
# DT_NEEDED, which the dynamic loader expands and opens): no search of a RUNPATH, whose first
# use made the loader try 12 glibc-hwcaps and legacy subfolders of lib/ (12 failed openat
# and 12 failed stat, about 45 us at every start here; issue 23), and none for the system
# libraries (the executable has no RUNPATH). The plugins' "libchord_sdk.so.0" finds it
# loaded, by its SONAME. The DT_NEEDED comes from this link-only copy, whose SONAME is that
# path; the library installed and loaded is libchord_sdk.so.
add_library(chord_sdk_from_bin SHARED $<TARGET_OBJECTS:chord_sdk_objects>)
target_include_directories(chord_sdk_from_bin INTERFACE
  $<TARGET_PROPERTY:chord_sdk,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(chord_sdk_from_bin PUBLIC Eigen3::Eigen PRIVATE chord_shared_linking)
set_target_properties(chord_sdk_from_bin PROPERTIES NO_SONAME ON
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/link-only")
# (in a response file: no shell or generator quoting of the $)
set(CHORD_SDK_FROM_BIN_SONAME "${CMAKE_CURRENT_BINARY_DIR}/link-only/sdk-soname.rsp")
file(WRITE "${CHORD_SDK_FROM_BIN_SONAME}"
  "-soname=$ORIGIN/../${CMAKE_INSTALL_LIBDIR}/libchord_sdk.so.${PROJECT_VERSION_MAJOR}\n")
target_link_options(chord_sdk_from_bin PRIVATE "LINKER:@${CHORD_SDK_FROM_BIN_SONAME}")

# --- numerical core ------------------------------------------------------------------------
# Compiled once (an object library) into libchord_core.so and into the `chord` executable.
file(GLOB CHORD_CORE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/core/src/*.cpp")
add_library(chord_core_objects OBJECT ${CHORD_CORE_SOURCES})
# The refinement's double-double residual has an FMA clone (target_clones): no contraction
# of its other products into FMAs, so that both clones round alike on every machine.
set_source_files_properties(core/src/solution_refinement.cpp PROPERTIES COMPILE_OPTIONS
                            -ffp-contract=off)
target_include_directories(chord_core_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(chord_core_objects PUBLIC chord_sdk PRIVATE chord_warnings Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(chord_core_objects PRIVATE OpenMP::OpenMP_CXX)
endif()
add_library(chord_core SHARED $<TARGET_OBJECTS:chord_core_objects>)
target_include_directories(chord_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/core/include>)
target_link_libraries(chord_core PUBLIC chord_sdk PRIVATE chord_shared_linking Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(chord_core PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(chord_core PROPERTIES OUTPUT_NAME chord_core
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# --- application ---------------------------------------------------------------------------
file(GLOB CHORD_APP_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/app/src/*.cpp")
list(REMOVE_ITEM CHORD_APP_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/app/src/main.cpp")
add_library(chord_app_objects OBJECT ${CHORD_APP_SOURCES})
target_include_directories(chord_app_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/app/include>)
# yaml-cpp's headers only: its parser is in libchord_yaml_parser.so, loaded when a run file
# needs it (yaml_cpp_parser.hpp).
target_include_directories(chord_app_objects PRIVATE
  $<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(chord_app_objects PUBLIC chord_core_objects
  PRIVATE chord_warnings Boost::headers Threads::Threads)
if(MPI_CXX_FOUND)
  target_link_libraries(chord_app_objects PRIVATE MPI::MPI_CXX)
  target_compile_definitions(chord_app_objects PRIVATE CHORD_HAVE_MPI)
endif()
target_compile_definitions(chord_app_objects PRIVATE BOOST_DLL_USE_STD_FS
  CHORD_PLUGIN_SUBDIR="${CHORD_PLUGIN_SUBDIR}" CHORD_BINDIR="${CMAKE_INSTALL_BINDIR}"
  CHORD_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
add_library(chord_app SHARED $<TARGET_OBJECTS:chord_app_objects>)
target_include_directories(chord_app PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/app/include>)
target_link_libraries(chord_app PUBLIC chord_core
  PRIVATE chord_shared_linking Threads::Threads ${CMAKE_DL_LIBS})
if(MPI_CXX_FOUND)
  target_link_libraries(chord_app PRIVATE MPI::MPI_CXX)
endif()
set_target_properties(chord_app PROPERTIES OUTPUT_NAME chord_app
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

# The full YAML parser (yaml-cpp), a module beside libchord_app.so that the run-file reader
# loads on demand: a plain run file is read without mapping yaml-cpp (issue 23).
add_library(chord_yaml_parser MODULE app/yaml_cpp/yaml_cpp_parser.cpp)
target_include_directories(chord_yaml_parser PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app/include)
target_link_libraries(chord_yaml_parser PRIVATE chord_sdk chord_warnings chord_shared_linking
  yaml-cpp)
set_target_properties(chord_yaml_parser PROPERTIES PREFIX "lib" OUTPUT_NAME chord_yaml_parser
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_LIBRARY_OUTPUT_DIRECTORY}" CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON INSTALL_RPATH "$ORIGIN" BUILD_WITH_INSTALL_RPATH ON)
add_dependencies(chord_app chord_yaml_parser)  # whatever links the reader gets its parser

# The executable holds the application and the core itself (the same objects as
# libchord_app.so and libchord_core.so, which the tests and the Python module link): two
# libraries fewer for the dynamic loader to find, map and relocate at every start, and no
# symbol lookups between them (start-up, issue 23: about 0.7 ms of CPU and 18 page faults
# of a one-step run on the machine measured). Plugins see only libchord_sdk.so, as before.
add_executable(chord app/src/main.cpp $<TARGET_OBJECTS:chord_app_objects>
  $<TARGET_OBJECTS:chord_core_objects>)
target_include_directories(chord PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app/include
  ${CMAKE_CURRENT_SOURCE_DIR}/core/include)
target_link_libraries(chord PRIVATE chord_sdk_from_bin chord_warnings chord_shared_linking Threads::Threads
  ${CMAKE_DL_LIBS})
# The core's objects are compiled with OpenMP; the executable is not linked with libgomp
# but gets the OpenMP entry points they call from openmp_on_demand.cpp, which opens libgomp
# when a run asks for more than one thread (issue 23: a serial run does not map it).
if(OpenMP_CXX_FOUND)
  target_sources(chord PRIVATE app/openmp/openmp_on_demand.cpp)
  # Sanitizer builds link libgomp as well (the entry points above still serve the core and
  # bind to it): they end with the normal exit, which unloads the plugins, and libgomp brought
  # by one of them (CHOLMOD behind the solvers plugin) would go with it, leaving what its
  # start-up allocated unreachable: LeakSanitizer reports that as leaks of the process.
  if(CHORD_SANITIZE)
    target_link_libraries(chord PRIVATE -Wl,--push-state,--no-as-needed -lgomp -Wl,--pop-state)
  endif()
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(chord PRIVATE MPI::MPI_CXX)
endif()
add_dependencies(chord chord_yaml_parser chord_sdk)
# The functions a start runs, side by side (issue 23): the executable's objects are compiled
# with -ffunction-sections and linked by ld.lld in the order of kernel/startup-order.txt
# (tools/bench/startup_order.py writes it from callgrind runs of Lee's frame), the constants
# in the code's segment as with -z noseparate-code (--no-rosegment). Lee's frame's one-step
# run then faults in 12 of the text's 64-KiB windows instead of 23 (docs/performance.md,
# "Start-up, session 10"). Without ld.lld, or in sanitizer and fuzzing builds, the default
# linker and layout.
include(CheckLinkerFlag)
check_linker_flag(CXX "-fuse-ld=lld" CHORD_HAVE_LLD)
option(CHORD_STARTUP_ORDER "Link the chord executable with ld.lld in start-up order" ON)
if(CHORD_STARTUP_ORDER AND CHORD_HAVE_LLD AND NOT CHORD_SANITIZE AND NOT CHORD_FUZZ
   AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang" AND NOT APPLE)
  set(CHORD_STARTUP_ORDER_FILE "${CMAKE_CURRENT_SOURCE_DIR}/startup-order.txt")
  foreach(target chord_core_objects chord_app_objects chord)
    target_compile_options(${target} PRIVATE -ffunction-sections)
  endforeach()
  target_link_options(chord PRIVATE -fuse-ld=lld -Wl,--no-rosegment
    "-Wl,--symbol-ordering-file=${CHORD_STARTUP_ORDER_FILE}" -Wl,--no-warn-symbol-ordering)
  set_property(TARGET chord APPEND PROPERTY LINK_DEPENDS "${CHORD_STARTUP_ORDER_FILE}")
endif()
set_target_properties(chord PROPERTIES INSTALL_RPATH "")  # the SDK by its path (above)
foreach(lib chord_core chord_app)
  set_target_properties(${lib} PROPERTIES INSTALL_RPATH "$ORIGIN")
endforeach()
# The build tree has the install layout, so the build uses the install RPATH too: CMake's
# build RPATH ends with an empty entry (".../build/lib:"), which the dynamic loader reads as
# the current folder — 12 failed openat per system library at every start of `chord`, and a
# libstdc++.so.6 in the folder chord is run from would be loaded (issue 23).
set_target_properties(chord chord_core chord_app PROPERTIES BUILD_WITH_INSTALL_RPATH ON)

# Installed CMake package: find_package(chord) gives chord::sdk (chord::kernel, its old
# name, still works) and chord_add_plugin().
include(CMakePackageConfigHelpers)
install(TARGETS chord_sdk EXPORT chordTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS chord_core chord_app chord_yaml_parser LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS chord RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY sdk/include/chord DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES "${CHORD_SDK_GENERATED}/chord/abi_tag.hpp" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/chord)
install(EXPORT chordTargets NAMESPACE chord:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/chordConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/chordConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/chordConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/chordConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/chordConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/ChordPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)

# --- Python module (a layer above the application; kernel/python/CMakeLists.txt) --------------
add_subdirectory(python)
