#pragma once
// One shader source file compiled into a library by voxflow_embed_shaders()
// (cmake/EmbedShaders.cmake): its name relative to the library's source
// folder (e.g. "volume/raycaster/raycaster.frag") and its text.
namespace voxflow::gl {

struct ShaderFile {
  const char* name;
  const char* source;
};

}  // namespace voxflow::gl
