cmake_minimum_required(VERSION 3.25)
project(voxflow VERSION 0.2.0 LANGUAGES CXX)

option(VOXFLOW_BUILD_TESTS "Build the unit and GL tests" ON)
option(VOXFLOW_BUILD_EDITOR "Build the GLFW + Dear ImGui graph editor" ON)
option(VOXFLOW_BUILD_BENCH "Build the benchmarks in bench/" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Everything lands in build/bin and build/lib; executables find the shared
# libraries (and plugins) next to them through a relative RUNPATH, in the
# build tree and in an installed one (which can therefore be moved).
include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_BUILD_RPATH "$ORIGIN/../lib")
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_CXX_VISIBILITY_PRESET default)

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(nlohmann_json 3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)
# tinygltf (Debian's libtinygltf-dev): one shared library and one header; its
# CMake config is not relied upon, so the plain find_* calls work everywhere.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_library(TINYGLTF_LIBRARY tinygltf REQUIRED)
include(cmake/EmbedShaders.cmake)

add_subdirectory(framework)
add_subdirectory(ports)
add_subdirectory(processors)
add_subdirectory(app)
add_subdirectory(examples)
if(VOXFLOW_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VOXFLOW_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
include(cmake/Install.cmake)
