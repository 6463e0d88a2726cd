# joint: the joint element of thesis chapter 5 (two coincident nodes, decoupled local
# curves from the joint-curve plugins), 2D (eq. 5.1–5.4) and 3D (eq. 5.5–5.10).
chord_plugin_objects(chord_joint SOURCES src/joint3d.cpp src/joint_params.cpp
                     LIBRARIES chord_beam chord_joint_curve)
chord_add_plugin(chord_joint SOURCES src/joint_plugin.cpp
                 LIBRARIES chord_joint_objects chord_beam chord_joint_curve)
# The tests build the curves of the joint_curves plugin directly.
chord_plugin_tests(chord_joint SOURCES tests/test_joint.cpp LIBRARIES chord_joint_curves_objects)
