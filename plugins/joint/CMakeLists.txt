# joint: the joint element of thesis chapter 5 (two coincident nodes, decoupled local
# curves from the joint-curve plugins), 2D (eq. 5.1–5.4) and 3D (eq. 5.5–5.10).
chord_add_plugin(chord_joint SOURCES joint_plugin.cpp LIBRARIES chord_beam chord_joint_curve)
