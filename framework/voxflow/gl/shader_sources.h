#pragma once
// The shader files a library can build programs from, and buildProgram,
// which turns them into a Program.
//
// Shader files live next to the code that uses them and are compiled into
// its library (voxflow_embed_shaders, cmake/EmbedShaders.cmake), each under
// its name relative to the library's source folder. Setting
// VOXFLOW_SHADER_DIR to that folder (several folders: separated by ':')
// reads the files from disk instead, each time a program is built, so a
// shader can be edited and rebuilt without recompiling; a file not found
// there comes from the embedded table.
//
// The framework's own files, under the reserved prefix "voxflow/", are in
// every ShaderSources:
//   voxflow/fullscreen.vert  the vertex shader of FullscreenPass (out vec2 texCoord)
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/shader_file.h"

namespace voxflow::gl {

class ShaderSources {
 public:
  // The embedded table, overridden by the folders in VOXFLOW_SHADER_DIR
  // (read here, once).
  explicit ShaderSources(std::span<const ShaderFile> files);
  // The embedded table, overridden by `overrideDirs` (the environment is not read).
  ShaderSources(std::span<const ShaderFile> files, std::vector<std::filesystem::path> overrideDirs);
  // Files given as text, name -> source: for tests and generated shaders.
  static ShaderSources fromStrings(std::map<std::string, std::string> files);

  // Whether `name` is embedded (or a framework file) or in an override folder.
  bool contains(std::string_view name) const;
  // The text of `name`: from the first override folder that has the file,
  // else the embedded copy. Throws gl::ShaderError when there is neither, or
  // the file cannot be read.
  std::string source(std::string_view name) const;
  // The embedded and framework file names, sorted.
  std::vector<std::string> names() const;
  const std::vector<std::filesystem::path>& overrideDirectories() const { return overrideDirs_; }

 private:
  ShaderSources() = default;
  void addBuiltins();
  std::map<std::string, std::string, std::less<>> files_;
  std::vector<std::filesystem::path> overrideDirs_;
};

// One shader stage's source as handed to the GL, and the file that each
// source-string number in its #line directives stands for.
struct AssembledShader {
  std::string text;
  std::vector<std::string> fileNames;  // [0] is the main file
};

// Assembles the source of file `name`:
//   #version 450 core
//   #line 1 1            (only with defines; string 1 is "<defines>")
//   #define NAME VALUE   (one per entry of `defines`)
//   #line 1 0
//   ...the file, each `#include "other.glsl"` replaced by that file between
//   #line directives with its own source-string number...
// `defines` entries are "NAME", "NAME VALUE" or "NAME=VALUE". An include
// names a file relative to the including file's folder or to the table's
// root, in that order; each file is included at most once per stage (as if it
// said #pragma once), which also stops include cycles. Includes are expanded
// before GLSL's preprocessor runs, so an #include inside #if is always
// expanded. A file's own #version line is commented out (the line count stays).
// Throws gl::ShaderError for a missing file or include, or a malformed define.
AssembledShader assembleShader(const ShaderSources& sources, std::string_view name,
                               const std::vector<std::string>& defines = {});

struct ShaderStage {
  GLenum stage;      // GL_VERTEX_SHADER, ...
  std::string name;  // file in the ShaderSources
};

// Assembles, compiles and links. Throws gl::ShaderError; a compile error
// names the file and line, e.g.
//   compiling fragment shader edges/edges.frag failed:
//   edges/common.glsl:7:12: error: `undefinedThing' undeclared
Program buildProgram(const ShaderSources& sources, std::span<const ShaderStage> stages,
                     const std::vector<std::string>& defines = {});
Program buildProgram(const ShaderSources& sources, std::string_view vertexName,
                     std::string_view fragmentName, const std::vector<std::string>& defines = {});
Program buildComputeProgram(const ShaderSources& sources, std::string_view computeName,
                            const std::vector<std::string>& defines = {});

}  // namespace voxflow::gl
