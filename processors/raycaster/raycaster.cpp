#include "raycaster/raycaster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <stdexcept>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> standardProcessorShaders();
}

namespace voxflow {
namespace {

// Entries of the transfer function table, read with GL_NEAREST (one texel
// per lookup, the cheapest fetch on llvmpipe): 4096 entries put each value
// within 1/8190 of its entry.
constexpr int kTransferTableSize = 4096;
constexpr glm::ivec2 kDefaultSize{512, 512};
// Gradient magnitude (normalised value per smallest voxel side) at which the
// shading is fully on; flatter regions fade to unshaded.
constexpr float kGradientReferencePerVoxel = 0.02f;

gl::ShaderSources shaderSources() { return gl::ShaderSources(generated::standardProcessorShaders()); }

glm::mat3 linearPart(const glm::mat4& m) { return glm::mat3(m); }

// Central differences in voxel steps (f(i+1) - f(i-1) per axis) to the world
// gradient: the model gradient is dims * the index gradient, and a gradient
// transforms by the inverse transpose of model-to-world.
glm::mat3 gradientToWorldMatrix(const glm::mat4& modelToWorld, glm::ivec3 dims) {
  glm::mat3 scale(0.0f);
  for (int i = 0; i < 3; ++i) scale[i][i] = 0.5f * static_cast<float>(dims[i]);
  return glm::inverseTranspose(linearPart(modelToWorld)) * scale;
}

}  // namespace

// uint8 volumes pack into RGBA8; the 16-bit and float ones keep 16 bits.
static bool isPackedAsRgba8(const Volume& volume) { return volume.voxelType() == VoxelType::UInt8; }

const ProcessorInfo RayCaster::processorInfo{
    "RayCaster", "Ray Caster", "Rendering",
    "Renders a volume by GPU ray casting: direct volume rendering, maximum intensity projection or a shaded "
    "isosurface, with colour and depth (first hit, opacity threshold or depth of the maximum)."};

RayCaster::RayCaster() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(imageOut_);
  for (Property* p : std::initializer_list<Property*>{
           &mode_, &transferFunction_, &samplingRate_, &isoValue_, &shading_, &camera_, &dvrDepthThreshold_,
           &earlyTermination_, &clipEnabled_, &clipPlane_, &planeHighlight_, &planeHighlightThickness_,
           &planeHighlightColor_})
    addProperty(*p);
  clipPlane_.setDescription("World normal (xyz) and offset (w, mm): samples with dot(normalize(n), p) < w are removed");
  planeHighlight_.setDescription("Draw visible samples within thickness/2 of the clip plane opaque in the highlight colour");
}

RayCaster::~RayCaster() = default;

void RayCaster::requireGl(const EvaluationContext& ctx) {
  if (ctx.gl == nullptr || ctx.volumeTextures == nullptr)
    throw std::runtime_error(
        "RayCaster needs an OpenGL context (none was given: run with a GL context, e.g. `voxflow render`, "
        "which makes a headless EGL one)");
}

glm::vec2 RayCaster::depthRange(const Camera& camera, const glm::mat4& modelToWorld) {
  const glm::vec3 centre = glm::vec3(modelToWorld * glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  const glm::mat3 a = linearPart(modelToWorld);
  float radius = 0.0f;
  for (const glm::vec3 diagonal : {glm::vec3(1, 1, 1), glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1), glm::vec3(1, 1, -1)})
    radius = std::max(radius, 0.5f * glm::length(a * diagonal));
  const float distance = glm::length(camera.eye - centre);
  const float nearDistance = std::max(distance - radius, camera.nearPlane);
  float farDistance = distance + radius;
  if (!(farDistance > nearDistance)) farDistance = nearDistance + std::max(2.0f * radius, 1.0f);
  return {nearDistance, farDistance};
}

float RayCaster::stepLength(const glm::mat4& modelToWorld, glm::ivec3 dims, float samplingRate) {
  const glm::mat3 a = linearPart(modelToWorld);
  float voxel = std::numeric_limits<float>::max();
  for (int i = 0; i < 3; ++i) voxel = std::min(voxel, glm::length(a[i]) / static_cast<float>(std::max(dims[i], 1)));
  return voxel / std::max(samplingRate, 1e-3f);
}

void RayCaster::initializeResources(EvaluationContext& ctx) {
  requireGl(ctx);
  if (!pass_) pass_ = std::make_unique<gl::FullscreenPass>();
  std::vector<std::string> defines;
  defines.push_back(mode_.is("mip") ? "MODE_MIP" : mode_.is("iso") ? "MODE_ISO" : "MODE_DVR");
  defines.push_back(shading_.is("tone") ? "SHADING_TONE" : shading_.is("none") ? "SHADING_NONE" : "SHADING_PHONG");
  if (clipEnabled_.get()) defines.push_back("CLIP");
  if (planeHighlight_.get()) defines.push_back("HIGHLIGHT");
  program_ = gl::Program();  // a failed build leaves no stale program behind
  program_ = gl::buildProgram(shaderSources(), gl::kFullscreenVertexShader, "raycaster/raycaster.frag", defines);
  ++programBuilds_;
  // The packing programs are rebuilt too, so that an edited shader file in
  // VOXFLOW_SHADER_DIR is picked up by the next volume.
  packProgram8_ = gl::Program();
  packProgram16_ = gl::Program();
  transferTexture_ = gl::Texture();  // the table's encoding depends on the mode
}

