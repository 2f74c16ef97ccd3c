# The standard processors. They register through the same plugin entry
# (voxflow_plugin_entry-shaped, see framework/voxflow/plugin.h) that a plugin
# library exports; the executables call it explicitly.
file(GLOB_RECURSE VOXFLOW_PROCESSOR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
file(GLOB_RECURSE VOXFLOW_PROCESSOR_SHADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl)
add_library(voxflow_processors SHARED ${VOXFLOW_PROCESSOR_SOURCES})
add_library(voxflow::processors ALIAS voxflow_processors)
set_target_properties(voxflow_processors PROPERTIES OUTPUT_NAME voxflow-processors EXPORT_NAME processors
                      VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
target_include_directories(voxflow_processors PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/voxflow/processors>)
target_link_libraries(voxflow_processors PUBLIC voxflow::core voxflow::gl PRIVATE ${TINYGLTF_LIBRARY})
# glTF reading and writing (mesh_source/, mesh_writer/) are the only users.
target_include_directories(voxflow_processors SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
voxflow_embed_shaders(TARGET voxflow_processors FUNCTION standardProcessorShaders
                      BASE ${CMAKE_CURRENT_SOURCE_DIR} FILES ${VOXFLOW_PROCESSOR_SHADERS})
