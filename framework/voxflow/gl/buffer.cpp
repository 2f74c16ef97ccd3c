#include "voxflow/gl/buffer.h"

#include <string>

#include "voxflow/gl/errors.h"

namespace voxflow::gl {

Buffer Buffer::create(std::size_t bytes, const void* data, GLbitfield flags) {
  if (bytes == 0) throw Error("cannot make an empty buffer");
  Buffer b;
  GLuint name = 0;
  glCreateBuffers(1, &name);
  b.handle_.reset(name);
  b.size_ = bytes;
  discardPendingErrors();
  glNamedBufferStorage(name, static_cast<GLsizeiptr>(bytes), data, flags);
  throwOnError("allocating a buffer of " + std::to_string(bytes) + " bytes");
  return b;
}

void Buffer::upload(std::size_t offset, std::span<const std::byte> data) {
  if (offset + data.size() > size_)
    throw Error("buffer upload of " + std::to_string(data.size()) + " bytes at " +
                std::to_string(offset) + " overruns the " + std::to_string(size_) + "-byte buffer");
  glNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(data.size()),
                       data.data());
}

void Buffer::download(std::size_t offset, std::span<std::byte> out) const {
  if (offset + out.size() > size_)
    throw Error("buffer download of " + std::to_string(out.size()) + " bytes at " +
                std::to_string(offset) + " overruns the " + std::to_string(size_) + "-byte buffer");
  glGetNamedBufferSubData(id(), static_cast<GLintptr>(offset), static_cast<GLsizeiptr>(out.size()),
                          out.data());
}

}  // namespace voxflow::gl
