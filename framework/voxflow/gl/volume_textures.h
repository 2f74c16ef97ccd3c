#pragma once
// The GPU copies of volumes: each Volume is uploaded to a 3D texture once and
// the texture kept while the Volume lives, so the renderers that show one
// volume, and every frame of them, share one upload.
//
// Owned by whoever owns the GL context (EvaluationContext::volumeTextures
// points to it), used on that context's thread only, and destroyed before
// the context. Volumes are immutable, so a texture never goes stale; entries
// are keyed by the Volume's address and checked through a weak_ptr, and the
// entries of volumes that no longer exist are dropped on every get() (or by
// releaseExpired()).
//
// Texture formats, chosen so the texture holds the voxels exactly, filters
// linearly and needs no conversion on upload:
//   uint8    GL_R8          sampled value s = v / 255
//   uint16   GL_R16         s = v / 65535
//   int16    GL_R16_SNORM   s = v / 32767 (-32768 reads as -32767: off by 1/65535 of
//                           the type's range, and only there)
//   float32  GL_R32F        s = v
// ValueMapping turns s into the volume's normalised value, dataRange()
// mapped to [0,1], as Volume::normalizedAt gives it (a constant volume: 0):
//   float normalized = texture(volume, p).r * valueScale + valueOffset;
// All textures filter linearly and clamp to the edge; texture coordinates
// are the volume's model space ([0,1]^3, voxel centres at (i+0.5)/dims).
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>

#include "voxflow/data/volume.h"
#include "voxflow/gl/gl.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {

struct ValueMapping {
  float scale = 1.0f;
  float offset = 0.0f;
  float apply(float sampled) const { return sampled * scale + offset; }
};

class VolumeTextures {
 public:
  VolumeTextures() = default;
  VolumeTextures(const VolumeTextures&) = delete;
  VolumeTextures& operator=(const VolumeTextures&) = delete;
  VolumeTextures(VolumeTextures&&) = default;
  VolumeTextures& operator=(VolumeTextures&&) = default;

  // The texture of `volume`, uploaded on the first call. Throws
  // std::invalid_argument for a null volume and gl::Error when the volume is
  // larger than GL_MAX_3D_TEXTURE_SIZE on a side or does not fit in memory.
  // The reference stays valid until the volume dies and a later get() or
  // releaseExpired() drops it, or clear().
  const Texture& get(const std::shared_ptr<const Volume>& volume);

  // A texture computed from the volume's texture (the RayCaster's packed
  // value + gradient texture, say): made by `make` once per volume and
  // `kind`, then shared by everyone who asks for the same kind, and freed
  // with the volume's own texture. Seven ray casters over a seven-step
  // sequence therefore hold seven derived textures, not forty-nine.
  using Derive = std::function<Texture(const Texture& volumeTexture)>;
  const Texture& derived(const std::shared_ptr<const Volume>& volume, const std::string& kind, const Derive& make);
  // Derived textures made so far (for tests and statistics).
  std::size_t derivedCount() const { return derivations_; }

  // Maps the texture's sampled value to `volume`'s normalised value.
  static ValueMapping valueMapping(const Volume& volume);
  static GLenum internalFormat(VoxelType type);

  // Frees the textures of volumes that no longer exist; returns how many.
  std::size_t releaseExpired();
  void clear() { entries_.clear(); }

  // Uploads done so far (for tests and statistics).
  std::size_t uploadCount() const { return uploads_; }
  std::size_t size() const { return entries_.size(); }
  // GPU memory of the textures held, in bytes.
  std::size_t residentBytes() const;

 private:
  struct Entry {
    std::weak_ptr<const Volume> volume;
    Texture texture;
    std::size_t bytes = 0;
    std::map<std::string, Texture, std::less<>> derived;
  };
  std::unordered_map<const Volume*, Entry> entries_;
  std::size_t uploads_ = 0;
  std::size_t derivations_ = 0;
};

}  // namespace voxflow::gl
