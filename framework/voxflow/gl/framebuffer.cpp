#include "voxflow/gl/framebuffer.h"

#include <string>
#include <vector>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/renderbuffer.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {
namespace {

std::string statusName(GLenum s) {
  switch (s) {
    case GL_FRAMEBUFFER_UNDEFINED: return "GL_FRAMEBUFFER_UNDEFINED";
    case GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT: return "GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT:
      return "GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT";
    case GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER";
    case GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER: return "GL_FRAMEBUFFER_INCOMPLETE_READ_BUFFER";
    case GL_FRAMEBUFFER_UNSUPPORTED: return "GL_FRAMEBUFFER_UNSUPPORTED";
    case GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE: return "GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE";
    case GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS:
      return "GL_FRAMEBUFFER_INCOMPLETE_LAYER_TARGETS";
    case 0: return "an error (" + errorName(glGetError()) + ")";
  }
  return "status " + std::to_string(s);
}

}  // namespace

Framebuffer Framebuffer::create() {
  Framebuffer f;
  GLuint name = 0;
  glCreateFramebuffers(1, &name);
  f.handle_.reset(name);
  return f;
}

void Framebuffer::attach(GLenum attachment, const Texture& texture, int level) {
  glNamedFramebufferTexture(id(), attachment, texture.id(), level);
}

void Framebuffer::attach(GLenum attachment, const Renderbuffer& renderbuffer) {
  glNamedFramebufferRenderbuffer(id(), attachment, GL_RENDERBUFFER, renderbuffer.id());
}

void Framebuffer::setDrawBuffers(std::initializer_list<GLenum> buffers) {
  const std::vector<GLenum> list(buffers);
  glNamedFramebufferDrawBuffers(id(), static_cast<GLsizei>(list.size()), list.data());
}

void Framebuffer::checkComplete() const {
  const GLenum status = glCheckNamedFramebufferStatus(id(), GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("framebuffer incomplete: " + statusName(status));
}

}  // namespace voxflow::gl
