// VolumeTextures: one upload per live Volume, entries dropped when the Volume
// dies, and for every voxel type the sampled value, mapped by
// valueMapping(), is the volume's normalised value (checked in a shader).
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <vector>

#include "voxflow/data/volume.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::gl {
namespace {

template <class T>
std::shared_ptr<const Volume> makeVolume(glm::ivec3 dims, VoxelType type,
                                         const std::vector<T>& values) {
  std::vector<std::byte> bytes(values.size() * sizeof(T));
  std::memcpy(bytes.data(), values.data(), bytes.size());
  return std::make_shared<const Volume>(dims, type, std::move(bytes));
}

std::shared_ptr<const Volume> smallVolume(std::uint8_t base) {
  std::vector<std::uint8_t> v(2 * 2 * 2);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<std::uint8_t>(base + i);
  return makeVolume({2, 2, 2}, VoxelType::UInt8, v);
}

class GlVolumeTextures : public ::testing::Test {
 protected:
  void SetUp() override { context_ = createHeadlessContext(); }
  std::unique_ptr<Context> context_;
};

TEST_F(GlVolumeTextures, UploadsOnceForTheSameVolumeAndAgainForANewOne) {
  VolumeTextures cache;
  auto volume = smallVolume(10);
  const Texture& first = cache.get(volume);
  EXPECT_EQ(cache.uploadCount(), 1u);
  const Texture& again = cache.get(volume);
  EXPECT_EQ(cache.uploadCount(), 1u);
  EXPECT_EQ(&first, &again);
  EXPECT_EQ(first.id(), again.id());
  EXPECT_EQ(first.size(), glm::ivec3(2, 2, 2));
  EXPECT_EQ(first.internalFormat(), static_cast<GLenum>(GL_R8));

  // Equal content, but another Volume: another upload.
  auto other = smallVolume(10);
  const Texture& second = cache.get(other);
  EXPECT_EQ(cache.uploadCount(), 2u);
  EXPECT_NE(second.id(), first.id());
  EXPECT_EQ(cache.size(), 2u);
  EXPECT_EQ(cache.residentBytes(), 16u);

  // A copy of the shared_ptr is the same Volume.
  std::shared_ptr<const Volume> alias = volume;
  cache.get(alias);
  EXPECT_EQ(cache.uploadCount(), 2u);
}

TEST_F(GlVolumeTextures, DropsTheTexturesOfVolumesThatDied) {
  VolumeTextures cache;
  auto a = smallVolume(1);
  auto b = smallVolume(2);
  const GLuint idA = cache.get(a).id();
  cache.get(b);
  ASSERT_TRUE(glIsTexture(idA));
  a.reset();
  EXPECT_EQ(cache.size(), 2u);  // nothing happens until the next lookup
  cache.get(b);
  EXPECT_EQ(cache.size(), 1u);
  EXPECT_FALSE(glIsTexture(idA));
  EXPECT_EQ(cache.uploadCount(), 2u);

  b.reset();
  EXPECT_EQ(cache.releaseExpired(), 1u);
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.residentBytes(), 0u);
  EXPECT_THROW(cache.get(nullptr), std::invalid_argument);
}

TEST(VolumeTextureMapping, FormatsAndMappingsPerVoxelType) {
  EXPECT_EQ(VolumeTextures::internalFormat(VoxelType::UInt8), static_cast<GLenum>(GL_R8));
  EXPECT_EQ(VolumeTextures::internalFormat(VoxelType::Int16), static_cast<GLenum>(GL_R16_SNORM));
  EXPECT_EQ(VolumeTextures::internalFormat(VoxelType::UInt16), static_cast<GLenum>(GL_R16));
  EXPECT_EQ(VolumeTextures::internalFormat(VoxelType::Float32), static_cast<GLenum>(GL_R32F));
  EXPECT_EQ(VolumeTextures::internalFormat(VoxelType::UInt32), static_cast<GLenum>(GL_R32F));

  // uint8 over [51, 204]: s = v/255, so s = 0.2 -> 0 and s = 0.8 -> 1.
  auto u8 = makeVolume<std::uint8_t>({2, 1, 1}, VoxelType::UInt8, {51, 204});
  const ValueMapping m = VolumeTextures::valueMapping(*u8);
  EXPECT_NEAR(m.apply(51.0f / 255.0f), 0.0f, 1e-6f);
  EXPECT_NEAR(m.apply(204.0f / 255.0f), 1.0f, 1e-6f);
  // A constant volume maps to 0, as Volume::normalizedAt does.
  auto flat = makeVolume<float>({2, 1, 1}, VoxelType::Float32, {3.0f, 3.0f});
  EXPECT_EQ(VolumeTextures::valueMapping(*flat).apply(3.0f), 0.0f);
}

