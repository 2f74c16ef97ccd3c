#pragma once
// A vertex array object: where a draw's vertex attributes come from. The
// core profile draws nothing without one bound, even when the vertex shader
// reads no attributes (FullscreenPass binds an empty one for that reason).
#include <cstddef>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Buffer;

class VertexArray {
 public:
  VertexArray() = default;  // owns nothing
  static VertexArray create();

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }

  // Vertex buffer binding point `binding` reads `buffer` from byte `offset`,
  // `stride` bytes per vertex. The buffer must outlive its use here.
  void setVertexBuffer(GLuint binding, const Buffer& buffer, std::size_t offset, GLsizei stride);
  // Attribute `location` (the shader's layout(location = i) in) is
  // `components` values of `type` at `relativeOffset` in a vertex of
  // `binding`. Float attributes only (glVertexArrayAttribFormat); `normalized`
  // maps integer types to [0,1] or [-1,1].
  void setAttribute(GLuint location, GLuint binding, GLint components, GLenum type,
                    std::size_t relativeOffset, bool normalized = false);
  // Indices for glDrawElements.
  void setIndexBuffer(const Buffer& buffer);

  void bind() const { glBindVertexArray(id()); }

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteVertexArrays(1, &n); }
  };
  Handle<Deleter> handle_;
};

}  // namespace voxflow::gl
