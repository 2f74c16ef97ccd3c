#include "volume/multichannel_raycaster/multichannel_raycaster.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "volume/gradient_pack.h"
#include "volume/ray_setup.h"
#include "volume/transfer_table.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/shader_file.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> standardProcessorShaders();
}

namespace voxflow {
namespace {

constexpr glm::ivec2 kDefaultSize{512, 512};
using transfer_table::kTransferTableSize;

gl::ShaderSources shaderSources() { return gl::ShaderSources(generated::standardProcessorShaders()); }

// The default of channel c's function: transparent below a fifth of the
// channel's range, then its colour rising to a moderate opacity, so every
// channel shows and none hides the others at once.
TransferFunction channelRamp(glm::vec3 rgb) {
  return TransferFunction({{0.0f, glm::vec4(rgb, 0.0f)}, {0.2f, glm::vec4(rgb, 0.0f)}, {1.0f, glm::vec4(rgb, 0.6f)}});
}

TransferFunctionProperty channelFunction(int c, glm::vec3 rgb) {
  return TransferFunctionProperty("transfer_function_" + std::to_string(c),
                                  "Transfer function (channel " + std::to_string(c) + ")", channelRamp(rgb));
}

}  // namespace

const ProcessorInfo MultiChannelRayCaster::processorInfo{
    "MultiChannelRayCaster", "Multi-Channel Ray Caster", "Rendering",
    "Renders a volume of 2 to 4 channels (colour, multi-contrast) by GPU ray casting, one transfer function per "
    "channel over its own range, the channels combined per sample (over, sum) or as a maximum per channel, with "
    "colour and depth."};

MultiChannelRayCaster::MultiChannelRayCaster()
    : Processor(processorInfo),
      transferFunctions_{channelFunction(0, {1.0f, 0.15f, 0.1f}), channelFunction(1, {0.1f, 1.0f, 0.2f}),
                         channelFunction(2, {0.2f, 0.4f, 1.0f}), channelFunction(3, {1.0f, 1.0f, 1.0f})} {
  addPort(volumeIn_);
  addPort(imageOut_);
  addProperty(combine_);
  for (std::size_t c = 0; c < transferFunctions_.size(); ++c) {
    transferFunctions_[c].setChannel(static_cast<int>(c));  // the editor draws channel c's histogram under it
    addProperty(transferFunctions_[c]);
  }
  for (Property* p : std::initializer_list<Property*>{&samplingRate_, &shading_, &camera_, &depthThreshold_,
                                                      &earlyTermination_})
    addProperty(*p);
  combine_.document(
      "How the channels become one picture: over: per sample one opacity 1 - prod(1 - a) and the channels' colours "
      "weighted by their opacities, composited front to back; sum: per sample colours and opacities added (clamped), "
      "composited front to back; max: each channel's maximum along the ray through its function, the channels "
      "added.");
  for (int c = 0; c < kMaxChannels; ++c) {
    transferFunctions_[static_cast<std::size_t>(c)].document(
        "Channel " + std::to_string(c) +
        "'s colour and opacity over its own value range mapped to [0,1]; a key's alpha is the opacity of a slab one "
        "voxel thick (corrected for the step). Fully transparent hides the channel.");
    // The first two channels exist in every volume this draws.
    if (c >= 2)
      transferFunctions_[static_cast<std::size_t>(c)].showWhen(
          {[this, c] {
             const std::shared_ptr<const Volume> v = volumeIn_.data();
             return v != nullptr && v->channels() > c;
           },
           "the volume has at least " + std::to_string(c + 1) + " channels"});
  }
  samplingRate_.document(
      "Samples along each ray per (smallest) voxel side: higher is smoother and slower; the opacity is corrected "
      "for it, so the brightness stays the same.",
      "samples per voxel");
  shading_.document(
      "Lighting of over and sum (max is never shaded), by the channels' gradients each weighted by its opacity: "
      "phong: a headlight; tone: "
      "Gooch cool-to-warm; none: unlit colours.");
  camera_.document(
      "The view: eye, centre and up in world mm, vertical field of view in degrees, near and far planes. Mouse drags "
      "over the picture turn, pan and zoom it; link it to a RayCaster's camera for views that move together.");
  depthThreshold_.document(
      "over and sum: a pixel's depth is where the accumulated opacity along its ray first reaches this; a ray that "
      "never does has depth 1 (background).",
      "opacity (0..1)");
  earlyTermination_.document(
      "over and sum: a ray stops once its accumulated opacity reaches this; lower is faster but drops what lies "
      "behind nearly opaque material.",
      "opacity (0..1)");
}

MultiChannelRayCaster::~MultiChannelRayCaster() = default;

int MultiChannelRayCaster::checkedChannels(const Volume& volume) {
  const int channels = volume.channels();
  if (channels == 1)
    throw std::runtime_error(
        "MultiChannelRayCaster draws volumes of 2 to 4 channels; this volume has 1 channel (use the RayCaster)");
  if (channels > kMaxChannels)
    throw std::runtime_error("MultiChannelRayCaster draws volumes of 2 to 4 channels; this volume has " +
                             std::to_string(channels) + " channels (pick at most 4 of them first)");
  return channels;
}

void MultiChannelRayCaster::initializeResources(EvaluationContext& ctx) {
  ctx.requireGl("MultiChannelRayCaster");
  if (!pass_) pass_ = std::make_unique<gl::FullscreenPass>();
  // The channel count is part of the variant: the loops over channels are
  // unrolled for it (llvmpipe runs every branch, so an absent channel must
  // cost nothing). Before the first volume, build for two.
  // (A count it cannot draw is process()'s error to report.)
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  const int channels = volume ? volume->channels() : 2;
  programChannels_ = channels >= 2 && channels <= kMaxChannels ? channels : 2;
  std::vector<std::string> defines;
  defines.push_back(combine_.is("max") ? "COMBINE_MAX" : combine_.is("sum") ? "COMBINE_SUM" : "COMBINE_OVER");
  defines.push_back(shading_.is("tone") ? "SHADING_TONE" : shading_.is("none") ? "SHADING_NONE" : "SHADING_PHONG");
  defines.push_back("CHANNELS=" + std::to_string(programChannels_));
  program_ = gl::Program();  // a failed build leaves no stale program behind
  program_ = gl::buildProgram(shaderSources(), gl::kFullscreenVertexShader,
                              "volume/multichannel_raycaster/multichannel_raycaster.frag", defines);
  ++programBuilds_;
  transferTable_ = gl::Texture();  // its encoding depends on combine
  // The packing is built for the channel count, and an edited shader file
  // in VOXFLOW_SHADER_DIR is picked up by the next packing.
  packProgram_ = gl::Program();
  litGradient_ = gl::Texture();
}

std::vector<float> MultiChannelRayCaster::exactRows() const {
  std::vector<float> texels;
  for (const TransferFunctionProperty& tf : transferFunctions_) {
    const std::vector<float> row = transfer_table::exactTexels(tf.get());
    texels.insert(texels.end(), row.begin(), row.end());
  }
  return texels;
}

void MultiChannelRayCaster::updateTransferTable(float samplingRate) {
  const bool exact = combine_.is("max");
  bool modified = false;
  for (const TransferFunctionProperty& tf : transferFunctions_) modified = modified || tf.isModified();
  if (transferTable_ && !modified && (exact || samplingRate == tableSamplingRate_)) return;
  if (!transferTable_ || modified) litGradient_ = gl::Texture();  // its weights change with the functions
  const glm::ivec2 size{kTransferTableSize, kMaxChannels};
  if (exact) {
    const std::vector<float> texels = exactRows();
    if (!transferTable_) transferTable_ = gl::Texture::create2D(GL_RGBA32F, size);
    transferTable_.upload(GL_RGBA, GL_FLOAT, std::span<const float>(texels));
  } else {
    std::vector<std::uint8_t> texels;
    for (const TransferFunctionProperty& tf : transferFunctions_) {
      const std::vector<std::uint8_t> row = transfer_table::compositingTexels(tf.get(), samplingRate);
      texels.insert(texels.end(), row.begin(), row.end());
    }
    if (!transferTable_) transferTable_ = gl::Texture::create2D(GL_RGBA8, size);
    transferTable_.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
  }
  transferTable_.setFilter(GL_NEAREST, GL_NEAREST);
  transferTable_.setWrap(GL_CLAMP_TO_EDGE);
  tableSamplingRate_ = samplingRate;
}

const gl::Texture& MultiChannelRayCaster::litGradient(const std::shared_ptr<const Volume>& volume,
                                                       const gl::Texture& channels, const gl::ChannelMapping& mapping,
                                                       glm::vec4 tfScale, glm::vec4 tfOffset) {
  if (litGradient_ && litGradientVolume_.lock() == volume) return litGradient_;
  litGradient_ = gl::Texture();
  // The weights are the functions' opacities as the keys give them (a slab
  // one voxel thick), whatever the sampling rate: the lighting does not
  // change with the step.
  const std::vector<float> texels = exactRows();
  glm::vec4 shown(0.0f);  // 1 where a channel's function has an opacity above 0
  const std::size_t rowFloats = texels.size() / kMaxChannels;
  for (std::size_t i = 3; i < texels.size(); i += 4)
    if (texels[i] > 0.0f) shown[static_cast<int>(i / rowFloats)] = 1.0f;
  gl::Texture functions = gl::Texture::create2D(GL_RGBA32F, {kTransferTableSize, kMaxChannels});
  functions.upload(GL_RGBA, GL_FLOAT, std::span<const float>(texels));
  functions.setFilter(GL_NEAREST, GL_NEAREST);
  functions.setWrap(GL_CLAMP_TO_EDGE);

  if (!packProgram_)
    packProgram_ = gradient_pack::buildProgram(shaderSources(), gradient_pack::Format::Rgba8, programChannels_);
  functions.bind(1);
  packProgram_.setSampler("exactFunctions", 1);
  packProgram_.setUniform("channelScale", mapping.scale);
  packProgram_.setUniform("channelToTfScale", tfScale);
  packProgram_.setUniform("channelToTfOffset", tfOffset);
  packProgram_.setUniform("channelShown", shown);
  litGradient_ = gradient_pack::pack(packProgram_, gradient_pack::Format::Rgba8, channels, volume->dimensions(),
                                     volume->modelToWorld(), 1.0f, 0.0f, "MultiChannelRayCaster");
  litGradientVolume_ = volume;
  ++gradientPacks_;
  return litGradient_;
}

void MultiChannelRayCaster::process(EvaluationContext& ctx) {
  ctx.requireGl("MultiChannelRayCaster");
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  if (checkedChannels(*volume) != programChannels_) initializeResources(ctx);
  glm::ivec2 size = imageOut_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = kDefaultSize;
  if (!target_ || target_->size() != size) target_ = std::make_unique<gl::RenderTarget>(size.x, size.y);

  const gl::Texture& texture = ctx.volumeTextures->getChannels(volume);
  const float rate = samplingRate_.get();
  updateTransferTable(rate);

  const Camera camera = camera_.get();
  const glm::mat4 modelToWorld = volume->modelToWorld();
  const glm::ivec3 dims = volume->dimensions();
  const glm::vec2 range = ray_setup::depthRange(camera, modelToWorld);
  const float step = ray_setup::stepLength(modelToWorld, dims, rate);
  // Sampled component -> the channel's normalised value -> its table entry.
  const gl::ChannelMapping mapping = gl::VolumeTextures::channelMapping(*volume);
  const glm::vec4 tfScale = mapping.scale * transfer_table::kTableScale;
  const glm::vec4 tfOffset = mapping.offset * transfer_table::kTableScale + transfer_table::kTableOffset;

  const gl::Program& p = program_;
  if (!combine_.is("max") && !shading_.is("none")) {
    litGradient(volume, texture, mapping, tfScale, tfOffset).bind(2);  // made first: making it binds units 0 and 1
    p.setSampler("litGradient", 2);
  }
  texture.bind(0);
  transferTable_.bind(1);
  p.setSampler("volume", 0);
  p.setSampler("transferFunctions", 1);
  p.setUniform("channelToTfScale", tfScale);
  p.setUniform("channelToTfOffset", tfOffset);
  ray_setup::setCameraUniforms(p, camera, size, modelToWorld, range);
  p.setUniform("stepLength", step);
  p.setUniform("depthThreshold", depthThreshold_.get());
  p.setUniform("earlyTermination", earlyTermination_.get());

  imageOut_.setData(std::make_shared<const Image>(pass_->drawImage(*target_, p, range)));
}

}  // namespace voxflow
