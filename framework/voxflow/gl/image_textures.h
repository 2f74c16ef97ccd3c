#pragma once
// An Image on the GPU, for a renderer that reads another renderer's picture
// (a compositor in GLSL, a post-process, a plugin's image filter on the GPU).
//
// Image rows run top to bottom (row 0 is the top, data/image.h); the GL's
// rows run bottom to top. upload() turns the rows over, so that a shader
// drawing through FullscreenPass reads the pixel it is drawing at with
//   texture(color, texCoord)   // or texelFetch(color, ivec2(gl_FragCoord.xy), 0)
// and RenderTarget::readImage gives the Image back as it was: no shader
// needs a `1.0 - texCoord.y`, and a plugin author never flips rows by hand.
//
//   texture   format   holds
//   color     RGBA32F  the Image's premultiplied colour, exactly
//   depth     R32F     its linear normalised depth (1: nothing hit), exactly
// Both sample the nearest texel and clamp to the edge. The depth range
// (Image::depthRange) stays on the CPU: pass it as a uniform where needed.
#include "voxflow/data/image.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {

class ImageTextures {
 public:
  ImageTextures() = default;
  // Uploads `image` (needs a current context); a later upload of an image of
  // the same size reuses the textures.
  explicit ImageTextures(const Image& image) { upload(image); }
  void upload(const Image& image);

  const Texture& color() const { return color_; }
  const Texture& depth() const { return depth_; }
  glm::ivec2 size() const { return size_; }
  explicit operator bool() const { return static_cast<bool>(color_); }

  // Binds colour to `colorUnit` and depth to `depthUnit`.
  void bind(GLuint colorUnit, GLuint depthUnit) const;

 private:
  glm::ivec2 size_{0};
  Texture color_;
  Texture depth_;
};

}  // namespace voxflow::gl
