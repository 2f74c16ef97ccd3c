#pragma once
// Drawing one triangle that covers the whole viewport: the way image
// operators and ray casters run a fragment shader once per pixel.
//
// The vertex shader (kFullscreenVertexShader, in every ShaderSources) makes
// the three corners from gl_VertexID, so no vertex data exists; the core
// profile still draws only with a vertex array bound, hence the empty one
// here. One triangle rather than two avoids the diagonal seam, where pixels
// would be shaded twice.
//
// Its output, `out vec2 texCoord`, runs over [0,1]^2 across the viewport
// with (0,0) at the bottom-left, the GL's convention; RenderTarget::readImage
// turns the rows over, so texCoord.y = 1 ends up in the top row of the Image.
#include <string_view>

#include <glm/glm.hpp>

#include "voxflow/gl/vertex_array.h"

namespace voxflow {
class Image;
}

namespace voxflow::gl {

class Program;
class RenderTarget;

inline constexpr std::string_view kFullscreenVertexShader = "voxflow/fullscreen.vert";
// The text of that file.
std::string_view fullscreenVertexSource();

class FullscreenPass {
 public:
  FullscreenPass();  // needs a current context

  // Draws the triangle with the program in use, into the bound framebuffer.
  void draw() const;
  // Uses `program` (vertex stage: kFullscreenVertexShader) and draws.
  void draw(const Program& program) const;
  // A ray caster's whole frame: `target` cleared to transparent and far
  // depth, drawn into once with blending, depth test, scissor and culling
  // off, read back as an Image whose depth runs over `depthRange`.
  Image drawImage(RenderTarget& target, const Program& program, glm::vec2 depthRange) const;

 private:
  VertexArray empty_;
};

}  // namespace voxflow::gl
