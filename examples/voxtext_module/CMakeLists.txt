# An out-of-tree module (issue 19's proof that a module is the unit of
# extension): it adds a volume reader for a made-up text format (.vxt), a
# processor, and a migration for that processor's saved form. Built OUTSIDE
# the Voxflow tree against an installed Voxflow (tests/sdk/sdk_check.sh):
#   cmake -S examples/voxtext_module -B /tmp/vxt -DCMAKE_PREFIX_PATH=<voxflow prefix>
#   cmake --build /tmp/vxt && ctest --test-dir /tmp/vxt
cmake_minimum_required(VERSION 3.25)
project(voxflow_voxtext LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow 0.3 REQUIRED)

voxflow_add_plugin(voxflow_voxtext SOURCES src/voxtext_reader.cpp src/volume_scale.cpp src/module.cpp)

enable_testing()
find_package(GTest REQUIRED)
add_executable(test_voxtext tests/test_voxtext.cpp)
target_link_libraries(test_voxtext PRIVATE voxflow::processors GTest::gtest_main)
target_compile_definitions(test_voxtext PRIVATE PLUGIN_FILE="$<TARGET_FILE:voxflow_voxtext>"
                           EXAMPLE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(test_voxtext voxflow_voxtext)
add_test(NAME voxtext COMMAND test_voxtext)
