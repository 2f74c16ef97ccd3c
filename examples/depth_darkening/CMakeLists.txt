# Depth darkening (Luft, Colditz, Deussen 2006: "Image enhancement by
# unsharp masking the depth buffer") as a Voxflow plugin, built OUTSIDE the
# Voxflow tree against an installed Voxflow (the main tree does not build
# this folder):
#   cmake -S examples/depth_darkening -B /tmp/dd -DCMAKE_PREFIX_PATH=<voxflow prefix>
#   cmake --build /tmp/dd && ctest --test-dir /tmp/dd
cmake_minimum_required(VERSION 3.25)
project(voxflow_depth_darkening LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow 0.3 REQUIRED)

# CPU only: links voxflow::core, no GL.
voxflow_add_plugin(voxflow_depth_darkening SOURCES src/depth_darkening.cpp src/plugin.cpp)

enable_testing()
find_package(GTest REQUIRED)
add_executable(test_depth_darkening tests/test_depth_darkening.cpp)
target_link_libraries(test_depth_darkening PRIVATE voxflow::core GTest::gtest_main)
target_compile_definitions(test_depth_darkening PRIVATE PLUGIN_FILE="$<TARGET_FILE:voxflow_depth_darkening>")
add_dependencies(test_depth_darkening voxflow_depth_darkening)
add_test(NAME depth_darkening COMMAND test_depth_darkening)
