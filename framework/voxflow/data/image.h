#pragma once
// A rendered image: RGBA colour plus depth, the data of image ports.
//
// Images live in CPU memory. Renderers draw on the GPU and read the result
// back; the image operators (edges, compositing, cross-hair, mosaic) work on
// the pixels directly, where they are exact and easy to test. On llvmpipe the
// read-back is a memcpy; see docs/architecture.md for the trade-off.
//
// Colour is premultiplied by alpha (what front-to-back compositing yields,
// and what makes "over" a single multiply-add); writePng un-premultiplies.
//
// Depth is linear and normalised: 0 at depthRange().x (the nearest point of
// the rendered scene), 1 at depthRange().y, both distances from the eye in
// world units (mm). Exactly 1.0 means "nothing was hit" (background).
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

class Image {
 public:
  Image() = default;
  Image(int width, int height, glm::vec4 clearColor = glm::vec4(0.0f), float clearDepth = 1.0f);

  int width() const { return width_; }
  int height() const { return height_; }
  glm::ivec2 size() const { return {width_, height_}; }
  bool empty() const { return width_ == 0 || height_ == 0; }

  // Pixel (0,0) is the top-left corner, rows go down (as in the PNG).
  glm::vec4& color(int x, int y) { return color_[index(x, y)]; }
  const glm::vec4& color(int x, int y) const { return color_[index(x, y)]; }
  float& depth(int x, int y) { return depth_[index(x, y)]; }
  float depth(int x, int y) const { return depth_[index(x, y)]; }
  std::vector<glm::vec4>& colors() { return color_; }
  const std::vector<glm::vec4>& colors() const { return color_; }
  std::vector<float>& depths() { return depth_; }
  const std::vector<float>& depths() const { return depth_; }

  glm::vec2 depthRange() const { return depthRange_; }
  void setDepthRange(glm::vec2 nearFar) { depthRange_ = nearFar; }
  // World distance from the eye of a normalised depth value.
  float worldDepth(float normalized) const {
    return depthRange_.x + normalized * (depthRange_.y - depthRange_.x);
  }

  // Colour as 8-bit straight (un-premultiplied) RGBA, rows top to bottom,
  // for PNG files and textures.
  std::vector<unsigned char> rgba8() const;

 private:
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * width_ + x; }
  int width_ = 0;
  int height_ = 0;
  std::vector<glm::vec4> color_;
  std::vector<float> depth_;
  glm::vec2 depthRange_{0.0f, 1.0f};
};

// Writes the colour of `image` as an 8-bit RGBA PNG. Atomic: writes a
// temporary file next to `path` and renames it, so `path` is either the old
// file or the complete new one. Throws std::runtime_error saying what failed.
void writePng(const Image& image, const std::filesystem::path& path);
// Reads an 8-bit RGB/RGBA PNG (premultiplying; depth is set to 1). Throws
// std::runtime_error.
Image readPng(const std::filesystem::path& path);

}  // namespace voxflow
