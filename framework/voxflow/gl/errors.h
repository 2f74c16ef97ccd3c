#pragma once
// The exceptions of the GL layer. All derive from std::runtime_error, and
// their what() says what failed and, where there is one, what to do about it.
#include <stdexcept>
#include <string>
#include <string_view>

#include "voxflow/gl/gl.h"

namespace voxflow::gl {

// No usable OpenGL 4.5 context could be made (no driver, no EGL platform, too
// old a GL). Callers that can run without GL (CLI tools, tests) catch this
// one and report or skip, rather than any runtime_error.
class Unavailable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A shader failed to compile or a program to link, or a shader file or
// #include was not found. The message names the shader file and line in the
// form "volume/raycaster/raycaster.frag:42:5: error: ..." (column when the driver
// gives one), so that an editor or terminal can jump to it.
class ShaderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Any other GL failure: an incomplete framebuffer, a texture larger than the
// GL allows, GL_OUT_OF_MEMORY.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// "GL_INVALID_VALUE" etc.; the number in hex for codes it does not know.
std::string errorName(GLenum code);

// Throws gl::Error "<what> failed: GL_OUT_OF_MEMORY" when glGetError() reports
// an error (and drains the other queued ones). glGetError waits for the GL, so
// this is for the places where a failure is plausible and must not pass
// silently (allocation), not for every call.
void throwOnError(std::string_view what);
// Drops errors queued by earlier, unrelated calls (another library's, a
// window toolkit's), so the throwOnError that follows blames only its own
// operation. Call it right before the operation to be checked.
void discardPendingErrors();

}  // namespace voxflow::gl
