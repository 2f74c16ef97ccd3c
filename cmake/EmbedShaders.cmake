# voxflow_embed_shaders(TARGET target FUNCTION name BASE dir FILES a.frag b.vert ...)
#
# Shaders live as files next to their processor. They are compiled into the
# library that uses them, so a binary never depends on where it was built, and
# each keeps its file name (relative to BASE) so that a GLSL error can name
# the file and line. The generated file defines
#   std::span<const voxflow::gl::ShaderFile> voxflow::generated::<name>();
# which the library's code hands to a voxflow::gl::ShaderSources.
# Setting VOXFLOW_SHADER_DIR at run time reads the files from disk instead,
# so shaders can be edited without rebuilding.
#
# Installed with the CMake package (lib/cmake/voxflow/), so plugins built
# against an installed Voxflow embed their shaders the same way.
set(VOXFLOW_EMBED_SHADERS_SCRIPT ${CMAKE_CURRENT_LIST_DIR}/EmbedShadersScript.cmake)
function(voxflow_embed_shaders)
  cmake_parse_arguments(ARG "" "TARGET;FUNCTION;BASE" "FILES" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${ARG_FUNCTION}.cpp)
  set(deps)
  foreach(f IN LISTS ARG_FILES)
    list(APPEND deps ${ARG_BASE}/${f})
  endforeach()
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DBASE=${ARG_BASE} -DFUNCTION=${ARG_FUNCTION}
            "-DFILES=${ARG_FILES}" -P ${VOXFLOW_EMBED_SHADERS_SCRIPT}
    DEPENDS ${deps} ${VOXFLOW_EMBED_SHADERS_SCRIPT}
    COMMENT "Embedding shaders for ${ARG_TARGET}"
    VERBATIM)  # keeps the ";" of the FILES list from the shell
  target_sources(${ARG_TARGET} PRIVATE ${out})
endfunction()
