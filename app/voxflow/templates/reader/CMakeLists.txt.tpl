# @TITLE@: a Voxflow module with a volume reader for @EXT@ files (written by
# `voxflow new-reader`).
cmake_minimum_required(VERSION 3.25)
project(@SNAKE@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow @VERSION_MM@ REQUIRED)

# The module: a shared library with the entry point of src/module.cpp.
voxflow_add_plugin(@SNAKE@ SOURCES src/@SNAKE@.cpp src/module.cpp)

# Its test loads the built module beside the standard ones, the way
# `voxflow` does, and reads a file through the application's readers.
enable_testing()
find_package(GTest REQUIRED)
add_executable(test_@SNAKE@ tests/test_@SNAKE@.cpp)
target_link_libraries(test_@SNAKE@ PRIVATE voxflow::processors GTest::gtest_main)
target_compile_definitions(test_@SNAKE@ PRIVATE PLUGIN_FILE="$<TARGET_FILE:@SNAKE@>")
add_dependencies(test_@SNAKE@ @SNAKE@)
add_test(NAME @SNAKE@ COMMAND test_@SNAKE@)
