// Textures, buffers and framebuffers: data goes in and comes back unchanged,
// limits and misuse are reported, and the wrappers own their GL names.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <numeric>
#include <vector>

#include "voxflow/gl/buffer.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/framebuffer.h"
#include "voxflow/gl/renderbuffer.h"
#include "voxflow/gl/texture.h"
#include "voxflow/gl/vertex_array.h"

namespace voxflow::gl {
namespace {

using ::testing::HasSubstr;

class GlTexture : public ::testing::Test {
 protected:
  void SetUp() override { context_ = createHeadlessContext(); }
  std::unique_ptr<Context> context_;
};

TEST_F(GlTexture, Rgba8RoundTripWithAnOddWidth) {
  // 3 texels of 4 bytes is 12 bytes a row, but a 3-wide R8 row (below) is not
  // a multiple of 4: both must come back unchanged.
  Texture t = Texture::create2D(GL_RGBA8, {3, 2});
  EXPECT_EQ(t.target(), static_cast<GLenum>(GL_TEXTURE_2D));
  EXPECT_EQ(t.size(), glm::ivec3(3, 2, 1));
  std::vector<std::uint8_t> in(3 * 2 * 4);
  std::iota(in.begin(), in.end(), std::uint8_t{10});
  t.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(in));
  EXPECT_EQ(t.download<std::uint8_t>(GL_RGBA, GL_UNSIGNED_BYTE), in);

  Texture r = Texture::create2D(GL_R8, {3, 3});
  const std::vector<std::uint8_t> small = {1, 2, 3, 4, 5, 6, 7, 8, 9};
  r.upload(GL_RED, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(small));
  EXPECT_EQ(r.download<std::uint8_t>(GL_RED, GL_UNSIGNED_BYTE), small);
}

TEST_F(GlTexture, Float2DRoundTripIsExact) {
  Texture t = Texture::create2D(GL_R32F, {5, 3});
  std::vector<float> in(15);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = -3.5f + 0.37f * static_cast<float>(i);
  t.upload(GL_RED, GL_FLOAT, std::span<const float>(in));
  EXPECT_EQ(t.download<float>(GL_RED, GL_FLOAT), in);
}

TEST_F(GlTexture, Volume3DRoundTripOfSixteenBitValues) {
  const glm::ivec3 dims(5, 3, 2);
  Texture t = Texture::create3D(GL_R16, dims);
  EXPECT_EQ(t.target(), static_cast<GLenum>(GL_TEXTURE_3D));
  EXPECT_EQ(t.texelCount(), 30u);
  std::vector<std::uint16_t> in(30);
  for (std::size_t i = 0; i < in.size(); ++i) in[i] = static_cast<std::uint16_t>(i * 2000 + 7);
  t.upload(GL_RED, GL_UNSIGNED_SHORT, std::span<const std::uint16_t>(in));
  EXPECT_EQ(t.download<std::uint16_t>(GL_RED, GL_UNSIGNED_SHORT), in);

  GLint w = 0, h = 0, d = 0, format = 0, filter = 0, wrap = 0;
  glGetTextureLevelParameteriv(t.id(), 0, GL_TEXTURE_WIDTH, &w);
  glGetTextureLevelParameteriv(t.id(), 0, GL_TEXTURE_HEIGHT, &h);
  glGetTextureLevelParameteriv(t.id(), 0, GL_TEXTURE_DEPTH, &d);
  glGetTextureLevelParameteriv(t.id(), 0, GL_TEXTURE_INTERNAL_FORMAT, &format);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_MAG_FILTER, &filter);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_WRAP_R, &wrap);
  EXPECT_EQ(glm::ivec3(w, h, d), dims);
  EXPECT_EQ(format, GL_R16);
  EXPECT_EQ(filter, GL_LINEAR);
  EXPECT_EQ(wrap, GL_CLAMP_TO_EDGE);
}