// Renders one pixel per voxel: the texture sampled at the voxel's centre and
// mapped to the normalised value. Returns the red channel of each pixel.
std::vector<float> sampledNormalized(VolumeTextures& cache,
                                     const std::shared_ptr<const Volume>& volume) {
  const auto sources = ShaderSources::fromStrings({{"sample.frag", R"(
uniform sampler3D volume;
uniform ivec3 dims;
uniform float valueScale;
uniform float valueOffset;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
  int i = int(gl_FragCoord.x);
  ivec3 v = ivec3(i % dims.x, (i / dims.x) % dims.y, i / (dims.x * dims.y));
  float s = texture(volume, (vec3(v) + 0.5) / vec3(dims)).r;
  color = vec4(s * valueScale + valueOffset, s, 0.0, 1.0);
  depth = 0.0;
}
)"}});
  Program program = buildProgram(sources, kFullscreenVertexShader, "sample.frag");
  const glm::ivec3 dims = volume->dimensions();
  const int count = dims.x * dims.y * dims.z;
  RenderTarget target(count, 1, GL_RGBA32F);
  const ValueMapping mapping = VolumeTextures::valueMapping(*volume);
  cache.get(volume).bind(0);
  program.setSampler("volume", 0);
  program.setUniform("dims", dims);
  program.setUniform("valueScale", mapping.scale);
  program.setUniform("valueOffset", mapping.offset);
  target.bind();
  target.clear();
  FullscreenPass().draw(program);
  const Image image = target.readImage();
  std::vector<float> out;
  for (int x = 0; x < count; ++x) out.push_back(image.color(x, 0).r);
  return out;
}

void expectNormalizedMatchesVolume(VolumeTextures& cache,
                                   const std::shared_ptr<const Volume>& volume, float tolerance) {
  const std::vector<float> got = sampledNormalized(cache, volume);
  const glm::ivec3 d = volume->dimensions();
  for (int z = 0, i = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i)
        EXPECT_NEAR(got[i], volume->normalizedAt(x, y, z), tolerance)
            << voxelTypeName(volume->voxelType()) << " voxel " << x << "," << y << "," << z
            << " value " << volume->valueAt(x, y, z);
}

TEST_F(GlVolumeTextures, SampledValuesMapToTheNormalizedValueForEveryVoxelType) {
  VolumeTextures cache;
  const glm::ivec3 dims(3, 2, 2);  // odd width: rows of 3 bytes must not be padded
  expectNormalizedMatchesVolume(
      cache, makeVolume<std::uint8_t>(dims, VoxelType::UInt8, {0, 1, 17, 100, 128, 200, 254, 255, 3, 9, 77, 50}),
      1e-5f);
  expectNormalizedMatchesVolume(
      cache,
      makeVolume<std::int16_t>(dims, VoxelType::Int16,
                               {-1024, -1000, 0, 1, 40, 400, 1200, 3071, -500, 2000, -1, 7}),
      1e-5f);
  expectNormalizedMatchesVolume(
      cache,
      makeVolume<std::int16_t>(dims, VoxelType::Int16,
                               {-32767, 32767, 0, -1, 1, 12345, -12345, 100, -100, 5, 6, 7}),
      1e-5f);
  expectNormalizedMatchesVolume(
      cache,
      makeVolume<std::uint16_t>(dims, VoxelType::UInt16,
                                {0, 65535, 1, 4095, 30000, 500, 12, 7, 65534, 2, 3, 40000}),
      1e-5f);
  expectNormalizedMatchesVolume(
      cache,
      makeVolume<float>(dims, VoxelType::Float32,
                        {-5.5f, 100.25f, 0.0f, 1.0f, 3.14f, -2.0f, 50.0f, 99.0f, 7.0f, 8.0f, 9.0f, 10.0f}),
      1e-5f);
  expectNormalizedMatchesVolume(
      cache,
      makeVolume<std::uint32_t>(dims, VoxelType::UInt32,
                                {0, 4294967295u, 1, 70000, 3000000000u, 65536, 12, 7, 4000000000u, 2, 3, 40000}),
      1e-5f);
  EXPECT_EQ(cache.uploadCount(), 6u);
}

TEST_F(GlVolumeTextures, TexturesFilterLinearlyAndClampToTheEdge) {
  VolumeTextures cache;
  const Texture& t = cache.get(smallVolume(0));
  GLint minFilter = 0, magFilter = 0, wrapS = 0, wrapT = 0, wrapR = 0;
  glGetTextureParameteriv(t.id(), GL_TEXTURE_MIN_FILTER, &minFilter);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_MAG_FILTER, &magFilter);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_WRAP_S, &wrapS);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_WRAP_T, &wrapT);
  glGetTextureParameteriv(t.id(), GL_TEXTURE_WRAP_R, &wrapR);
  EXPECT_EQ(minFilter, GL_LINEAR);
  EXPECT_EQ(magFilter, GL_LINEAR);
  EXPECT_EQ(wrapS, GL_CLAMP_TO_EDGE);
  EXPECT_EQ(wrapT, GL_CLAMP_TO_EDGE);
  EXPECT_EQ(wrapR, GL_CLAMP_TO_EDGE);
}

}  // namespace
}  // namespace voxflow::gl
