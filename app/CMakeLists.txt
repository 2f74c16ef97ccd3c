# What both executables share: registry and plugin set-up.
add_library(voxflow_app_common STATIC common/app_setup.cpp)
target_include_directories(voxflow_app_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(voxflow_app_common PUBLIC voxflow::processors)
target_compile_definitions(voxflow_app_common PRIVATE VOXFLOW_INSTALL_LIBDIR="${CMAKE_INSTALL_LIBDIR}")
# --python FILE.py: embed Python where the module is built (python/).
if(TARGET voxflow_python_embed)
  target_link_libraries(voxflow_app_common PUBLIC voxflow_python_embed)
  target_compile_definitions(voxflow_app_common PRIVATE VOXFLOW_WITH_PYTHON)
endif()

file(GLOB VOXFLOW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/*.cpp)
add_executable(voxflow ${VOXFLOW_CLI_SOURCES})
target_link_libraries(voxflow PRIVATE voxflow_app_common)
set_source_files_properties(voxflow/version_command.cpp voxflow/scaffold.cpp PROPERTIES
                            COMPILE_DEFINITIONS VOXFLOW_VERSION="${PROJECT_VERSION}")
# The templates of `new-processor` and `new-reader` are files, embedded the
# way shaders are (scaffold.h).
file(GLOB_RECURSE VOXFLOW_SCAFFOLD_TEMPLATES CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/templates
     ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/templates/*.tpl)
voxflow_embed_shaders(TARGET voxflow FUNCTION scaffoldTemplates BASE ${CMAKE_CURRENT_SOURCE_DIR}/voxflow/templates
                      FILES ${VOXFLOW_SCAFFOLD_TEMPLATES})

if(VOXFLOW_BUILD_EDITOR AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/editor/CMakeLists.txt)
  add_subdirectory(editor)
endif()
# mpirun ... voxflow render --distributed: where Open MPI was found (processors/distributed).
if(TARGET voxflow_distributed)
  target_link_libraries(voxflow PRIVATE voxflow_distributed)
  target_compile_definitions(voxflow PRIVATE VOXFLOW_WITH_MPI)
endif()
