#include "voxflow/gl/vertex_array.h"

#include "voxflow/gl/buffer.h"

namespace voxflow::gl {

VertexArray VertexArray::create() {
  VertexArray v;
  GLuint name = 0;
  glCreateVertexArrays(1, &name);
  v.handle_.reset(name);
  return v;
}

void VertexArray::setVertexBuffer(GLuint binding, const Buffer& buffer, std::size_t offset,
                                  GLsizei stride) {
  glVertexArrayVertexBuffer(id(), binding, buffer.id(), static_cast<GLintptr>(offset), stride);
}

void VertexArray::setAttribute(GLuint location, GLuint binding, GLint components, GLenum type,
                               std::size_t relativeOffset, bool normalized) {
  glEnableVertexArrayAttrib(id(), location);
  glVertexArrayAttribFormat(id(), location, components, type, normalized ? GL_TRUE : GL_FALSE,
                            static_cast<GLuint>(relativeOffset));
  glVertexArrayAttribBinding(id(), location, binding);
}

void VertexArray::setIndexBuffer(const Buffer& buffer) {
  glVertexArrayElementBuffer(id(), buffer.id());
}

}  // namespace voxflow::gl
