#include "voxflow/gl/renderbuffer.h"

#include <string>

#include "voxflow/gl/errors.h"

namespace voxflow::gl {

Renderbuffer Renderbuffer::create(GLenum internalFormat, glm::ivec2 size) {
  Renderbuffer r;
  GLuint name = 0;
  glCreateRenderbuffers(1, &name);
  r.handle_.reset(name);
  r.internalFormat_ = internalFormat;
  r.size_ = size;
  discardPendingErrors();
  glNamedRenderbufferStorage(name, internalFormat, size.x, size.y);
  throwOnError("allocating a " + std::to_string(size.x) + "x" + std::to_string(size.y) +
               " renderbuffer");
  return r;
}

}  // namespace voxflow::gl
