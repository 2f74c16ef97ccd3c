# The framework is two shared libraries, so that plugins and the executables
# share one copy of each and a plugin that only computes links no GL:
#
#   voxflow_core (voxflow::core)  graph, evaluator, properties, workspace I/O,
#       registry, plugin loading, data types and their ports, readers,
#       phantoms, CPU drawing and the shared image helpers. No GL headers and
#       no GL libraries, not even transitively (tests/unit/test_core_links.cpp
#       checks the link line of libvoxflow-core.so).
#   voxflow_gl (voxflow::gl)  framework/voxflow/gl/: contexts, RAII GL
#       objects, shaders, volume textures. Links voxflow::core and OpenGL/EGL.
file(GLOB_RECURSE VOXFLOW_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/*.cpp)
list(FILTER VOXFLOW_CORE_SOURCES EXCLUDE REGEX "/voxflow/gl/")
file(GLOB VOXFLOW_GL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/gl/*.cpp)

add_library(voxflow_core SHARED ${VOXFLOW_CORE_SOURCES})
add_library(voxflow::core ALIAS voxflow_core)
set_target_properties(voxflow_core PROPERTIES OUTPUT_NAME voxflow-core EXPORT_NAME core
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
# The port kinds (ports/voxflow/ports/) are header-only and belong to the core.
target_include_directories(voxflow_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/ports>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(voxflow_core
  PUBLIC nlohmann_json::nlohmann_json glm::glm
  PRIVATE PNG::PNG ZLIB::ZLIB Threads::Threads ${CMAKE_DL_LIBS})

add_library(voxflow_gl SHARED ${VOXFLOW_GL_SOURCES})
add_library(voxflow::gl ALIAS voxflow_gl)
set_target_properties(voxflow_gl PROPERTIES OUTPUT_NAME voxflow-gl EXPORT_NAME gl
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_compile_definitions(voxflow_gl PUBLIC GL_GLEXT_PROTOTYPES)
target_link_libraries(voxflow_gl PUBLIC voxflow_core OpenGL::OpenGL OpenGL::EGL)

# Compatibility for code written before the split: both libraries.
add_library(voxflow_framework INTERFACE)
add_library(voxflow::framework ALIAS voxflow_framework)
target_link_libraries(voxflow_framework INTERFACE voxflow_core voxflow_gl)

# Readers: DICOM through GDCM, NIfTI orientation maths through nifticlib.
# Debian 12's NIfTI CMake config points at a missing file, so it is found by hand.
find_package(GDCM REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti2_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTI2_LIBRARY nifti2 REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)
target_include_directories(voxflow_core PRIVATE ${GDCM_INCLUDE_DIRS} ${NIFTI_INCLUDE_DIR})
target_link_libraries(voxflow_core PRIVATE gdcmMSFF ${NIFTI2_LIBRARY} ${ZNZ_LIBRARY})
