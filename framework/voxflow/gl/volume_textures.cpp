#include "voxflow/gl/volume_textures.h"

#include <stdexcept>
#include <string>

namespace voxflow::gl {
namespace {

// The pixel transfer type that matches the voxels' bytes.
GLenum uploadType(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return GL_UNSIGNED_BYTE;
    case VoxelType::Int16: return GL_SHORT;
    case VoxelType::UInt16: return GL_UNSIGNED_SHORT;
    case VoxelType::Float32: return GL_FLOAT;
  }
  return GL_UNSIGNED_BYTE;
}

// The divisor k of s = v / k for each format (see the header).
double sampleDivisor(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return 255.0;
    case VoxelType::Int16: return 32767.0;
    case VoxelType::UInt16: return 65535.0;
    case VoxelType::Float32: return 1.0;
  }
  return 1.0;
}

}  // namespace

GLenum VolumeTextures::internalFormat(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return GL_R8;
    case VoxelType::Int16: return GL_R16_SNORM;
    case VoxelType::UInt16: return GL_R16;
    case VoxelType::Float32: return GL_R32F;
  }
  return GL_R8;
}

ValueMapping VolumeTextures::valueMapping(const Volume& volume) {
  // v = s * k, normalised n = (v - min) / (max - min) = s * k/(max-min) - min/(max-min).
  const glm::dvec2 range = volume.dataRange();
  const double width = range.y - range.x;
  if (!(width > 0.0)) return {0.0f, 0.0f};  // constant volume: 0, as normalizedAt
  const double k = sampleDivisor(volume.voxelType());
  return {static_cast<float>(k / width), static_cast<float>(-range.x / width)};
}

const Texture& VolumeTextures::get(const std::shared_ptr<const Volume>& volume) {
  if (!volume) throw std::invalid_argument("VolumeTextures::get: no volume");
  // Dropping the dead entries first also makes the address a safe key: a
  // live entry's address belongs to a live Volume, so to this one.
  releaseExpired();
  if (auto it = entries_.find(volume.get()); it != entries_.end()) return it->second.texture;

  // Beyond the implementation's 3D texture size the upload would fail with
  // a bare GL error: say which sizes disagree instead.
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  const glm::ivec3 d = volume->dimensions();
  if (maxSize > 0 && (d.x > maxSize || d.y > maxSize || d.z > maxSize)) {
    throw std::runtime_error("the volume is " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                             std::to_string(d.z) + " voxels, larger than this GL implementation's 3D texture limit of " +
                             std::to_string(maxSize) + " per side");
  }
  const VoxelType type = volume->voxelType();
  Texture texture = Texture::create3D(internalFormat(type), volume->dimensions());
  texture.upload(GL_RED, uploadType(type), volume->bytes());
  texture.setFilter(GL_LINEAR, GL_LINEAR);
  texture.setWrap(GL_CLAMP_TO_EDGE);
  ++uploads_;
  Entry& e = entries_[volume.get()];
  e.volume = volume;
  e.texture = std::move(texture);
  e.bytes = volume->bytes().size();
  return e.texture;
}

const Texture& VolumeTextures::derived(const std::shared_ptr<const Volume>& volume, const std::string& kind,
                                       const Derive& make) {
  const Texture& source = get(volume);  // also drops dead entries
  Entry& e = entries_.at(volume.get());
  if (auto it = e.derived.find(kind); it != e.derived.end()) return it->second;
  Texture texture = make(source);
  ++derivations_;
  return e.derived.emplace(kind, std::move(texture)).first->second;
}

std::size_t VolumeTextures::releaseExpired() {
  return std::erase_if(entries_, [](const auto& kv) { return kv.second.volume.expired(); });
}

std::size_t VolumeTextures::residentBytes() const {
  std::size_t total = 0;
  for (const auto& [key, e] : entries_) total += e.bytes;
  return total;
}

}  // namespace voxflow::gl
