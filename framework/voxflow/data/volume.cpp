#include "voxflow/data/volume.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <glm/gtc/matrix_transform.hpp>

#include "voxflow/data/volume_checks.h"
#include "voxflow/io/model_to_world.h"

namespace voxflow {
namespace {

std::string dimsText(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

template <typename T>
T load(const std::byte* p) {
  // memcpy, not a cast: the bytes carry no alignment or type guarantee.
  T v;
  std::memcpy(&v, p, sizeof(T));
  return v;
}

template <typename T>
glm::dvec2 rangeOf(std::span<const std::byte> bytes);

// The range of every `channels`-th value from `first` (one channel: all of
// them, in place; several: a strided copy into a dense buffer, then the
// vectorised loop of rangeOf).
template <typename T>
glm::dvec2 channelRangeOf(std::span<const std::byte> bytes, int channels, int first) {
  if (channels == 1) return rangeOf<T>(bytes);
  const std::size_t n = bytes.size() / sizeof(T) / static_cast<std::size_t>(channels);
  std::vector<std::byte> dense(n * sizeof(T));
  for (std::size_t i = 0; i < n; ++i)
    std::memcpy(dense.data() + i * sizeof(T), bytes.data() + (i * channels + first) * sizeof(T), sizeof(T));
  return rangeOf<T>(dense);
}

template <typename T>
glm::dvec2 rangeOf(std::span<const std::byte> bytes) {
  const std::size_t n = bytes.size() / sizeof(T);
  if (n == 0) return {0.0, 0.0};
  // Copying into a typed buffer chunk-wise keeps the min/max loop free of
  // aliasing doubts so the compiler vectorises it: the range of a 256^3
  // phantom step costs milliseconds, not a noticeable part of a second.
  T lo = std::numeric_limits<T>::max();
  T hi = std::numeric_limits<T>::lowest();
  constexpr std::size_t kChunk = 4096;
  T buf[kChunk];
  for (std::size_t i = 0; i < n; i += kChunk) {
    const std::size_t m = std::min(kChunk, n - i);
    std::memcpy(buf, bytes.data() + i * sizeof(T), m * sizeof(T));
    if constexpr (std::is_floating_point_v<T>) {
      for (std::size_t j = 0; j < m; ++j) {
        if (!std::isfinite(buf[j])) continue;  // NaN/inf would poison the range
        lo = std::min(lo, buf[j]);
        hi = std::max(hi, buf[j]);
      }
    } else if (m == kChunk) {
      // A constant trip count: GCC's -O2 cost model vectorises only this form.
      for (std::size_t j = 0; j < kChunk; ++j) {
        lo = buf[j] < lo ? buf[j] : lo;
        hi = buf[j] > hi ? buf[j] : hi;
      }
    } else {
      for (std::size_t j = 0; j < m; ++j) {
        lo = buf[j] < lo ? buf[j] : lo;
        hi = buf[j] > hi ? buf[j] : hi;
      }
    }
  }
  if (lo > hi) return {0.0, 0.0};  // only non-finite floats
  return {static_cast<double>(lo), static_cast<double>(hi)};
}

}  // namespace

Volume::Volume(glm::ivec3 dims, VoxelType type, std::vector<std::byte> voxels, glm::vec3 spacing)
    : Volume(dims, type, 1, std::move(voxels), spacing) {}

Volume::Volume(glm::ivec3 dims, VoxelType type, int channels, std::vector<std::byte> voxels, glm::vec3 spacing)
    : dims_(dims), type_(type), voxels_(std::move(voxels)), spacing_(spacing), channels_(channels) {
  if (channels < 1 || channels > kMaxChannels) {
    throw std::invalid_argument("Volume: " + std::to_string(channels) + " channels; a volume has 1 to " +
                                std::to_string(kMaxChannels));
  }
  if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0) {
    throw std::invalid_argument("Volume: dimensions " + dimsText(dims) + " must be positive");
  }
  if (!(spacing.x > 0.0f && spacing.y > 0.0f && spacing.z > 0.0f) ||
      !std::isfinite(spacing.x) || !std::isfinite(spacing.y) || !std::isfinite(spacing.z)) {
    throw std::invalid_argument("Volume: spacing must be positive and finite");
  }
  // The physical size must be finite and within what a camera can frame
  // (camera_property.cpp bounds coordinates at 1e9 mm): a spacing of 3e38
  // is finite, but its extent is not, and everything drawn from it is blank.
  if (const glm::vec3 extent = glm::vec3(dims) * spacing; !(glm::all(glm::lessThanEqual(extent, glm::vec3(1e9f))))) {
    std::ostringstream what;
    what << "Volume: " << dimsText(dims) << " voxels of spacing " << spacing.x << " x " << spacing.y << " x "
         << spacing.z << " mm make a volume too large to show (at most 1e9 mm per side)";
    throw std::invalid_argument(what.str());
  }
  std::size_t expected = 0;
  if (__builtin_mul_overflow(voxelCount(), voxelSize(type) * static_cast<std::size_t>(channels), &expected) ||
      static_cast<std::uint64_t>(dims.x) * static_cast<std::uint64_t>(dims.y) >
          std::numeric_limits<std::uint64_t>::max() / static_cast<std::uint64_t>(dims.z)) {
    throw std::invalid_argument("Volume: " + dimsText(dims) + " " + std::string(voxelTypeName(type)) +
                                " is more than 2^64 bytes");
  }
  if (voxels_.size() != expected) {
    throw std::invalid_argument("Volume: " + dimsText(dims) + " " + std::string(voxelTypeName(type)) +
                                (channels > 1 ? " x " + std::to_string(channels) + " channels" : std::string()) +
                                " needs " + std::to_string(expected) + " bytes, got " +
                                std::to_string(voxels_.size()));
  }
  // Each channel's range, and the volume's as their union (one pass over
  // the voxels either way).
  for (int c = 0; c < channels_; ++c) {
    switch (type_) {
      case VoxelType::UInt8: channelRanges_.push_back(channelRangeOf<std::uint8_t>(voxels_, channels_, c)); break;
      case VoxelType::Int16: channelRanges_.push_back(channelRangeOf<std::int16_t>(voxels_, channels_, c)); break;
      case VoxelType::UInt16: channelRanges_.push_back(channelRangeOf<std::uint16_t>(voxels_, channels_, c)); break;
      case VoxelType::Float32: channelRanges_.push_back(channelRangeOf<float>(voxels_, channels_, c)); break;
      case VoxelType::UInt32: channelRanges_.push_back(channelRangeOf<std::uint32_t>(voxels_, channels_, c)); break;
    }
  }
  range_ = channelRanges_.front();
  for (const glm::dvec2& r : channelRanges_) range_ = {std::min(range_.x, r.x), std::max(range_.y, r.y)};
  dataRange_ = range_;
  modelToWorld_ = defaultModelToWorld(dims_, spacing_);
}

void Volume::setModelToWorld(const glm::mat4& m) {
  if (auto why = whyNotPlacement(m)) throw std::invalid_argument("Volume: " + *why);
  modelToWorld_ = m;
}

void Volume::setDataRange(glm::dvec2 range) {
  if (auto why = whyNotDataRange(range)) throw std::invalid_argument("Volume: " + *why);
  dataRange_ = range;
}

std::size_t Volume::voxelCount() const {
  return static_cast<std::size_t>(dims_.x) * static_cast<std::size_t>(dims_.y) *
         static_cast<std::size_t>(dims_.z);
}

double Volume::valueAt(int x, int y, int z, int channel) const {
  if (x < 0 || y < 0 || z < 0 || x >= dims_.x || y >= dims_.y || z >= dims_.z || channel < 0 ||
      channel >= channels_) {
    throw std::out_of_range("Volume::valueAt(" + std::to_string(x) + "," + std::to_string(y) + "," +
                            std::to_string(z) + ", channel " + std::to_string(channel) + ") outside " +
                            dimsText(dims_) + " x " + std::to_string(channels_));
  }
  const std::size_t i =
      ((static_cast<std::size_t>(z) * dims_.y + static_cast<std::size_t>(y)) * dims_.x + x) * channels_ + channel;
  const std::byte* p = voxels_.data() + i * voxelSize(type_);
  switch (type_) {
    case VoxelType::UInt8: return load<std::uint8_t>(p);
    case VoxelType::Int16: return load<std::int16_t>(p);
    case VoxelType::UInt16: return load<std::uint16_t>(p);
    case VoxelType::Float32: return load<float>(p);
    case VoxelType::UInt32: return load<std::uint32_t>(p);
  }
  return 0.0;
}

void Volume::setLabels(std::shared_ptr<const LabelTable> table) {
  if (table) {
    if (type_ == VoxelType::Float32) throw std::invalid_argument("Volume: a label map holds integers, not float32");
    for (const Label& l : table->labels()) {
      if (l.value > largestWholeValue(type_)) {
        throw std::invalid_argument("Volume: label " + std::to_string(l.value) + " ('" + l.name + "') does not fit " +
                                    std::string(voxelTypeName(type_)));
      }
      if (l.layer >= channels_) {
        throw std::invalid_argument("Volume: label " + std::to_string(l.value) + " ('" + l.name + "') is in layer " +
                                    std::to_string(l.layer) + ", but the label map has " + std::to_string(channels_) +
                                    (channels_ == 1 ? " layer" : " layers") + " (one per channel)");
      }
    }
  }
  labels_ = std::move(table);
}

std::vector<std::uint32_t> Volume::distinctValues(int channel) const {
  if (type_ == VoxelType::Float32) throw std::invalid_argument("Volume::distinctValues: float32 values are not labels");
  if (channel < 0 || channel >= channels_)
    throw std::invalid_argument("Volume::distinctValues: no channel " + std::to_string(channel));
  const std::size_t n = voxels_.size() / voxelSize(type_);
  const std::byte* p = voxels_.data();
  if (type_ == VoxelType::UInt32) {
    // Too wide for a table of every value: the values of each run, sorted
    // once (label maps are runs of one label).
    std::vector<std::uint32_t> out;
    std::uint32_t last = 0;
    for (std::size_t i = static_cast<std::size_t>(channel); i < n; i += static_cast<std::size_t>(channels_)) {
      const std::uint32_t v = load<std::uint32_t>(p + 4 * i);
      if (out.empty() || v != last) out.push_back(v);
      last = v;
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
  std::vector<bool> seen(65536, false);
  for (std::size_t i = static_cast<std::size_t>(channel); i < n; i += static_cast<std::size_t>(channels_)) {
    switch (type_) {
      case VoxelType::UInt8: seen[load<std::uint8_t>(p + i)] = true; break;
      case VoxelType::UInt16: seen[load<std::uint16_t>(p + 2 * i)] = true; break;
      case VoxelType::Int16: {
        const std::int16_t v = load<std::int16_t>(p + 2 * i);
        if (v >= 0) seen[static_cast<std::size_t>(v)] = true;  // negative values name no label
        break;
      }
      case VoxelType::Float32:
      case VoxelType::UInt32: break;
    }
  }
  std::vector<std::uint32_t> out;
  for (std::uint32_t v = 0; v < seen.size(); ++v)
    if (seen[v]) out.push_back(v);
  return out;
}

float Volume::normalizedAt(int x, int y, int z) const {
  const double width = dataRange_.y - dataRange_.x;
  if (width <= 0.0) return 0.0f;  // a constant volume maps to the bottom of the TF
  return static_cast<float>(std::clamp((valueAt(x, y, z) - dataRange_.x) / width, 0.0, 1.0));
}

}  // namespace voxflow
