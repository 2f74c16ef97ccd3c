#include "voxflow/gl/context.h"

#include <algorithm>

#include "voxflow/gl/gl.h"

namespace voxflow::gl {
namespace {

std::string glString(GLenum name) {
  const GLubyte* s = glGetString(name);
  return s ? reinterpret_cast<const char*>(s) : "";
}

int glInt(GLenum name) {
  GLint v = 0;
  glGetIntegerv(name, &v);
  return v;
}

}  // namespace

std::string Context::description() const {
  return info_.renderer + ", OpenGL " + info_.version;
}

void Context::queryInfo() {
  info_.vendor = glString(GL_VENDOR);
  info_.renderer = glString(GL_RENDERER);
  info_.version = glString(GL_VERSION);
  info_.glslVersion = glString(GL_SHADING_LANGUAGE_VERSION);
  info_.maxTextureSize = glInt(GL_MAX_TEXTURE_SIZE);
  info_.max3DTextureSize = glInt(GL_MAX_3D_TEXTURE_SIZE);
  info_.maxRenderbufferSize = glInt(GL_MAX_RENDERBUFFER_SIZE);
  GLint viewport[2] = {0, 0};
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, viewport);
  info_.maxViewportSide = std::min(viewport[0], viewport[1]);
}

int ContextInfo::maxImageSide() const {
  return std::min({maxTextureSize, maxRenderbufferSize, maxViewportSide});
}

}  // namespace voxflow::gl
