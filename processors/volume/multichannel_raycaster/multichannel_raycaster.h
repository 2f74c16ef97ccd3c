#pragma once
// MultiChannelRayCaster: renders a volume of 2 to 4 channels (a colour
// DICOM, a multi-contrast or multi-stain series) by casting one ray per
// pixel through it, each channel classified by a transfer function of its
// own over its own value range, the channels combined per sample (or per
// ray: maximum). Inviwo's MultichannelRaycaster and ParaView's volume
// rendering of independent components do the same; like them it stops at 4
// channels, one RGBA texel per voxel.
//
// Inports:
//   volume (Volume)     2 to 4 interleaved channels (Volume::channels()). A
//                       one-channel volume is the error "... has 1 channel
//                       ... use the RayCaster"; 5 to 8 channels the error
//                       naming the count (pick at most 4 first).
// Outports:
//   image (Image)       premultiplied RGBA + linear normalised depth, as the
//                       RayCaster's (raycaster.h): the consumers' size, else
//                       512x512; a ray that hits nothing is (0,0,0,0), depth 1.
//
// Properties (ids are a contract: workspaces and links use them):
//   combine              option over | sum | max, default over. Rebuilds the
//                        shader (a #define variant).
//                        over: per sample the classified channels (c_c, a_c)
//                          become one: opacity a = 1 - prod(1 - a_c), colour
//                          the channels' colours weighted by their opacities,
//                          sum(c_c a_c) / sum(a_c); then front-to-back
//                          compositing as the RayCaster's DVR (jittered
//                          samples, early termination). Where one channel is
//                          opaque and another faint, the sample takes the
//                          opaque one's colour mostly; equal opacities mix.
//                        sum: per sample the premultiplied colours and the
//                          opacities are added and clamped to 1 (emissions
//                          add up: overlapping channels brighten), then
//                          composited front to back.
//                        max: maximum intensity projection of each channel on
//                          its own (its largest normalised value m_c along
//                          the ray), each coloured by its function, (rgb a,
//                          a) = TF_c(m_c) as the RayCaster's MIP, the
//                          channels added and clamped. One visible channel
//                          gives exactly the RayCaster's MIP of that channel.
//   transfer_function_0 .. transfer_function_3
//                        TransferFunctionProperty per channel, defaults red,
//                        green, blue and white ramps. Channel c's function
//                        maps its normalised value (channelRange(c) to
//                        [0,1]: each channel over its own range, so a dim
//                        channel is not lost under a bright one) to colour
//                        and opacity; alpha as the RayCaster's DVR (the
//                        opacity of a slab one voxel thick, corrected for the
//                        step). A fully transparent function hides its
//                        channel. Shown (in the editor) only for the channels
//                        the input has; the first two always.
//   sampling_rate        float 0.1..16, default 2: samples per voxel along
//                        the ray (step = smallest voxel side / rate).
//   shading              option phong | tone | none, default phong (over and
//                        sum; max is never shaded): each sample's combined
//                        colour is lit (the RayCaster's shading.glsl) by one
//                        normal: the channels' gradients, each weighted by
//                        its channel's opacity there. Rebuilds the shader.
//   camera               CameraProperty, default Camera{} (as the RayCaster's;
//                        mouse events drive its trackball).
//   depth_threshold      float 0..1, default 0.5: over/sum: the depth of a
//                        pixel is where the accumulated opacity first reaches
//                        this (else 1); max: the depth of the nearest visible
//                        channel's maximum.
//   early_termination    float 0.5..1, default 0.99: an over/sum ray stops
//                        when its accumulated opacity reaches this.
//
// Geometry: the RayCaster's (volume/ray_setup.h and .glsl): the same eye
// rays, cube intervals, steps, per-pixel jitter (over, sum; max samples at
// t = entry + (i + 0.5) step) and depth range, so a picture of one channel
// lines up with the RayCaster's picture of that channel sample for sample.
// The transfer tables are volume/transfer_table.h's, one row per channel.
//
// GPU resources: the volume's multi-channel texture from ctx.volumeTextures
// (VolumeTextures::getChannels: RG or RGBA, the voxels exact, one upload per
// volume shared with every other renderer of it); the per-channel value
// mapping is applied in the shader. Lit, one more texture, made by the
// RayCaster's packing (gradient_pack.h, pack_volume.glsl with CHANNELS): per
// voxel the sum of the channels' (Sobel) gradients, each weighted by its
// channel's opacity at the voxel, as a direction times a confidence, RGBA8:
// one fetch a sample, made again when the volume or a function changes (not
// the camera, the sampling rate or combine). One visible channel is thus lit
// exactly as the RayCaster lights it. Why not each channel by its own
// gradient: that was six more fetches a sample (central differences of
// every channel) and four shadings, 6.5x the one-channel frame
// (docs/performance.md), and packed per channel it would be four textures;
// and a surface should get one normal, not one per channel that makes it.
// Lighting is linear in the colour but for the highlight, so where the
// channels' gradients agree this is what per-channel lighting gives. Not done here (the
// RayCaster has them): empty-space skipping, clipping, geometry input and
// banded rendering under a deadline.
//
// Needs an OpenGL 4.5 context (ctx.gl); without one the status is the error
// "MultiChannelRayCaster needs an OpenGL context ...". Render-state changes
// (combine, shading, the input's channel count) rebuild the program; every
// other property only re-renders.
//
// Shader file: multichannel_raycaster/multichannel_raycaster.frag (defines
// COMBINE_OVER|COMBINE_SUM|COMBINE_MAX, SHADING_PHONG|SHADING_TONE|
// SHADING_NONE, CHANNELS=2..4), including raycaster/shading.glsl and
// ray_setup.glsl.
#include <array>
#include <memory>
#include <vector>

