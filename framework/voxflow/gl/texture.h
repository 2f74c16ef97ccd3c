#pragma once
// A 2D or 3D texture with immutable storage (glTextureStorage*), so its
// size and format are fixed when it is made and it is always complete.
//
// Texture data goes in and out through the whole of mip level 0, tightly
// packed (no row alignment), in the GL's row order: the first row is y = 0,
// which for a rendered image is the bottom row (RenderTarget::readImage turns
// it into Image's top-down order).
#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Texture {
 public:
  Texture() = default;  // owns nothing

  // Throws gl::Error when the size is not positive or exceeds the GL's limit
  // (GL_MAX_TEXTURE_SIZE / GL_MAX_3D_TEXTURE_SIZE), or the GL is out of
  // memory. New textures filter linearly and clamp to the edge.
  static Texture create2D(GLenum internalFormat, glm::ivec2 size, int levels = 1);
  static Texture create3D(GLenum internalFormat, glm::ivec3 size);

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  GLenum target() const { return target_; }  // GL_TEXTURE_2D or GL_TEXTURE_3D
  GLenum internalFormat() const { return internalFormat_; }
  glm::ivec3 size() const { return size_; }  // z is 1 for 2D
  std::size_t texelCount() const {
    return static_cast<std::size_t>(size_.x) * size_.y * size_.z;
  }

  // Replaces level 0 with `data`, texelCount() texels of `format` (GL_RED,
  // GL_RGBA, ...) and `type` (GL_UNSIGNED_BYTE, GL_FLOAT, ...). Throws
  // gl::Error when `data` is smaller than that.
  void upload(GLenum format, GLenum type, std::span<const std::byte> data);
  template <class T>
  void upload(GLenum format, GLenum type, std::span<const T> data) {
    upload(format, type, std::as_bytes(data));
  }

  // Reads level 0 into `out`, which must hold it all (gl::Error otherwise).
  void download(GLenum format, GLenum type, std::span<std::byte> out) const;
  // Reads level 0 as T values, componentCount(format) per texel; T must
  // match `type` (float for GL_FLOAT, std::uint8_t for GL_UNSIGNED_BYTE, ...).
  template <class T>
  std::vector<T> download(GLenum format, GLenum type) const {
    std::vector<T> out(texelCount() * componentCount(format));
    download(format, type, std::as_writable_bytes(std::span<T>(out)));
    return out;
  }

  // GL_NEAREST / GL_LINEAR (and the mipmap variants for `min`).
  void setFilter(GLenum min, GLenum mag);
  // GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER, GL_REPEAT, ... on every axis.
  void setWrap(GLenum wrap);
  void generateMipmaps();

  // Binds to texture unit `unit`, the value of the sampler uniform that
  // reads it (Program::setSampler).
  void bind(GLuint unit) const { glBindTextureUnit(unit, id()); }

  // Components per texel of a pixel transfer format: GL_RED 1 ... GL_RGBA 4.
  static int componentCount(GLenum format);

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteTextures(1, &n); }
  };
  Handle<Deleter> handle_;
  GLenum target_ = 0;
  GLenum internalFormat_ = 0;
  glm::ivec3 size_{0};
};

}  // namespace voxflow::gl