const gl::Texture& RayCaster::packedTexture(EvaluationContext& ctx, const std::shared_ptr<const Volume>& volume) {
  // Shared through the volume texture cache: every RayCaster on this volume
  // (a split view's two, a motion composite's seven) uses one copy.
  return ctx.volumeTextures->derived(volume, "raycaster/packed", [&](const gl::Texture& source) {
    gl::discardPendingErrors();  // the check below blames only the packing
    const bool rgba8 = isPackedAsRgba8(*volume);
    gl::Program& program = rgba8 ? packProgram8_ : packProgram16_;
    if (!program)
      program = gl::buildComputeProgram(shaderSources(), "raycaster/pack_volume.glsl",
                                        {rgba8 ? "PACK_RGBA8" : "PACK_RGBA16"});
    const glm::ivec3 dims = volume->dimensions();
    const GLenum format = rgba8 ? GL_RGBA8 : GL_RGBA16;
    gl::Texture packed = gl::Texture::create3D(format, dims);
    packed.setFilter(GL_LINEAR, GL_LINEAR);
    packed.setWrap(GL_CLAMP_TO_EDGE);

    const gl::ValueMapping mapping = gl::VolumeTextures::valueMapping(*volume);
    const glm::mat4 m = volume->modelToWorld();
    const glm::mat3 gradientToWorld = gradientToWorldMatrix(m, dims);
    const float voxel = stepLength(m, dims, 1.0f);
    source.bind(0);
    program.setSampler("volume", 0);
    program.setUniform("valueScale", mapping.scale);
    program.setUniform("valueOffset", mapping.offset);
    program.setUniform("dims", dims);
    program.setUniform("gradientToWorld", gradientToWorld);
    program.setUniform("gradientReference", kGradientReferencePerVoxel / voxel);
    program.setUniform("packedImage", 0);
    glBindImageTexture(0, packed.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, format);
    program.use();
    constexpr int kSlicesPerGroup = 16;  // kChunk in pack_volume.glsl
    glDispatchCompute(static_cast<GLuint>((dims.x + 7) / 8), static_cast<GLuint>((dims.y + 7) / 8),
                      static_cast<GLuint>((dims.z + kSlicesPerGroup - 1) / kSlicesPerGroup));
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    glBindImageTexture(0, 0, 0, GL_TRUE, 0, GL_WRITE_ONLY, format);
    gl::throwOnError("RayCaster: deriving the packed volume texture");
    ++packs_;
    return packed;
  });
}

