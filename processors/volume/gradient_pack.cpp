#include "volume/gradient_pack.h"

#include "volume/ray_setup.h"
#include <string>
#include <vector>

#include "voxflow/gl/errors.h"

namespace voxflow::gradient_pack {

gl::Program buildProgram(const gl::ShaderSources& sources, Format format, int channels) {
  std::vector<std::string> defines{format == Format::Rgba8 ? "PACK_RGBA8" : "PACK_RGBA16"};
  if (channels > 1) defines.push_back("CHANNELS=" + std::to_string(channels));
  return gl::buildComputeProgram(sources, "volume/raycaster/pack_volume.glsl", defines);
}

gl::Texture pack(const gl::Program& program, Format format, const gl::Texture& source, glm::ivec3 dims,
                 const glm::mat4& modelToWorld, float valueScale, float valueOffset, const char* who) {
  gl::discardPendingErrors();  // the check below blames only the packing
  const GLenum internalFormat = format == Format::Rgba8 ? GL_RGBA8 : GL_RGBA16;
  gl::Texture packed = gl::Texture::create3D(internalFormat, dims);
  packed.setFilter(GL_LINEAR, GL_LINEAR);
  packed.setWrap(GL_CLAMP_TO_EDGE);
  const float voxel = ray_setup::stepLength(modelToWorld, dims, 1.0f);
  source.bind(0);
  program.setSampler("volume", 0);
  program.setUniform("valueScale", valueScale);
  program.setUniform("valueOffset", valueOffset);
  program.setUniform("dims", dims);
  program.setUniform("gradientToWorld", ray_setup::gradientToWorldMatrix(modelToWorld, dims));
  program.setUniform("gradientReference", ray_setup::kGradientReferencePerVoxel / voxel);
  program.setUniform("packedImage", 0);
  glBindImageTexture(0, packed.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, internalFormat);
  program.use();
  constexpr int kSlicesPerGroup = 16;  // kChunk in pack_volume.glsl
  glDispatchCompute(static_cast<GLuint>((dims.x + 7) / 8), static_cast<GLuint>((dims.y + 7) / 8),
                    static_cast<GLuint>((dims.z + kSlicesPerGroup - 1) / kSlicesPerGroup));
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, internalFormat);
  gl::throwOnError(std::string(who) + ": deriving the packed gradient texture");
  return packed;
}

}  // namespace voxflow::gradient_pack
