#include "voxflow/gl/texture.h"

#include <algorithm>
#include <climits>
#include <string>

#include "voxflow/gl/errors.h"

namespace voxflow::gl {
namespace {

std::string sizeText(glm::ivec3 s, bool is3D) {
  std::string t = std::to_string(s.x) + "x" + std::to_string(s.y);
  if (is3D) t += "x" + std::to_string(s.z);
  return t;
}

// Bytes per component of a pixel transfer type.
std::size_t typeSize(GLenum type) {
  switch (type) {
    case GL_UNSIGNED_BYTE:
    case GL_BYTE: return 1;
    case GL_UNSIGNED_SHORT:
    case GL_SHORT:
    case GL_HALF_FLOAT: return 2;
    case GL_UNSIGNED_INT:
    case GL_INT:
    case GL_FLOAT: return 4;
  }
  return 0;
}

// Pixel transfers here are tightly packed from or to client memory: no row
// alignment and no pixel buffer object bound (which would redirect them).
void tightUnpack() {
  glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glPixelStorei(GL_UNPACK_IMAGE_HEIGHT, 0);
}

void tightPack() {
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_PACK_ROW_LENGTH, 0);
  glPixelStorei(GL_PACK_IMAGE_HEIGHT, 0);
}

}  // namespace

int Texture::componentCount(GLenum format) {
  switch (format) {
    case GL_RED:
    case GL_GREEN:
    case GL_BLUE:
    case GL_RED_INTEGER:
    case GL_DEPTH_COMPONENT:
    case GL_STENCIL_INDEX: return 1;
    case GL_RG:
    case GL_RG_INTEGER: return 2;
    case GL_RGB:
    case GL_BGR:
    case GL_RGB_INTEGER: return 3;
    case GL_RGBA:
    case GL_BGRA:
    case GL_RGBA_INTEGER: return 4;
  }
  return 0;
}

Texture Texture::create2D(GLenum internalFormat, glm::ivec2 size, int levels) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limit);
  if (size.x <= 0 || size.y <= 0 || size.x > limit || size.y > limit)
    throw Error("cannot make a " + sizeText({size, 1}, false) +
                " texture: each side must be between 1 and GL_MAX_TEXTURE_SIZE (" +
                std::to_string(limit) + ")");
  Texture t;
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &name);
  t.handle_.reset(name);
  t.target_ = GL_TEXTURE_2D;
  t.internalFormat_ = internalFormat;
  t.size_ = {size, 1};
  discardPendingErrors();
  glTextureStorage2D(name, levels, internalFormat, size.x, size.y);
  throwOnError("allocating a " + sizeText(t.size_, false) + " texture");
  t.setFilter(levels > 1 ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}

Texture Texture::create3D(GLenum internalFormat, glm::ivec3 size) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limit);
  if (glm::any(glm::lessThanEqual(size, glm::ivec3(0))) ||
      glm::any(glm::greaterThan(size, glm::ivec3(limit))))
    throw Error("cannot make a " + sizeText(size, true) +
                " 3D texture: each side must be between 1 and GL_MAX_3D_TEXTURE_SIZE (" +
                std::to_string(limit) + ")");
  Texture t;
  GLuint name = 0;
  glCreateTextures(GL_TEXTURE_3D, 1, &name);
  t.handle_.reset(name);
  t.target_ = GL_TEXTURE_3D;
  t.internalFormat_ = internalFormat;
  t.size_ = size;
  discardPendingErrors();
  glTextureStorage3D(name, 1, internalFormat, size.x, size.y, size.z);
  throwOnError("allocating a " + sizeText(size, true) + " 3D texture");
  t.setFilter(GL_LINEAR, GL_LINEAR);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}

void Texture::upload(GLenum format, GLenum type, std::span<const std::byte> data) {
  const std::size_t need = texelCount() * componentCount(format) * typeSize(type);
  if (need == 0 || data.size() < need)
    throw Error("texture upload: " + std::to_string(data.size()) + " bytes given, " +
                std::to_string(need) + " needed for " + sizeText(size_, target_ == GL_TEXTURE_3D));
  tightUnpack();
  if (target_ == GL_TEXTURE_3D)
    glTextureSubImage3D(id(), 0, 0, 0, 0, size_.x, size_.y, size_.z, format, type, data.data());
  else
    glTextureSubImage2D(id(), 0, 0, 0, size_.x, size_.y, format, type, data.data());
}

void Texture::download(GLenum format, GLenum type, std::span<std::byte> out) const {
  const std::size_t need = texelCount() * componentCount(format) * typeSize(type);
  if (need == 0 || out.size() < need)
    throw Error("texture download: room for " + std::to_string(out.size()) + " bytes, " +
                std::to_string(need) + " needed");
  tightPack();
  // bufSize is a GLsizei; a larger buffer is only ever the one asked for.
  const auto bufSize = static_cast<GLsizei>(std::min<std::size_t>(out.size(), INT_MAX));
  glGetTextureImage(id(), 0, format, type, bufSize, out.data());
}

void Texture::setFilter(GLenum min, GLenum mag) {
  glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, static_cast<GLint>(min));
  glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, static_cast<GLint>(mag));
}

void Texture::setWrap(GLenum wrap) {
  glTextureParameteri(id(), GL_TEXTURE_WRAP_S, static_cast<GLint>(wrap));
  glTextureParameteri(id(), GL_TEXTURE_WRAP_T, static_cast<GLint>(wrap));
  glTextureParameteri(id(), GL_TEXTURE_WRAP_R, static_cast<GLint>(wrap));
}

void Texture::generateMipmaps() { glGenerateTextureMipmap(id()); }

}  // namespace voxflow::gl
