# The kernel: a shared library the plugins link against, and the `chord` executable.
file(GLOB CHORD_KERNEL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")

add_library(chord_kernel SHARED ${CHORD_KERNEL_SOURCES})
add_library(chord::kernel ALIAS chord_kernel)
target_include_directories(chord_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(chord_kernel PUBLIC Eigen3::Eigen PRIVATE chord_warnings Boost::headers yaml-cpp ${CMAKE_DL_LIBS})
target_link_libraries(chord_kernel PRIVATE Threads::Threads)
if(OpenMP_CXX_FOUND)
  target_link_libraries(chord_kernel PRIVATE OpenMP::OpenMP_CXX)
endif()
if(MPI_CXX_FOUND)
  target_link_libraries(chord_kernel PRIVATE MPI::MPI_CXX)
  target_compile_definitions(chord_kernel PRIVATE CHORD_HAVE_MPI)
endif()
target_compile_definitions(chord_kernel PRIVATE BOOST_DLL_USE_STD_FS
  CHORD_PLUGIN_SUBDIR="${CHORD_PLUGIN_SUBDIR}" CHORD_BINDIR="${CMAKE_INSTALL_BINDIR}")
if(CHORD_SANITIZE)
  # Plugins built against an installed sanitizer kernel get the same flags (same ABI).
  target_compile_options(chord_kernel INTERFACE $<INSTALL_INTERFACE:${CHORD_SANITIZE_FLAGS}>)
  target_link_options(chord_kernel INTERFACE $<INSTALL_INTERFACE:-fsanitize=address,undefined>)
endif()
set_target_properties(chord_kernel PROPERTIES OUTPUT_NAME chord_kernel EXPORT_NAME kernel
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})

add_executable(chord app/main.cpp)
target_link_libraries(chord PRIVATE chord_kernel chord_warnings)
set_target_properties(chord PROPERTIES INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")

# Installed CMake package: find_package(chord) gives chord::kernel and chord_add_plugin().
include(CMakePackageConfigHelpers)
install(TARGETS chord_kernel EXPORT chordTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS chord RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/chord DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT chordTargets NAMESPACE chord:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/chordConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/chordConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/chordConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/chordConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/chordConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/ChordPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/chord)
