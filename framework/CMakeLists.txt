# The framework is two shared libraries, so that plugins and the executables
# share one copy of each and a plugin that only computes links no GL:
#
#   voxflow_core (voxflow::core)  the engine: graph/, properties/, composite/,
#       workspace/, plugin/ (modules, registries, the loader), io/ (bounded
#       file reading, the volume reader interface), data/ (Volume, Image,
#       Mesh, ... that every module's ports carry) and image/ helpers. It
#       links no GL, EGL, GDCM, nifticlib or tinygltf, not even transitively
#       (tests/unit/test_core_links.cpp checks with ldd and the includes):
#       readers, phantoms and text drawing live in the modules under
#       processors/ that use them.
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
# The SDK version a plugin must be rebuilt against (the loader's message).
target_compile_definitions(voxflow_core PRIVATE
  VOXFLOW_SDK_VERSION="${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}")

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

