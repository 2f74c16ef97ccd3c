#include "voxflow/gl/image_textures.h"

#include <algorithm>
#include <vector>

namespace voxflow::gl {
namespace {

// The rows of `values` (width per row) in reverse order.
template <typename T>
std::vector<T> rowsTurnedOver(const std::vector<T>& values, int width, int height) {
  std::vector<T> out(values.size());
  for (int y = 0; y < height; ++y) {
    const auto from = values.begin() + static_cast<std::ptrdiff_t>(y) * width;
    std::copy(from, from + width, out.begin() + static_cast<std::ptrdiff_t>(height - 1 - y) * width);
  }
  return out;
}

Texture nearestTexture(GLenum format, glm::ivec2 size) {
  Texture t = Texture::create2D(format, size);
  t.setFilter(GL_NEAREST, GL_NEAREST);
  t.setWrap(GL_CLAMP_TO_EDGE);
  return t;
}

}  // namespace

void ImageTextures::upload(const Image& image) {
  const glm::ivec2 size = image.size();
  if (!color_ || size != size_) {
    color_ = nearestTexture(GL_RGBA32F, size);
    depth_ = nearestTexture(GL_R32F, size);
    size_ = size;
  }
  const auto colors = rowsTurnedOver(image.colors(), size.x, size.y);
  const auto depths = rowsTurnedOver(image.depths(), size.x, size.y);
  color_.upload(GL_RGBA, GL_FLOAT, std::span<const glm::vec4>(colors));
  depth_.upload(GL_RED, GL_FLOAT, std::span<const float>(depths));
}

void ImageTextures::bind(GLuint colorUnit, GLuint depthUnit) const {
  color_.bind(colorUnit);
  depth_.bind(depthUnit);
}

}  // namespace voxflow::gl
