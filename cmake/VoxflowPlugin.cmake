# voxflow_add_plugin(NAME SOURCES a.cpp ... [SHADERS s.frag ...] [SHADER_BASE dir] [LINK lib ...])
#
# Builds a Voxflow plugin the way the in-tree processors are built: a shared
# module lib<NAME>.so (no "lib" twice) that links voxflow::core, plus
# voxflow::gl when it has shaders, plus LINK. One of the sources defines the
# entry point with VOXFLOW_PLUGIN(...) (voxflow/plugin.h), which stamps the
# plugin with the plugin ABI number and the compiler's C++ ABI tag it was
# compiled with; the loader checks both before it calls anything else.
#
# SHADERS are embedded into the library (voxflow_embed_shaders, as for the
# standard processors), each under its path relative to SHADER_BASE (default:
# the folder of the first shader), and reached through
#   std::span<const voxflow::gl::ShaderFile> voxflow::generated::<NAME>_shaders();
# (NAME with characters other than letters, digits and '_' replaced by '_'),
# which the plugin hands to a voxflow::gl::ShaderSources. VOXFLOW_SHADER_DIR
# overrides them from disk at run time, as for every library.
include(${CMAKE_CURRENT_LIST_DIR}/EmbedShaders.cmake)

function(voxflow_add_plugin name)
  cmake_parse_arguments(ARG "" "SHADER_BASE" "SOURCES;SHADERS;LINK" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "voxflow_add_plugin(${name}): no SOURCES")
  endif()
  add_library(${name} MODULE ${ARG_SOURCES})
  string(REGEX REPLACE "^lib" "" output ${name})
  set_target_properties(${name} PROPERTIES PREFIX lib OUTPUT_NAME ${output}
                        CXX_STANDARD 20 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  target_link_libraries(${name} PRIVATE voxflow::core ${ARG_LINK})
  if(ARG_SHADERS)
    target_link_libraries(${name} PRIVATE voxflow::gl)
    set(base ${ARG_SHADER_BASE})
    if(NOT base)
      list(GET ARG_SHADERS 0 first)
      get_filename_component(base ${first} DIRECTORY)
    endif()
    get_filename_component(base ${base} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    set(relative)
    foreach(shader IN LISTS ARG_SHADERS)
      get_filename_component(abs ${shader} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
      file(RELATIVE_PATH rel ${base} ${abs})
      list(APPEND relative ${rel})
    endforeach()
    string(MAKE_C_IDENTIFIER "${name}_shaders" function)
    voxflow_embed_shaders(TARGET ${name} FUNCTION ${function} BASE ${base} FILES ${relative})
  endif()
endfunction()
