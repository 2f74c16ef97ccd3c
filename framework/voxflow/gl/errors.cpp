#include "voxflow/gl/errors.h"

#include <cstdio>

namespace voxflow::gl {

std::string errorName(GLenum code) {
  switch (code) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    case GL_STACK_UNDERFLOW: return "GL_STACK_UNDERFLOW";
    case GL_STACK_OVERFLOW: return "GL_STACK_OVERFLOW";
    case GL_CONTEXT_LOST: return "GL_CONTEXT_LOST";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "GL error 0x%04X", code);
  return buf;
}

void discardPendingErrors() {
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
}

void throwOnError(std::string_view what) {
  const GLenum first = glGetError();
  if (first == GL_NO_ERROR) return;
  // Several errors may be queued; clear them so the next check starts clean.
  for (int i = 0; i < 16 && glGetError() != GL_NO_ERROR; ++i) {
  }
  throw Error(std::string(what) + " failed: " + errorName(first));
}

}  // namespace voxflow::gl
