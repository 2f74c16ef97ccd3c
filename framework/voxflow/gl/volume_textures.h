#pragma once
// The GPU copies of volumes: each Volume is uploaded to a 3D texture once and
// the texture kept while the Volume lives and fits the memory budget, so the
// renderers that show one volume, and every frame of them, share one upload.
// Next to each texture live what the renderers derive from it once per
// volume: derived textures (the RayCaster's packed one) and the volume's
// BrickRanges (empty-space skipping).
//
// Owned by whoever owns the GL context (EvaluationContext::volumeTextures
// points to it), used on that context's thread only, and destroyed before
// the context. Volumes are immutable, so a texture never goes stale; entries
// are keyed by the Volume's address and checked through a weak_ptr, and the
// entries of volumes that no longer exist are dropped on every get() (or by
// releaseExpired()).
//
// Memory budget: the textures held (a volume's own and its derived ones)
// stay under budget() bytes. Uploading a volume that does not fit evicts the
// least recently used volumes' entries first, so a 4D series larger than the
// budget still plays: its steps upload one at a time as they are shown. The
// volume being fetched is never evicted for itself, so a single volume
// larger than the budget still renders (alone). The default budget is
// defaultBudget(): half of the memory the GL implementation reports
// (GL_NVX_gpu_memory_info or GL_ATI_meminfo) or, where it reports none
// (Mesa's llvmpipe), 2 GiB; VOXFLOW_TEXTURE_BUDGET_MB overrides it for the
// CLI, the editor and Python.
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
// All textures filter linearly (label maps: nearest) and clamp to the edge; texture coordinates
// are the volume's model space ([0,1]^3, voxel centres at (i+0.5)/dims).
//
// Multi-channel volumes (Volume::channels() 2..4) have an entry point of
// their own, getChannels(), so that a renderer of scalars can never read a
// colour volume's interleaved values as one long scalar volume: get()
// refuses them. Their texture keeps all channels of a voxel in one texel,
// in the same kinds of format as above: 2 channels GL_RG8 / GL_RG16 /
// GL_RG16_SNORM / GL_RG32F, 3 and 4 channels the GL_RGBA ones (a
// 3-channel volume's alpha reads 1 and carries nothing; RGB formats are
// padded to four components by the GL implementations anyway). The texels
// hold the voxels exactly, as the single-channel ones do: each channel is
// normalised by its own range (Volume::channelRange, not the union
// dataRange) in the shader through channelMapping(), rather than at upload,
// where 8-bit channels would have to be requantised:
//   vec4 normalized = texture(volume, p) * channelScale + channelOffset;
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <unordered_map>

#include "voxflow/data/brick_ranges.h"
#include "voxflow/data/volume.h"
#include "voxflow/gl/gl.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {

struct ValueMapping {
  float scale = 1.0f;
  float offset = 0.0f;
  float apply(float sampled) const { return sampled * scale + offset; }
};

// ValueMapping per channel of a multi-channel texture (component c: channel
// c; unused components map to 0).
struct ChannelMapping {
  glm::vec4 scale{0.0f};
  glm::vec4 offset{0.0f};
  glm::vec4 apply(glm::vec4 sampled) const { return sampled * scale + offset; }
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
  // releaseExpired() drops it, until a later call for another volume evicts
  // it (the budget), or clear(): use it before asking for another volume.
  const Texture& get(const std::shared_ptr<const Volume>& volume);

  // The texture of a volume of 2 to 4 channels (see the header comment),
  // uploaded on the first call, cached, budgeted and valid as get()'s.
  // Throws std::runtime_error for a volume of 1 or more than 4 channels
  // (naming its count), and what get() throws otherwise.
  const Texture& getChannels(const std::shared_ptr<const Volume>& volume);
  static constexpr int kMaxTextureChannels = 4;

  // The volume's brick value ranges, computed on the first call and kept
  // with its texture (uploads the texture if needed).
  const BrickRanges& brickRanges(const std::shared_ptr<const Volume>& volume);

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
  // The factor from a sampled texel of `type` to the stored value: the
  // integer types are normalised on upload (uint8 v/255, int16 v/32767,
  // uint16 v/65535, uint32 v/(2^32 - 1)); float32 is as stored (1).
  static double sampleDivisor(VoxelType type);
  static GLenum internalFormat(VoxelType type);
  // Maps getChannels()' sampled components to each channel's normalised
  // value: channelRange(c) to [0,1] (a constant channel: 0).
  static ChannelMapping channelMapping(const Volume& volume);
  // getChannels()' format for `channels` (2..4) of `type`.
  static GLenum internalFormat(VoxelType type, int channels);

  // Frees the textures of volumes that no longer exist; returns how many.
  std::size_t releaseExpired();
  void clear() { entries_.clear(); }

  // The memory budget in bytes (see the header comment). Setting a smaller
  // one evicts at the next upload, not at once.
  void setBudget(std::size_t bytes) { budget_ = bytes; }
  std::size_t budget() const { return budget_; }
  // Half of what the current GL context reports, else 2 GiB; needs a current context.
  static std::size_t defaultBudget();
  // The budget to use: VOXFLOW_TEXTURE_BUDGET_MB if set (a positive integer),
  // else defaultBudget(). Throws std::invalid_argument for a malformed value.
  static std::size_t configuredBudget();
  // Entries evicted to stay under the budget so far (for tests and statistics).
  std::size_t evictionCount() const { return evictions_; }
  // Whether `volume` has an entry (its texture is resident).
  bool holds(const Volume& volume) const { return entries_.contains(&volume); }

  // Uploads done so far (for tests and statistics).
  std::size_t uploadCount() const { return uploads_; }
  std::size_t size() const { return entries_.size(); }
  // GPU memory of the textures held (volumes' and derived), in bytes.
  std::size_t residentBytes() const;

  static std::size_t bytesPerTexel(GLenum internalFormat);

 private:
  struct Entry {
    std::weak_ptr<const Volume> volume;
    Texture texture;
    std::size_t bytes = 0;  // of texture and every derived one
    std::uint64_t lastUse = 0;
    std::map<std::string, Texture, std::less<>> derived;
    std::unique_ptr<BrickRanges> brickRanges;
  };
  // Makes and keeps the entry of `volume`: a texture of `internalFormat`
  // filled from its voxels given as `format` (GL_RED, GL_RG, ...).
  const Texture& upload(const std::shared_ptr<const Volume>& volume, GLenum internalFormat, GLenum format);
  // Evicts least recently used entries other than `keep` until `incoming`
  // more bytes fit the budget (or nothing else is left).
  void makeRoom(std::size_t incoming, const Volume* keep);
  Entry& touch(Entry& e) {
    e.lastUse = ++useClock_;
    return e;
  }

  std::unordered_map<const Volume*, Entry> entries_;
  std::size_t uploads_ = 0;
  std::size_t derivations_ = 0;
  std::size_t evictions_ = 0;
  std::size_t budget_ = std::size_t{2} << 30;
  std::uint64_t useClock_ = 0;
};

}  // namespace voxflow::gl
