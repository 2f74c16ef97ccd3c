#pragma once
// Where a renderer draws: a framebuffer with the two outputs of an Image,
// colour and linear normalised depth, plus a depth buffer for the depth test.
//
//   attachment       format            fragment shader output
//   colour           RGBA16F (default) layout(location = 0) out vec4 color;
//   depth (Image's)  R32F              layout(location = 1) out float depth;
//   depth test       DEPTH_COMPONENT24 gl_FragCoord.z / gl_FragDepth
//
// The R32F output follows Image's convention (data/image.h): 0 at the
// nearest point of the scene, 1 at the farthest, exactly 1 where nothing was
// hit, which is what clear() writes. RGBA16F keeps colour values outside
// [0,1] and more than 8 bits of opacity while compositing; RGBA8 and
// RGBA32F may be asked for. Blending, when enabled with glEnable, applies to
// both outputs; glEnablei(GL_BLEND, 0) blends the colour only.
#include <glm/glm.hpp>

#include "voxflow/data/image.h"
#include "voxflow/gl/framebuffer.h"
#include "voxflow/gl/gl.h"
#include "voxflow/gl/renderbuffer.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {

class RenderTarget {
 public:
  // Throws gl::Error when the size is not positive or too large, or the
  // framebuffer is incomplete.
  RenderTarget(int width, int height, GLenum colorFormat = GL_RGBA16F);

  int width() const { return size_.x; }
  int height() const { return size_.y; }
  glm::ivec2 size() const { return size_; }

  // Makes draws go here, to the whole target (sets the viewport).
  void bind() const;
  // Sets every pixel to `color` and depth `depth` (1: nothing hit), and the
  // depth-test buffer to 1 (far). Needs no bind; like glClear it obeys the
  // scissor test and the colour and depth write masks.
  void clear(glm::vec4 color = glm::vec4(0.0f), float depth = 1.0f) const;

  // Colour and depth as an Image: rows turned over so that (0,0) is the
  // top-left pixel (the GL's row 0 is the bottom). The Image's depthRange()
  // is the default (0,1); the renderer sets the real one.
  Image readImage() const;

  const Framebuffer& framebuffer() const { return framebuffer_; }
  const Texture& colorTexture() const { return color_; }
  const Texture& depthTexture() const { return depth_; }  // the R32F one

 private:
  glm::ivec2 size_;
  Texture color_;
  Texture depth_;
  Renderbuffer depthBuffer_;
  Framebuffer framebuffer_;
};

}  // namespace voxflow::gl