TEST_F(GlTexture, TooLargeOrEmptyTexturesAndShortDataAreErrors) {
  GLint limit = 0;
  glGetIntegerv(GL_MAX_3D_TEXTURE_SIZE, &limit);
  try {
    Texture::create3D(GL_R8, {limit + 1, 2, 2});
    FAIL() << "no gl::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("GL_MAX_3D_TEXTURE_SIZE (" + std::to_string(limit) + ")"));
    EXPECT_THAT(e.what(), HasSubstr(std::to_string(limit + 1) + "x2x2"));
  }
  EXPECT_THROW(Texture::create2D(GL_RGBA8, {0, 4}), Error);

  Texture t = Texture::create2D(GL_RGBA8, {4, 4});
  const std::vector<std::uint8_t> tooFew(4 * 4 * 4 - 1);
  try {
    t.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(tooFew));
    FAIL() << "no gl::Error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("63 bytes given, 64 needed"));
  }
  std::vector<std::byte> out(10);
  EXPECT_THROW(t.download(GL_RGBA, GL_UNSIGNED_BYTE, out), Error);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTexture, WrappersOwnTheirNamesAndMoveThem) {
  Texture a = Texture::create2D(GL_RGBA8, {2, 2});
  const GLuint id = a.id();
  ASSERT_TRUE(glIsTexture(id));
  Texture b = std::move(a);
  EXPECT_FALSE(a);  // NOLINT(bugprone-use-after-move): moved-from owns nothing
  EXPECT_EQ(b.id(), id);
  EXPECT_EQ(b.size(), glm::ivec3(2, 2, 1));
  { Texture dying = std::move(b); }
  EXPECT_FALSE(glIsTexture(id));

  Buffer buffer = Buffer::create(16);
  const GLuint bufferId = buffer.id();
  Buffer other = std::move(buffer);
  EXPECT_TRUE(glIsBuffer(bufferId));
  other = Buffer();
  EXPECT_FALSE(glIsBuffer(bufferId));
}

TEST_F(GlTexture, BufferRoundTripAndBounds) {
  const std::vector<float> values = {1.5f, -2.0f, 3.25f, 8.0f};
  Buffer b = Buffer::create(std::span<const float>(values));
  EXPECT_EQ(b.size(), 16u);
  const float patch = 42.0f;
  b.upload(4, std::as_bytes(std::span(&patch, 1)));
  std::vector<float> out(4);
  b.download(0, std::as_writable_bytes(std::span(out)));
  EXPECT_EQ(out, (std::vector<float>{1.5f, 42.0f, 3.25f, 8.0f}));
  EXPECT_THROW(b.upload(8, std::as_bytes(std::span(values))), Error);
  EXPECT_THROW(Buffer::create(0), Error);

  VertexArray vao = VertexArray::create();
  vao.setVertexBuffer(0, b, 0, 2 * sizeof(float));
  vao.setAttribute(0, 0, 2, GL_FLOAT, 0);
  GLint enabled = 0;
  glGetVertexArrayIndexediv(vao.id(), 0, GL_VERTEX_ATTRIB_ARRAY_ENABLED, &enabled);
  EXPECT_EQ(enabled, GL_TRUE);
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST_F(GlTexture, IncompleteFramebufferSaysWhy) {
  Framebuffer f = Framebuffer::create();
  try {
    f.checkComplete();
    FAIL() << "an empty framebuffer is complete?";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "framebuffer incomplete: GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT");
  }
  Texture color = Texture::create2D(GL_RGBA8, {4, 4});
  Renderbuffer depth = Renderbuffer::create(GL_DEPTH_COMPONENT24, {4, 4});
  f.attach(GL_COLOR_ATTACHMENT0, color);
  f.attach(GL_DEPTH_ATTACHMENT, depth);
  EXPECT_NO_THROW(f.checkComplete());
}

}  // namespace
}  // namespace voxflow::gl
