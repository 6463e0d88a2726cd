# joint_curves: force–displacement curves for the joint element's local freedoms
# (thesis 5.3.1): linear (type 1), asymmetric_cyclic (type 3, fig. 5.6) and gap (fig. 5.7.d).
# They are objects of the kind "joint_curve", whose interface (include/chord_joint) is an
# installed header library, chord::joint_curve: a user's curve plugin builds against it.
add_library(chord_joint_curve INTERFACE)
add_library(chord::joint_curve ALIAS chord_joint_curve)
target_include_directories(chord_joint_curve INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(chord_joint_curve PROPERTIES EXPORT_NAME joint_curve)
install(TARGETS chord_joint_curve EXPORT chordTargets)
install(DIRECTORY include/chord_joint DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
chord_add_plugin(chord_joint_curves SOURCES joint_curves_plugin.cpp LIBRARIES chord_joint_curve)
