#include "voxflow/gl/render_target.h"

#include <algorithm>

namespace voxflow::gl {
namespace {

// Turns `rows` rows of `width` values over, in place.
template <class T>
void flipRows(std::vector<T>& v, int width, int rows) {
  for (int y = 0; y < rows / 2; ++y) {
    auto top = v.begin() + static_cast<std::ptrdiff_t>(y) * width;
    auto bottom = v.begin() + static_cast<std::ptrdiff_t>(rows - 1 - y) * width;
    std::swap_ranges(top, top + width, bottom);
  }
}

}  // namespace

RenderTarget::RenderTarget(int width, int height, GLenum colorFormat)
    : size_(width, height),
      color_(Texture::create2D(colorFormat, size_)),
      depth_(Texture::create2D(GL_R32F, size_)),
      depthBuffer_(Renderbuffer::create(GL_DEPTH_COMPONENT24, size_)),
      framebuffer_(Framebuffer::create()) {
  // Pixels are read back exactly as drawn, never filtered.
  color_.setFilter(GL_NEAREST, GL_NEAREST);
  depth_.setFilter(GL_NEAREST, GL_NEAREST);
  framebuffer_.attach(GL_COLOR_ATTACHMENT0, color_);
  framebuffer_.attach(GL_COLOR_ATTACHMENT1, depth_);
  framebuffer_.attach(GL_DEPTH_ATTACHMENT, depthBuffer_);
  framebuffer_.setDrawBuffers({GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1});
  framebuffer_.checkComplete();
}

void RenderTarget::bind() const {
  framebuffer_.bind();
  glViewport(0, 0, size_.x, size_.y);
}

void RenderTarget::clear(glm::vec4 color, float depth) const {
  const float depthValue[4] = {depth, 0.0f, 0.0f, 0.0f};
  const float far = 1.0f;
  glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, 0, &color[0]);
  glClearNamedFramebufferfv(framebuffer_.id(), GL_COLOR, 1, depthValue);
  glClearNamedFramebufferfv(framebuffer_.id(), GL_DEPTH, 0, &far);
}

Image RenderTarget::readImage() const {
  static_assert(sizeof(glm::vec4) == 4 * sizeof(float), "vec4 must be four packed floats");
  Image image(size_.x, size_.y);
  auto& colors = image.colors();
  auto& depths = image.depths();
  const std::size_t n = static_cast<std::size_t>(size_.x) * size_.y;
  colors.resize(n);
  depths.resize(n);
  color_.download(GL_RGBA, GL_FLOAT, std::as_writable_bytes(std::span(colors)));
  depth_.download(GL_RED, GL_FLOAT, std::as_writable_bytes(std::span(depths)));
  flipRows(colors, size_.x, size_.y);
  flipRows(depths, size_.x, size_.y);
  return image;
}

}  // namespace voxflow::gl
