#pragma once
// One compiled shader stage. Programs are usually built from shader files
// with buildProgram (shader_sources.h), which assembles the source and names
// the files; this is the step below it.
#include <span>
#include <string>
#include <string_view>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Shader {
 public:
  Shader() = default;  // owns nothing

  // Compiles `source` as `stage` (GL_VERTEX_SHADER, GL_FRAGMENT_SHADER,
  // GL_COMPUTE_SHADER, ...). `fileNames[i]` names source-string number i,
  // the second number of the `#line` directives in `source`, so that the
  // compile log can name files. Throws gl::ShaderError:
  //   compiling fragment shader edges/edges.frag failed:
  //   edges/edges.frag:12:5: error: `foo' undeclared
  static Shader compile(GLenum stage, std::string_view source,
                        std::span<const std::string> fileNames = {});

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  GLenum stage() const { return stage_; }

  // "vertex", "fragment", "compute", ...
  static std::string_view stageName(GLenum stage);

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteShader(n); }
  };
  Handle<Deleter> handle_;
  GLenum stage_ = 0;
};

// Rewrites the locations in a driver's compile log from source-string
// numbers to file names, in the compiler style "file:line:column: message":
//   Mesa        "1:42(5): error: x"      -> "common.glsl:42:5: error: x"
//   NVIDIA      "1(42) : error C0000: x" -> "common.glsl:42: error C0000: x"
//   AMD, Intel  "ERROR: 1:42: x"         -> "common.glsl:42: error: x"
// Lines in other forms, and numbers without a name, are kept as they are.
std::string mapShaderLog(std::string_view log, std::span<const std::string> fileNames);

}  // namespace voxflow::gl