void RayCaster::updateTransferTexture(float samplingRate) {
  const bool dvr = mode_.is("dvr");
  // The table depends on the function, the mode (its encoding) and, for
  // DVR, the sampling rate (the opacity per step).
  if (transferTexture_ && !transferFunction_.isModified() && (!dvr || samplingRate == transferSamplingRate_)) return;
  const auto& tf = transferFunction_.get();
  auto entry = [&](int i) {
    return glm::clamp(tf.evaluate(static_cast<float>(i) / (kTransferTableSize - 1)), 0.0f, 1.0f);
  };
  const GLenum format = dvr ? GL_RGBA8 : GL_RGBA32F;
  if (!transferTexture_ || transferTexture_.internalFormat() != format) {
    transferTexture_ = gl::Texture::create2D(format, {kTransferTableSize, 1});
    transferTexture_.setFilter(GL_NEAREST, GL_NEAREST);
    transferTexture_.setWrap(GL_CLAMP_TO_EDGE);
  }
  if (dvr) {
    // Read once per sample: 8 bits a channel, the cheapest fetch. The
    // opacity per step is 1 - (1 - a)^(step / voxel), step / voxel = 1 / rate,
    // stored as its square root so that the small per-step opacities keep
    // their precision in 8 bits (the shader squares it).
    std::vector<std::uint8_t> texels(static_cast<std::size_t>(kTransferTableSize) * 4);
    auto byte = [](float v) { return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    for (int i = 0; i < kTransferTableSize; ++i) {
      const glm::vec4 c = entry(i);
      const float alpha = c.a >= 1.0f ? 1.0f : 1.0f - std::pow(1.0f - c.a, 1.0f / samplingRate);
      texels[4 * i + 0] = byte(c.r);
      texels[4 * i + 1] = byte(c.g);
      texels[4 * i + 2] = byte(c.b);
      texels[4 * i + 3] = byte(std::sqrt(alpha));
    }
    transferTexture_.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
  } else {
    // MIP and ISO read it once per pixel: full precision, opacity as it is.
    std::vector<float> texels(static_cast<std::size_t>(kTransferTableSize) * 4);
    for (int i = 0; i < kTransferTableSize; ++i) {
      const glm::vec4 c = entry(i);
      for (int k = 0; k < 4; ++k) texels[4 * i + k] = c[k];
    }
    transferTexture_.upload(GL_RGBA, GL_FLOAT, std::span<const float>(texels));
  }
  transferSamplingRate_ = samplingRate;
}

void RayCaster::process(EvaluationContext& ctx) {
  requireGl(ctx);
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  glm::ivec2 size = imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = kDefaultSize;
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::RenderTarget>(size.x, size.y);

  const gl::Texture& packed = packedTexture(ctx, volume);
  const bool rgba8 = isPackedAsRgba8(*volume);
  const gl::Texture& original = ctx.volumeTextures->get(volume);
  const float rate = samplingRate_.get();
  updateTransferTexture(rate);

  const Camera camera = camera_.get();
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  const float tanHalf = std::tan(glm::radians(camera.fovY) * 0.5f);
  const glm::vec3 forward = camera.forward();
  const glm::vec3 right = camera.right();
  const glm::vec3 up = glm::cross(right, forward);
  const glm::mat4 modelToWorld = volume->modelToWorld();
  const glm::mat4 worldToModel = glm::inverse(modelToWorld);
  const glm::ivec3 dims = volume->dimensions();
  const glm::vec2 range = depthRange(camera, modelToWorld);
  const float step = stepLength(modelToWorld, dims, rate);

  // Packed alpha -> normalised value -> transfer table coordinate.
  const gl::ValueMapping mapping = gl::VolumeTextures::valueMapping(*volume);
  const glm::vec2 packedToValue = rgba8 ? glm::vec2(mapping.scale, mapping.offset) : glm::vec2(1.0f, 0.0f);
  constexpr float tableScale = (kTransferTableSize - 1.0f) / kTransferTableSize;
  constexpr float tableOffset = 0.5f / kTransferTableSize;
  const glm::vec2 packedToTf(packedToValue.x * tableScale, packedToValue.y * tableScale + tableOffset);
  const float iso = isoValue_.get();
  float isoRaw = 0.0f;
  if (packedToValue.x > 0.0f) isoRaw = (iso - packedToValue.y) / packedToValue.x;
  else isoRaw = iso <= packedToValue.y ? -1.0f : 2.0f;  // constant volume: normalised value 0 everywhere

  // The clip plane in model space, as a signed world distance.
  glm::vec3 normal = glm::vec3(clipPlane_.get());
  float offset = clipPlane_.get().w;
  if (glm::length(normal) < 1e-12f) normal = glm::vec3(1.0f, 0.0f, 0.0f);
  const float normalLength = glm::length(normal);
  normal /= normalLength;
  const glm::vec3 translation = glm::vec3(modelToWorld[3]);
  const glm::vec4 planeModel(glm::transpose(linearPart(modelToWorld)) * normal, offset - glm::dot(normal, translation));
  const glm::mat3 gradientToWorld = gradientToWorldMatrix(modelToWorld, dims);

  const gl::Program& p = program_;
  packed.bind(0);
  original.bind(1);
  transferTexture_.bind(2);
  p.setSampler("packedVolume", 0);
  p.setSampler("volume", 1);
  p.setSampler("transferFunction", 2);
  p.setUniform("packedToTf", packedToTf);
  p.setUniform("packedToValue", packedToValue);
  p.setUniform("volumeToValue", glm::vec2(mapping.scale, mapping.offset));
  p.setUniform("voxelModel", 1.0f / glm::vec3(dims));
  p.setUniform("gradientToWorld", gradientToWorld);
  p.setUniform("eye", camera.eye);
  p.setUniform("camForward", forward);
  p.setUniform("camRight", right);
  p.setUniform("camUp", up);
  p.setUniform("tanHalfFov", glm::vec2(tanHalf * aspect, tanHalf));
  p.setUniform("nearFarPlane", glm::vec2(camera.nearPlane, camera.farPlane));
  p.setUniform("worldToModel", worldToModel);
  p.setUniform("stepLength", step);
  p.setUniform("depthRange", range);
  p.setUniform("depthThreshold", dvrDepthThreshold_.get());
  p.setUniform("earlyTermination", earlyTermination_.get());
  p.setUniform("isoRaw", isoRaw);
  p.setUniform("isoValue", iso);
  p.setUniform("isoColor", glm::vec3(transferFunction_.get().evaluate(iso)));
  p.setUniform("clipPlaneModel", planeModel);
  p.setUniform("clipNormalWorld", normal);
  p.setUniform("highlightHalfThickness", 0.5f * planeHighlightThickness_.get());
  p.setUniform("highlightColor", glm::vec3(planeHighlightColor_.get()));

  glDisable(GL_BLEND);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
  glDisable(GL_CULL_FACE);
  target_->clear(glm::vec4(0.0f), 1.0f);
  target_->bind();
  pass_->draw(p);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  auto image = std::make_shared<Image>(target_->readImage());
  image->setDepthRange(range);
  imageOut_.setData(std::move(image));
}

}  // namespace voxflow
