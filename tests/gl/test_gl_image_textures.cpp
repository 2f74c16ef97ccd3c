// ImageTextures: an Image uploaded and drawn back through a fullscreen pass
// (by texCoord and by gl_FragCoord) comes back as it was, pixel for pixel:
// the rows are turned over once on the way in and once on the way out.
#include <gtest/gtest.h>

#include <memory>

#include "voxflow/data/image.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/image_textures.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/shader_sources.h"

namespace voxflow::gl {
namespace {

const char* kCopyByTexCoord = R"(
in vec2 texCoord;
uniform sampler2D colorImage;
uniform sampler2D depthImage;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
  color = texture(colorImage, texCoord);
  depth = texture(depthImage, texCoord).r;
}
)";

const char* kCopyByFragCoord = R"(
uniform sampler2D colorImage;
uniform sampler2D depthImage;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
  color = texelFetch(colorImage, ivec2(gl_FragCoord.xy), 0);
  depth = texelFetch(depthImage, ivec2(gl_FragCoord.xy), 0).r;
}
)";

// Every pixel different, the top rows unlike the bottom ones, not square.
Image pattern(int w, int h) {
  Image image(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      image.color(x, y) = glm::vec4(x / 8.0f, y / 4.0f, y == 0 ? 1.0f : 0.0f, 0.5f + 0.125f * (x % 4));
      image.depth(x, y) = y == h - 1 ? 1.0f : 0.1f * static_cast<float>(x + y);
    }
  return image;
}

class GlImageTextures : public ::testing::TestWithParam<const char*> {
 protected:
  void SetUp() override { context_ = createHeadlessContext(); }
  std::unique_ptr<Context> context_;
};

TEST_P(GlImageTextures, AnImageDrawnBackIsTheSameImage) {
  const auto sources = ShaderSources::fromStrings({{"copy.frag", GetParam()}});
  Program program = buildProgram(sources, kFullscreenVertexShader, "copy.frag");
  const int w = 7, h = 3;
  const Image in = pattern(w, h);
  ImageTextures textures(in);
  EXPECT_EQ(textures.size(), glm::ivec2(w, h));
  RenderTarget target(w, h, GL_RGBA32F);
  target.bind();
  target.clear();
  textures.bind(0, 1);
  program.use();
  program.setSampler("colorImage", 0);
  program.setSampler("depthImage", 1);
  FullscreenPass().draw(program);
  const Image out = target.readImage();
  ASSERT_EQ(out.size(), in.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      EXPECT_EQ(out.color(x, y), in.color(x, y)) << x << "," << y;
      EXPECT_EQ(out.depth(x, y), in.depth(x, y)) << x << "," << y;
    }
}

INSTANTIATE_TEST_SUITE_P(BothLookups, GlImageTextures, ::testing::Values(kCopyByTexCoord, kCopyByFragCoord));

TEST(GlImageTexturesReuse, ASecondImageOfTheSameSizeReusesTheTextures) {
  auto context = createHeadlessContext();
  ImageTextures textures(pattern(4, 2));
  const GLuint color = textures.color().id();
  textures.upload(Image(4, 2, glm::vec4(1.0f)));
  EXPECT_EQ(textures.color().id(), color);
  textures.upload(Image(5, 2));
  EXPECT_EQ(textures.size(), glm::ivec2(5, 2));
}

}  // namespace
}  // namespace voxflow::gl
