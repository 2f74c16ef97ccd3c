// RenderTarget and FullscreenPass: a fullscreen shader pass read back into an
// Image gives the expected colour and depth at every pixel, with (0,0) the
// top-left; clear() writes "nothing hit"; the depth buffer does depth tests.
#include <gtest/gtest.h>

#include <memory>
#include <ostream>

#include "voxflow/data/image.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/shader_sources.h"

namespace glm {
// So that failures print "(1, 0, 0.0625, 1)" rather than bytes.
inline void PrintTo(const vec4& v, std::ostream* os) {
  *os << "(" << v.r << ", " << v.g << ", " << v.b << ", " << v.a << ")";
}
}  // namespace glm

namespace voxflow::gl {
namespace {

class GlRenderTarget : public ::testing::Test {
 protected:
  void SetUp() override { context_ = createHeadlessContext(); }
  std::unique_ptr<Context> context_;
};

// Top half red, bottom half green (in the GL's bottom-up texCoord), blue =
// texCoord.x, depth = texCoord.y: every pixel says where the GL drew it.
const char* kGradient = R"(
in vec2 texCoord;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
  color = texCoord.y > 0.5 ? vec4(1.0, 0.0, texCoord.x, 1.0) : vec4(0.0, 1.0, texCoord.x, 0.5);
  depth = texCoord.y;
}
)";

TEST_F(GlRenderTarget, FullscreenPassReadBackIsTopLeftFirst) {
  const auto sources = ShaderSources::fromStrings({{"gradient.frag", kGradient}});
  Program program = buildProgram(sources, kFullscreenVertexShader, "gradient.frag");
  const int w = 8, h = 4;  // not square, so a transposition would show
  RenderTarget target(w, h);
  target.bind();
  target.clear();
  FullscreenPass pass;
  pass.draw(program);
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));

  const Image image = target.readImage();
  ASSERT_EQ(image.size(), glm::ivec2(w, h));
  // Top-left: the GL's top row, so red; the leftmost column, so blue = 1/16.
  EXPECT_EQ(image.color(0, 0), glm::vec4(1.0f, 0.0f, 0.0625f, 1.0f));
  EXPECT_EQ(image.depth(0, 0), 0.875f);  // texCoord.y of the top row: (3 + 0.5) / 4
  // Bottom-right: green, blue = 15/16, alpha 0.5, depth of the bottom row.
  EXPECT_EQ(image.color(w - 1, h - 1), glm::vec4(0.0f, 1.0f, 0.9375f, 0.5f));
  EXPECT_EQ(image.depth(w - 1, h - 1), 0.125f);
  // Every pixel: the whole viewport is covered, once.
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float u = (x + 0.5f) / w;
      const float v = 1.0f - (y + 0.5f) / h;  // Image row y is GL row h-1-y
      const glm::vec4 expected = y < h / 2 ? glm::vec4(1, 0, u, 1) : glm::vec4(0, 1, u, 0.5f);
      EXPECT_EQ(image.color(x, y), expected) << x << "," << y;
      EXPECT_EQ(image.depth(x, y), v) << x << "," << y;
    }
  }
}

TEST_F(GlRenderTarget, ClearWritesColorAndNoHitDepth) {
  RenderTarget target(3, 2);
  target.clear(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
  const Image image = target.readImage();
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      EXPECT_EQ(image.color(x, y), glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
      EXPECT_EQ(image.depth(x, y), 1.0f);  // exactly 1: nothing hit
    }
  }
}

TEST_F(GlRenderTarget, DefinesReachTheShaderAndRgba8Quantizes) {
  const auto sources = ShaderSources::fromStrings({{"flat.frag", R"(
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
#ifdef HALF
  color = vec4(LEVEL, 0.5, 0.0, 1.0);
#else
  color = vec4(0.0);
#endif
  depth = 0.25;
}
)"}});
  Program program =
      buildProgram(sources, kFullscreenVertexShader, "flat.frag", {"HALF", "LEVEL=0.2"});
  RenderTarget target(2, 2, GL_RGBA8);
  target.bind();
  target.clear();
  FullscreenPass().draw(program);
  const Image image = target.readImage();
  // RGBA8 stores round(c * 255): 0.2 -> 51, 0.5 -> 128 (not 0.5 again).
  const glm::vec4 c = image.color(1, 0);
  EXPECT_NEAR(c.r, 51.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(c.g, 128.0f / 255.0f, 1e-6f);
  EXPECT_EQ(c.b, 0.0f);
  EXPECT_EQ(c.a, 1.0f);
  EXPECT_EQ(image.depth(1, 0), 0.25f);
}

TEST_F(GlRenderTarget, DepthBufferDoesTheDepthTest) {
  const auto sources = ShaderSources::fromStrings({{"solid.frag", R"(
uniform vec4 solid;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() { color = solid; depth = 0.5; }
)"}});
  Program program = buildProgram(sources, kFullscreenVertexShader, "solid.frag");
  RenderTarget target(4, 4);
  target.bind();
  target.clear();
  FullscreenPass pass;
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  program.setUniform("solid", glm::vec4(1, 0, 0, 1));
  pass.draw(program);  // depth 0.5 < 1 (cleared): drawn
  program.setUniform("solid", glm::vec4(0, 0, 1, 1));
  pass.draw(program);  // 0.5 < 0.5 fails: stays red
  EXPECT_EQ(target.readImage().color(2, 1), glm::vec4(1, 0, 0, 1));
  glDepthFunc(GL_LEQUAL);
  pass.draw(program);  // 0.5 <= 0.5: now blue
  EXPECT_EQ(target.readImage().color(2, 1), glm::vec4(0, 0, 1, 1));
  glDisable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
}

TEST_F(GlRenderTarget, BadSizesAreErrors) {
  EXPECT_THROW(RenderTarget(0, 4), Error);
  EXPECT_THROW(RenderTarget(4, 1 << 20), Error);
}

}  // namespace
}  // namespace voxflow::gl
