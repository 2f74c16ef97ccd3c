#include "voxflow/gl/volume_textures.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <limits>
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

std::size_t VolumeTextures::bytesPerTexel(GLenum internalFormat) {
  switch (internalFormat) {
    case GL_R8: return 1;
    case GL_R16: case GL_R16_SNORM: case GL_R16F: return 2;
    case GL_R32F: case GL_RGBA8: return 4;
    case GL_RGBA16: case GL_RGBA16F: return 8;
    case GL_RGBA32F: return 16;
    default: return 4;
  }
}

std::size_t VolumeTextures::defaultBudget() {
  constexpr std::size_t kFallback = std::size_t{2} << 30;
  GLint extensions = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &extensions);
  for (GLint i = 0; i < extensions; ++i) {
    const auto* name = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i)));
    if (name == nullptr) continue;
    GLint kb[4] = {0, 0, 0, 0};
    if (!std::strcmp(name, "GL_NVX_gpu_memory_info")) {
      glGetIntegerv(0x9048 /* GPU_MEMORY_INFO_TOTAL_AVAILABLE_MEMORY_NVX */, kb);
    } else if (!std::strcmp(name, "GL_ATI_meminfo")) {
      glGetIntegerv(0x87FC /* TEXTURE_FREE_MEMORY_ATI */, kb);
    } else {
      continue;
    }
    glGetError();  // a driver that lists the extension but refuses the query
    if (kb[0] > 0) return static_cast<std::size_t>(kb[0]) * 1024 / 2;
  }
  return kFallback;
}

std::size_t VolumeTextures::configuredBudget() {
  const char* text = std::getenv("VOXFLOW_TEXTURE_BUDGET_MB");
  if (text == nullptr || *text == '\0') return defaultBudget();
  char* end = nullptr;
  errno = 0;
  const unsigned long long mb = std::strtoull(text, &end, 10);
  if (*end != '\0' || errno != 0 || mb == 0 || text[0] == '-' ||
      mb > std::numeric_limits<std::size_t>::max() / (std::size_t{1} << 20))
    throw std::invalid_argument(std::string("VOXFLOW_TEXTURE_BUDGET_MB is \"") + text +
                                "\": it must be a positive number of megabytes, e.g. 512");
  return static_cast<std::size_t>(mb) << 20;
}

void VolumeTextures::makeRoom(std::size_t incoming, const Volume* keep) {
  while (residentBytes() + incoming > budget_) {
    auto victim = entries_.end();
    for (auto it = entries_.begin(); it != entries_.end(); ++it)
      if (it->first != keep && (victim == entries_.end() || it->second.lastUse < victim->second.lastUse)) victim = it;
    if (victim == entries_.end()) return;  // only `keep` is left: it renders alone
    entries_.erase(victim);
    ++evictions_;
  }
}

const BrickRanges& VolumeTextures::brickRanges(const std::shared_ptr<const Volume>& volume) {
  get(volume);
  Entry& e = entries_.at(volume.get());
  if (!e.brickRanges) e.brickRanges = std::make_unique<BrickRanges>(*volume);
  return *e.brickRanges;
}

const Texture& VolumeTextures::get(const std::shared_ptr<const Volume>& volume) {
  if (!volume) throw std::invalid_argument("VolumeTextures::get: no volume");
  // Dropping the dead entries first also makes the address a safe key: a
  // live entry's address belongs to a live Volume, so to this one.
  releaseExpired();
  if (auto it = entries_.find(volume.get()); it != entries_.end()) return touch(it->second).texture;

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
  // One value per texel: a colour or multi-channel volume would be read
  // as a scalar volume three times as long. Refuse rather than draw that.
  if (volume->channels() != 1) {
    throw std::runtime_error("the volume has " + std::to_string(volume->channels()) +
                             " channels; this renderer draws one-channel volumes (use a multi-channel renderer, or "
                             "pick one channel first)");
  }
  const VoxelType type = volume->voxelType();
  makeRoom(volume->bytes().size(), volume.get());
  Texture texture = Texture::create3D(internalFormat(type), volume->dimensions());
  texture.upload(GL_RED, uploadType(type), volume->bytes());
  // A label map's values are categories: blending label 1 and 3 would
  // invent a 2 at their boundary, so it samples the nearest voxel.
  const GLenum filter = volume->isLabelMap() ? GL_NEAREST : GL_LINEAR;
  texture.setFilter(filter, filter);
  texture.setWrap(GL_CLAMP_TO_EDGE);
  ++uploads_;
  Entry& e = entries_[volume.get()];
  e.volume = volume;
  e.texture = std::move(texture);
  e.bytes = volume->bytes().size();
  return touch(e).texture;
}

const Texture& VolumeTextures::derived(const std::shared_ptr<const Volume>& volume, const std::string& kind,
                                       const Derive& make) {
  const Texture& source = get(volume);  // also drops dead entries
  Entry& e = entries_.at(volume.get());
  if (auto it = e.derived.find(kind); it != e.derived.end()) return it->second;
  Texture texture = make(source);
  ++derivations_;
  const std::size_t bytes = texture.texelCount() * bytesPerTexel(texture.internalFormat());
  // Made before making room: `source` is this entry's texture, which stays.
  makeRoom(bytes, volume.get());
  e.bytes += bytes;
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
