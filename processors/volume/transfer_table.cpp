#include "volume/transfer_table.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace voxflow::transfer_table {
namespace {

glm::vec4 entry(const TransferFunction& tf, int i) {
  return glm::clamp(tf.evaluate(static_cast<float>(i) / (kTransferTableSize - 1)), 0.0f, 1.0f);
}

std::uint8_t byte(float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

std::vector<std::uint8_t> compositingTexels(const TransferFunction& tf, float samplingRate) {
  std::vector<std::uint8_t> texels(static_cast<std::size_t>(kTransferTableSize) * 4);
  for (int i = 0; i < kTransferTableSize; ++i) {
    const glm::vec4 c = entry(tf, i);
    const float alpha = c.a >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - c.a, 1.0f / samplingRate);
    texels[4 * i + 0] = byte(c.r);
    texels[4 * i + 1] = byte(c.g);
    texels[4 * i + 2] = byte(c.b);
    texels[4 * i + 3] = byte(std::sqrt(alpha));
  }
  return texels;
}

std::vector<float> exactTexels(const TransferFunction& tf) {
  std::vector<float> texels(static_cast<std::size_t>(kTransferTableSize) * 4);
  for (int i = 0; i < kTransferTableSize; ++i) {
    const glm::vec4 c = entry(tf, i);
    for (int k = 0; k < 4; ++k) texels[4 * i + k] = c[k];
  }
  return texels;
}

}  // namespace voxflow::transfer_table
