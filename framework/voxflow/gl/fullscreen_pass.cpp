#include "voxflow/gl/fullscreen_pass.h"

#include "voxflow/data/image.h"
#include "voxflow/gl/gl.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"

namespace voxflow::gl {

std::string_view fullscreenVertexSource() {
  return R"GLSL(// voxflow/fullscreen.vert: one triangle over the viewport (see fullscreen_pass.h).
out vec2 texCoord;  // [0,1]^2 over the viewport, (0,0) bottom-left

void main() {
  // Vertices 0, 1, 2 -> (0,0), (2,0), (0,2): the triangle's right angle is
  // the viewport's bottom-left corner and it covers the viewport.
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  texCoord = p;
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)GLSL";
}

FullscreenPass::FullscreenPass() : empty_(VertexArray::create()) {}

void FullscreenPass::draw() const {
  empty_.bind();
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void FullscreenPass::draw(const Program& program) const {
  program.use();
  draw();
}

Image FullscreenPass::drawImage(RenderTarget& target, const Program& program, glm::vec2 depthRange) const {
  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  target.clear(glm::vec4(0.0f), 1.0f);
  target.bind();
  draw(program);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  Image image = target.readImage();
  image.setDepthRange(depthRange);
  return image;
}

}  // namespace voxflow::gl
