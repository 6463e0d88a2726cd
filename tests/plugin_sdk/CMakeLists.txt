# Users' own plugins, built outside chord against the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<chord install prefix> && cmake --build build
# Then name build/libuser_truss.so or build/libuser_beam.so in a run file's `plugins:` (or
# put the folder in CHORD_PLUGIN_PATH).
cmake_minimum_required(VERSION 3.25)
project(user_plugins LANGUAGES CXX)
find_package(chord REQUIRED)
# A truss bar from the plugin SDK alone (chord::sdk).
chord_add_plugin(user_truss SOURCES user_truss.cpp)
# A beam element from chord::beam's BeamElement2d and a user law.
chord_add_plugin(user_beam SOURCES user_beam.cpp LIBRARIES chord::beam)
