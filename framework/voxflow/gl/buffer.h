#pragma once
// A buffer object with immutable storage (glNamedBufferStorage): vertex and
// index data, uniform blocks, shader storage.
#include <cstddef>
#include <span>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Buffer {
 public:
  Buffer() = default;  // owns nothing

  // `bytes` of storage, filled from `data` when it is not null. `flags`:
  // GL_DYNAMIC_STORAGE_BIT (the default) allows upload(); 0 makes it
  // read-only for the CPU after creation. Throws gl::Error when out of memory.
  static Buffer create(std::size_t bytes, const void* data = nullptr,
                       GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
  template <class T>
  static Buffer create(std::span<const T> data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT) {
    return create(data.size_bytes(), data.data(), flags);
  }

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  std::size_t size() const { return size_; }  // bytes

  // Writes `data` at byte `offset` (needs GL_DYNAMIC_STORAGE_BIT).
  void upload(std::size_t offset, std::span<const std::byte> data);
  // Reads `out.size()` bytes from byte `offset`.
  void download(std::size_t offset, std::span<std::byte> out) const;

  // glBindBuffer: GL_ARRAY_BUFFER, GL_DRAW_INDIRECT_BUFFER, ...
  void bind(GLenum target) const { glBindBuffer(target, id()); }
  // Binds to an indexed binding point: GL_UNIFORM_BUFFER or
  // GL_SHADER_STORAGE_BUFFER, `index` being the block's layout(binding = i).
  void bindBase(GLenum target, GLuint index) const { glBindBufferBase(target, index, id()); }

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteBuffers(1, &n); }
  };
  Handle<Deleter> handle_;
  std::size_t size_ = 0;
};

}  // namespace voxflow::gl
