# An element whose parameter is a list of registered materials, built outside chord against
# the installed package:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<chord install prefix> && cmake --build build
cmake_minimum_required(VERSION 3.25)
project(layered_bar LANGUAGES CXX)
find_package(chord REQUIRED)
chord_add_plugin(layered_bar SOURCES layered_bar.cpp)
