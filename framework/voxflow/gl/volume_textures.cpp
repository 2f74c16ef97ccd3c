#include "voxflow/gl/volume_textures.h"

#include <algorithm>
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
    case VoxelType::UInt32: return GL_UNSIGNED_INT;
  }
  return GL_UNSIGNED_BYTE;
}

}  // namespace

double VolumeTextures::sampleDivisor(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return 255.0;
    case VoxelType::Int16: return 32767.0;
    case VoxelType::UInt16: return 65535.0;
    case VoxelType::Float32: return 1.0;
    case VoxelType::UInt32: return 4294967295.0;
  }
  return 1.0;
}

GLenum VolumeTextures::internalFormat(VoxelType type) {
  switch (type) {
    case VoxelType::UInt8: return GL_R8;
    case VoxelType::Int16: return GL_R16_SNORM;
    case VoxelType::UInt16: return GL_R16;
    case VoxelType::Float32: return GL_R32F;
    // Normalised by 2^32 - 1 on upload (GL's rule for unsigned integers into
    // a float format): what sampleDivisor undoes, as for the 16-bit types.
    case VoxelType::UInt32: return GL_R32F;
  }
  return GL_R8;
}

namespace {

// s -> (v - range.x) / width with v = s * k (see valueMapping).
ValueMapping mappingOf(glm::dvec2 range, VoxelType type) {
  // v = s * k, normalised n = (v - min) / (max - min) = s * k/(max-min) - min/(max-min).
  const double width = range.y - range.x;
  if (!(width > 0.0)) return {0.0f, 0.0f};  // constant volume: 0, as normalizedAt
  const double k = VolumeTextures::sampleDivisor(type);
  return {static_cast<float>(k / width), static_cast<float>(-range.x / width)};
}

}  // namespace

GLenum VolumeTextures::internalFormat(VoxelType type, int channels) {
  const bool rg = channels == 2;
  switch (type) {
    case VoxelType::UInt8: return rg ? GL_RG8 : GL_RGBA8;
    case VoxelType::Int16: return rg ? GL_RG16_SNORM : GL_RGBA16_SNORM;
    case VoxelType::UInt16: return rg ? GL_RG16 : GL_RGBA16;
    case VoxelType::Float32: return rg ? GL_RG32F : GL_RGBA32F;
    case VoxelType::UInt32: return rg ? GL_RG32F : GL_RGBA32F;
  }
  return rg ? GL_RG8 : GL_RGBA8;
}

ValueMapping VolumeTextures::valueMapping(const Volume& volume) {
  return mappingOf(volume.dataRange(), volume.voxelType());
}

ChannelMapping VolumeTextures::channelMapping(const Volume& volume) {
  ChannelMapping m;
  for (int c = 0; c < std::min(volume.channels(), kMaxTextureChannels); ++c) {
    const ValueMapping one = mappingOf(volume.channelRange(c), volume.voxelType());
    m.scale[c] = one.scale;
    m.offset[c] = one.offset;
  }
  return m;
}

std::size_t VolumeTextures::bytesPerTexel(GLenum internalFormat) {
  switch (internalFormat) {
    case GL_R8: return 1;
    case GL_R16: case GL_R16_SNORM: case GL_R16F: case GL_RG8: return 2;
    case GL_R32F: case GL_RGBA8: case GL_RG16: case GL_RG16_SNORM: return 4;
    case GL_RGBA16: case GL_RGBA16_SNORM: case GL_RGBA16F: case GL_RG32F: return 8;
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

namespace {

// Beyond the implementation's 3D texture size the upload would fail with
// a bare GL error: say which sizes disagree instead.
void checkTextureSize(const Volume& volume) {
  GLint maxSize = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &maxSize);
  const glm::ivec3 d = volume.dimensions();
  if (maxSize > 0 && (d.x > maxSize || d.y > maxSize || d.z > maxSize)) {
    throw std::runtime_error("the volume is " + std::to_string(d.x) + "x" + std::to_string(d.y) + "x" +
                             std::to_string(d.z) + " voxels, larger than this GL implementation's 3D texture limit of " +
                             std::to_string(maxSize) + " per side");
  }
}

}  // namespace

const Texture& VolumeTextures::get(const std::shared_ptr<const Volume>& volume) {
  if (!volume) throw std::invalid_argument("VolumeTextures::get: no volume");
  // One value per texel: a colour or multi-channel volume would be read
  // as a scalar volume three times as long. Refuse rather than draw that
  // (before the cache: a multi-channel entry is getChannels()' texture).
  if (volume->channels() != 1) {
    throw std::runtime_error("the volume has " + std::to_string(volume->channels()) +
                             " channels; this renderer draws one-channel volumes (use a multi-channel renderer such "
                             "as MultiChannelRayCaster for 2 to 4 channels, or pick one channel first)");
  }
  // Dropping the dead entries first also makes the address a safe key: a
  // live entry's address belongs to a live Volume, so to this one.
  releaseExpired();
  if (auto it = entries_.find(volume.get()); it != entries_.end()) return touch(it->second).texture;
  checkTextureSize(*volume);
  return upload(volume, internalFormat(volume->voxelType()), GL_RED);
}

const Texture& VolumeTextures::getChannels(const std::shared_ptr<const Volume>& volume) {
  if (!volume) throw std::invalid_argument("VolumeTextures::getChannels: no volume");
  const int channels = volume->channels();
  if (channels < 2 || channels > kMaxTextureChannels) {
    throw std::runtime_error("the volume has " + std::to_string(channels) + " channel" + (channels == 1 ? "" : "s") +
                             "; a multi-channel texture holds 2 to " + std::to_string(kMaxTextureChannels) +
                             (channels == 1 ? " (a one-channel volume takes the scalar path)"
                                            : " (pick at most 4 channels first)"));
  }
  releaseExpired();
  if (auto it = entries_.find(volume.get()); it != entries_.end()) return touch(it->second).texture;
  checkTextureSize(*volume);
  const GLenum format = channels == 2 ? GL_RG : channels == 3 ? GL_RGB : GL_RGBA;
  return upload(volume, internalFormat(volume->voxelType(), channels), format);
}

const Texture& VolumeTextures::upload(const std::shared_ptr<const Volume>& volume, GLenum internal, GLenum format) {
  const VoxelType type = volume->voxelType();
  const glm::ivec3 dims = volume->dimensions();
  const std::size_t bytes = volume->voxelCount() * bytesPerTexel(internal);
  makeRoom(bytes, volume.get());
  Texture texture = Texture::create3D(internal, dims);
  texture.upload(format, uploadType(type), volume->bytes());
  // A label map's values are categories: blending label 1 and 3 would
  // invent a 2 at their boundary, so it samples the nearest voxel.
  const GLenum filter = volume->isLabelMap() ? GL_NEAREST : GL_LINEAR;
  texture.setFilter(filter, filter);
  texture.setWrap(GL_CLAMP_TO_EDGE);
  ++uploads_;
  Entry& e = entries_[volume.get()];
  e.volume = volume;
  e.texture = std::move(texture);
  e.bytes = bytes;
  return touch(e).texture;
}

const Texture& VolumeTextures::derived(const std::shared_ptr<const Volume>& volume, const std::string& kind,
                                       const Derive& make) {
  // The volume's own texture (a multi-channel one's is getChannels()'); also drops dead entries.
  const Texture& source = volume && volume->channels() > 1 ? getChannels(volume) : get(volume);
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
