# A user's own element type, built outside chord against the installed kernel:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<chord install prefix> && cmake --build build
# Then name build/libuser_truss.so in a run file's `plugins:` (or in CHORD_PLUGIN_PATH).
cmake_minimum_required(VERSION 3.25)
project(user_truss LANGUAGES CXX)
find_package(chord REQUIRED)
chord_add_plugin(user_truss SOURCES user_truss.cpp)
