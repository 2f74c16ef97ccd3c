# @TITLE@: a Voxflow plugin (written by `voxflow new-processor`).
cmake_minimum_required(VERSION 3.25)
project(@SNAKE@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow @VERSION_MM@ REQUIRED)

# The plugin: a shared module with the entry point of src/plugin.cpp@SHADER_NOTE@.
voxflow_add_plugin(@SNAKE@
  SOURCES src/@SNAKE@.cpp src/plugin.cpp@SHADERS@)

# Its test loads the built plugin the way `voxflow` does and runs it.
enable_testing()
find_package(GTest REQUIRED)
add_executable(test_@SNAKE@ tests/test_@SNAKE@.cpp)
target_link_libraries(test_@SNAKE@ PRIVATE voxflow::processors GTest::gtest_main)
target_compile_definitions(test_@SNAKE@ PRIVATE PLUGIN_FILE="$<TARGET_FILE:@SNAKE@>")
add_dependencies(test_@SNAKE@ @SNAKE@)
add_test(NAME @SNAKE@ COMMAND test_@SNAKE@)
