# Writes the C++ table of embedded shader files (see EmbedShaders.cmake).
set(body "#include \"voxflow/gl/shader_file.h\"\n#include <span>\nnamespace voxflow::generated {\nnamespace {\nconst voxflow::gl::ShaderFile kFiles[] = {\n")
foreach(f IN LISTS FILES)
  file(READ ${BASE}/${f} src)
  string(APPEND body "  {\"${f}\", R\"VOXFLOW_GLSL(${src})VOXFLOW_GLSL\"},\n")
endforeach()
string(APPEND body "  {nullptr, nullptr},  // keeps the array non-empty\n};\n}  // namespace\nstd::span<const voxflow::gl::ShaderFile> ${FUNCTION}() {\n  return {kFiles, sizeof(kFiles) / sizeof(kFiles[0]) - 1};\n}\n}  // namespace voxflow::generated\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
