#pragma once
// The per-pixel rules the image operators share (Compositor,
// DifferenceCompositor, EdgeDetect, ImageMosaic, MotionEdges, MotionLegend):
// when a pixel is "covered" (shows something rather than the background),
// its brightness, and depth in a common range. Pure functions on CPU images:
// exact and testable, and GL-free, so they live in the core library where a
// plugin can use them too.
#include <glm/glm.hpp>

#include "voxflow/data/image.h"
#include "voxflow/image/premultiply.h"

namespace voxflow::image_rules {

// Rec. 709 luminance of a premultiplied pixel's colour: its brightness seen
// over black. Linear, so brightness(c) = luminance(straight colour) * alpha.
inline float brightness(const glm::vec4& premultiplied) {
  return 0.2126f * premultiplied.r + 0.7152f * premultiplied.g + 0.0722f * premultiplied.b;
}

// When a pixel shows something. The paper's rule is "differs from the
// background colour"; for renderings with a transparent background
// (alpha 0) the alpha test says the same more robustly.
struct CoverageRule {
  enum class Test { BackgroundColor, Alpha };
  Test test = Test::BackgroundColor;
  // Straight RGBA; compared with the pixel premultiplied, so the default
  // (0,0,0,0) is the ray caster's transparent background.
  glm::vec4 background{0.0f};
  // BackgroundColor: covered when some component differs by more than this.
  // Alpha: covered when alpha exceeds it.
  float tolerance = 0.01f;

  bool covered(const glm::vec4& p) const {
    if (test == Test::Alpha) return p.a > tolerance;
    const glm::vec4 d = glm::abs(p - premultiply(background));
    return glm::max(glm::max(d.r, d.g), glm::max(d.b, d.a)) > tolerance;
  }
};

// The depth range that spans both images' ranges, and an image's
// normalised depth re-expressed in it (1.0, "no hit", stays 1.0).
inline glm::vec2 unionRange(const Image& a, const Image& b) {
  return {glm::min(a.depthRange().x, b.depthRange().x), glm::max(a.depthRange().y, b.depthRange().y)};
}
inline float remapDepth(const Image& from, float depth, glm::vec2 to) {
  if (depth >= 1.0f || from.depthRange() == to) return depth;  // exact when nothing changes
  const float span = to.y - to.x;
  if (!(span > 0.0f)) return depth;
  return glm::clamp((from.worldDepth(depth) - to.x) / span, 0.0f, 1.0f);
}

// Colour and depth at (x, y), or the empty background outside the image
// (so images of different sizes compose: the result has the larger size).
struct Pixel {
  glm::vec4 color{0.0f};
  float depth = 1.0f;
};
inline Pixel pixelAt(const Image& img, int x, int y) {
  if (x < 0 || y < 0 || x >= img.width() || y >= img.height()) return {};
  return {img.color(x, y), img.depth(x, y)};
}

}  // namespace voxflow::image_rules
