# joint_curves: force–displacement curves for the joint element's local freedoms
# (thesis 5.3.1): linear (type 1), asymmetric_cyclic (type 3, fig. 5.6) and gap (fig. 5.7.d).
chord_plugin_objects(chord_joint_curves SOURCES src/joint_curves.cpp)
chord_add_plugin(chord_joint_curves SOURCES src/joint_curves_plugin.cpp
                 LIBRARIES chord_joint_curves_objects)
