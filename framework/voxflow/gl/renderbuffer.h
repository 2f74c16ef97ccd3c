#pragma once
// Renderbuffer storage: an attachment that is drawn into but never sampled,
// such as the depth buffer that does the depth test of a render target.
#include <glm/glm.hpp>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Renderbuffer {
 public:
  Renderbuffer() = default;  // owns nothing
  // `internalFormat`: GL_DEPTH_COMPONENT24, GL_DEPTH24_STENCIL8, ... Throws
  // gl::Error when the GL cannot allocate it.
  static Renderbuffer create(GLenum internalFormat, glm::ivec2 size);

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  GLenum internalFormat() const { return internalFormat_; }
  glm::ivec2 size() const { return size_; }

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteRenderbuffers(1, &n); }
  };
  Handle<Deleter> handle_;
  GLenum internalFormat_ = 0;
  glm::ivec2 size_{0};
};

}  // namespace voxflow::gl