#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/texture.h"
#include "voxflow/graph/processor.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow::gl {
struct ChannelMapping;
}

namespace voxflow {

class MultiChannelRayCaster : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  static constexpr int kMaxChannels = 4;
  MultiChannelRayCaster();
  ~MultiChannelRayCaster() override;

  // How many programs were built (for tests: a combine change builds one).
  int programBuildCount() const { return programBuilds_; }
  // How many times the lit gradient was made (for tests: a transfer
  // function edit makes it again, a camera or sampling rate change does not).
  int gradientPackCount() const { return gradientPacks_; }

 protected:
  void initializeResources(EvaluationContext& ctx) override;
  void process(EvaluationContext& ctx) override;

 private:
  // The input's channel count, or the error that says why it cannot be drawn.
  static int checkedChannels(const Volume& volume);
  void updateTransferTable(float samplingRate);
  // The functions' rows as they are (RGBA32F texels, channel 0 first): the
  // max table, and the lit gradient's weights.
  std::vector<float> exactRows() const;
  // The packed, opacity-weighted gradient of the channels (lit over and
  // sum), made again for another volume or other functions.
  const gl::Texture& litGradient(const std::shared_ptr<const Volume>& volume, const gl::Texture& channels,
                                 const gl::ChannelMapping& mapping, glm::vec4 tfScale, glm::vec4 tfOffset);

  VolumeInport volumeIn_{"volume", "The volume of 2 to 4 channels to render"};
  ImageOutport imageOut_{"image", "Premultiplied colour and linear depth"};

  OptionProperty combine_{"combine", "Combine channels",
                          {{"over", "Over (opacity-weighted colour)"}, {"sum", "Sum of emissions"},
                           {"max", "Maximum per channel"}},
                          "over", InvalidationLevel::InvalidResources};
  // transfer_function_0 .. _3, made in the constructor (their defaults).
  std::array<TransferFunctionProperty, kMaxChannels> transferFunctions_;
  FloatProperty samplingRate_{"sampling_rate", "Sampling rate (samples per voxel)", 2.0f, 0.1f, 16.0f};
  OptionProperty shading_{"shading", "Shading",
                          {{"phong", "Phong"}, {"tone", "Tone (cool to warm)"}, {"none", "None"}},
                          "phong", InvalidationLevel::InvalidResources};
  CameraProperty camera_{"camera", "Camera", Camera{}};
  FloatProperty depthThreshold_{"depth_threshold", "Depth at opacity", 0.5f, 0.0f, 1.0f};
  FloatProperty earlyTermination_{"early_termination", "Early ray termination opacity", 0.99f, 0.5f, 1.0f};

  // GL state, made in initializeResources.
  std::unique_ptr<gl::FullscreenPass> pass_;
  gl::Program program_;
  int programChannels_ = 0;  // the CHANNELS the program was built for
  int programBuilds_ = 0;
  std::unique_ptr<gl::RenderTarget> target_;
  // One row per channel (transfer_table.h): RGBA8 opacity per step for over
  // and sum, RGBA32F as the functions give them for max.
  gl::Texture transferTable_;
  float tableSamplingRate_ = 0.0f;
  // Lit: the channels' weighted gradient (made by packProgram_) for
  // litGradientVolume_.
  gl::Program packProgram_;
  gl::Texture litGradient_;
  std::weak_ptr<const Volume> litGradientVolume_;
  int gradientPacks_ = 0;
};

}  // namespace voxflow
