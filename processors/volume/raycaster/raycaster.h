#pragma once
// RayCaster: renders a volume by casting one ray per pixel through it, as
// direct volume rendering (DVR), maximum or minimum intensity projection
// (MIP, MinIP) or a shaded isosurface, with colour AND depth, so that the depth techniques
// downstream (edges, compositing, cross-hair) can read where things are.
//
// Inports:
//   volume (Volume)     the volume to render (required)
//   geometry (Image, optional)  opaque geometry in the same camera (a
//                       GeometryRenderer's image): each ray stops at the
//                       geometry's depth (Image::worldDepth, the eye distance
//                       along the ray), and the geometry's colour is composited
//                       behind what the ray gathered, so an organ in front of
//                       the volume hides it and one inside or behind it is
//                       hidden where the volume is opaque. The output's depth
//                       is the volume's where it has one, else the geometry's;
//                       the depth range spans both. Translucent geometry (its
//                       colour without depth) goes behind the whole ray.
//   clip (ClipPlane, optional)  the shared clipping plane (a ClippingPlane):
//                       while connected it replaces clip_enabled / clip_plane,
//                       so the volume and the meshes cut by one plane.
// Outports:
//   image (Image)       premultiplied RGBA + linear normalised depth, at the
//                       size the consumers ask for (the canvas size), 512x512
//                       when nobody asks. Pixels whose ray hits nothing are
//                       transparent: colour (0,0,0,0), depth exactly 1.
//
// Properties (ids are a contract: workspaces and other processors use them):
//   mode                 option dvr | mip | minip | iso, default dvr. Changing it
//                        rebuilds the shader (a #define variant).
//   transfer_function    TransferFunctionProperty, default preset "phantom".
//                        Maps the normalised value (the volume's value range
//                        to [0,1], as Volume::normalizedAt) to colour and
//                        opacity. DVR: key alpha is the opacity of a slab one
//                        voxel thick (the smallest voxel side); it is
//                        corrected for the step, 1 - (1 - a)^(1 / rate), so
//                        that the picture does not change with sampling_rate.
//                        MIP: the colour of a pixel is TF(maximum), so the
//                        TF is the MIP's window (see "MIP" below). ISO: the
//                        surface colour is the TF colour at iso_value.
//   sampling_rate        float 0.1..16, default 2: samples per voxel along
//                        the ray (step = smallest voxel side / rate).
//   iso_value            float 0..1, default 0.5: the isosurface's normalised value.
//   shading              option phong | tone | none, default phong (DVR and
//                        ISO; MIP is never shaded). phong: headlight Phong
//                        from the gradient. tone: Gooch cool-to-warm tone
//                        shading (surfaces facing the light warm, facing
//                        away cool, plus a highlight). Rebuilds the shader.
//   camera               CameraProperty, default Camera{} (eye (0,0,400),
//                        looking at the origin, fov 30 degrees: shows a
//                        128 mm phantom). Mouse events reaching the
//                        processor drive its trackball (rotate / pan / zoom).
//   dvr_depth_threshold  float 0..1, default 0.5: the DVR depth of a pixel is
//                        where the accumulated opacity first reaches this;
//                        a ray that never reaches it has depth 1.
//   early_termination    float 0.5..1, default 0.99: a DVR ray stops when its
//                        accumulated opacity reaches this.
//   clip_enabled         bool, default false: removes the samples on the
//                        negative side of clip_plane. Rebuilds the shader.
//   clip_plane           vec4, default (1,0,0,0): world normal xyz and offset
//                        w; samples p with dot(normalize(n), p) < w are
//                        removed (w is a distance in mm along the normal).
//   plane_highlight      bool, default false: samples of visible material
//                        within plane_highlight_thickness / 2 of the plane
//                        (DVR: TF opacity > 0; ISO: inside the surface; MIP:
//                        TF opacity > 0) are drawn opaque in
//                        plane_highlight_color, so a vessel cut by the plane
//                        shows a red cut face. Works with or without
//                        clipping. Rebuilds the shader.
//   plane_highlight_thickness  float 0.01..100 mm, default 1.5.
//   plane_highlight_color      color, default red (1,0,0,1).
//   skip_empty_space     bool, default true: empty-space skipping (below).
//                        Changes the speed, never the picture (tests hold
//                        it to 1/255). Rebuilds the shader.
//   opacity, opacity_percentile  automatic opacity (voxflow/auto_opacity.h):
//                        default transfer_function leaves everything above
//                        as it is; auto / percentile replace the function's
//                        alpha by a step at the series' threshold (opaque
//                        from it on) and, in iso mode, use the threshold as
//                        the iso value.
//
// Modes:
//   DVR  front-to-back compositing of TF(value), opacity-corrected for the
//        step, shaded (two-sided) by the gradient, early ray termination;
//        depth where opacity crosses dvr_depth_threshold. The samples of each
//        ray are offset by a fixed per-pixel pseudo-random fraction of a step
//        (no "wood grain" rings from equally spaced samples; the picture is
//        still deterministic).
//   MIP  the maximum normalised value m along the ray; colour = TF(m)
//        premultiplied, i.e. (rgb * a, a) with (rgb, a) = TF(m) (the key
//        opacity as it is, no step correction): with the TF keys
//        {0: (1,1,1,0), 1: (1,1,1,1)} the colour is (m, m, m, m), grey =
//        maximum; the "phantom" preset hides the dark context and shows bright
//        structures opaque. Depth = depth of the (first) maximum; alpha 0
//        (TF(m) transparent) gives depth 1. With plane_highlight, the first
//        visible sample in the highlight slab wins: highlight colour, its depth.
//   MINIP as MIP with the minimum (the first along the ray): airways and
//        other dark structures in bright tissue (lung CT, usually with a
//        clip plane or a thin region). Computed as the MIP of the negated
//        values, one loop for both. Every sample is taken (no empty-space
//        skipping: a brick transparent under the function may hold the
//        minimum that makes the pixel transparent).
//   ISO  first sample at or above iso_value, refined by bisection between
//        it and the sample before (8 halvings) on the original texture;
//        shaded from a Sobel-style gradient (central differences smoothed
//        across) there; opaque; colour = TF colour at iso_value; depth of the
//        hit. A ray that starts inside the surface (camera inside, or a clip
//        plane through the object) hits at its start: a cap, lit as facing
//        the viewer (or by the clip plane's normal).
// MIP, MinIP and ISO samples lie at t = entry + (i + 0.5) * step (one sample per
// voxel from an axis-aligned face falls on voxel centres).
//
// Geometry: the volume's model space is the unit cube, placed in the world
// by Volume::modelToWorld(). Each fragment builds its eye ray from the
// camera (exactly Camera::rayDirection of the pixel centre, computed from the
// camera's frame rather than an inverted projection matrix, which keeps far
// and narrow cameras precise) and intersects it with the cube analytically
// (slab test in model space); the ray starts at the camera's near plane if
// that is later and ends at its far plane if that is earlier, so a camera
// inside the volume works. Clipping shortens the same interval analytically.
// Depth: the image's depthRange() = (near, far) are the distances from the
// eye to the front and back of the volume's bounding sphere (near at least
// the camera's near plane); depth = (distance - near) / (far - near), and
// below 1 for every hit. This set-up is volume/ray_setup.h and
// volume/ray_setup.glsl, shared with the MultiChannelRayCaster.
//
// GPU resources: the volume's texture comes from ctx.volumeTextures (one
// upload per volume, shared). From it a compute shader derives, once per
// volume, a packed RGBA texture that holds the value (A) and the world-space
// gradient direction times a confidence (RGB), so that each DVR sample is
// one volume fetch plus one transfer-function fetch: llvmpipe executes both
// sides of every branch, so an on-the-fly gradient would cost six more
// fetches per sample, visible or not. uint8 volumes pack into RGBA8 (the
// value's byte exact), others into RGBA16 (the normalised value). These
// derived textures live in ctx.volumeTextures next to the volume's own
// (VolumeTextures::derived): one per live volume, shared by every RayCaster
// that shows it, kept for all steps of a sequence (switching steps costs
// nothing) and dropped when the volume dies.
// Only shaded DVR (phong, tone) reads the packed texture; MIP, ISO and
// unshaded DVR sample the volume's own texture (an R8 fetch is cheaper than
// an RGBA8 one on llvmpipe, docs/performance.md), and the packing is done
// only for a volume that a shaded DVR shows.
//
// Empty-space skipping: VolumeTextures keeps each volume's BrickRanges (the
// value range of every 8^3 brick, data/brick_ranges.h); from them the
// RayCaster derives a small map (data/empty_space.h), per brick the distance
// to the nearest brick that must be sampled: DVR, bricks where the transfer
// function has any opacity; ISO, bricks that reach iso_value; MIP, for four
// levels of value, bricks above the level. Once per 8 samples a ray reads the
// map and leaps, in whole steps (so the samples it does take are the same),
// to where it leaves the cube of empty bricks around it; a MIP ray leaps
// only over bricks that cannot exceed its current maximum. The map is
// rebuilt (milliseconds: one pass over the bricks) when the volume, the
// transfer function (DVR) or the iso value (ISO) changes. Not with a MIP
// plane highlight (its first visible sample must be found wherever it is).
//
// The transfer function becomes a 4096-entry table read with GL_NEAREST:
// RGBA8 with sqrt(opacity per step) for DVR (the cheapest fetch; the square
// root keeps small opacities precise), RGBA32F for MIP and ISO (read once per
// pixel). It is rebuilt when the TF, the mode or (DVR) the sampling rate changes.
//
// Needs an OpenGL 4.5 context (ctx.gl); without one the status is the error
// "RayCaster needs an OpenGL context ...". A shader that fails to compile
// (e.g. an edited file in VOXFLOW_SHADER_DIR, read when the program is built)
// is the error status, naming the file and line. Render-state changes
// (mode, shading, clip_enabled, plane_highlight) rebuild the program
// (InvalidResources); every other property only re-renders (InvalidOutput).
// Performance and how to measure it: docs/performance.md, bench/.
//
// Under a deadline (EvaluationContext::deadline: the editor's frame budget)
// the picture is rendered in bands of rows, bottom up, as many per
// evaluation as the time left allows at the cost per pixel the last band
// measured; the outport keeps the previous picture until the last band is
// done, and a change in between starts the picture over. Each pixel's ray
// is the same either way, so the picture equals the one-draw render.
//
// Shader files: raycaster/raycaster.frag (the ray march, with the defines
// MODE_DVR|MODE_MIP|MODE_MINIP|MODE_ISO, SHADING_PHONG|SHADING_TONE|SHADING_NONE, CLIP,
// HIGHLIGHT, GEOMETRY, REGION), raycaster/shading.glsl (included),
// ray_setup.glsl (included: the eye ray), raycaster/pack_volume.glsl (the
// compute shader that packs the volume).
#include <cstdint>
#include <map>
#include <vector>
#include <memory>
#include <optional>
#include <utility>
#include <string>

#include "volume/auto_opacity.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/gl/framebuffer.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/texture.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/clip_plane_port.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

class RayCaster : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  RayCaster();
  ~RayCaster() override;

  // The derived (packed) textures made so far, for tests of caching.
  int packCount() const { return packs_; }
  // How many programs were built (a mode change builds one, a uniform change none).
  int programBuildCount() const { return programBuilds_; }
  // Empty-space maps built (per volume, transfer function, iso value).
  int emptySpaceBuildCount() const { return emptySpaceBuilds_; }
  // The share of bricks the last map lets a ray skip (MIP: at its lowest level).
  float skippableBrickFraction() const { return skippable_; }

  // Sort-last rendering (framework/voxflow/sortlast/): take only the samples
  // inside `modelBox` (lo, hi: part of the whole volume's unit cube), on the
  // whole volume's sample lattice, so that the pictures of the parts
  // composite (front to back, in visibility order) into the picture of the
  // whole. The input is the whole volume, or (`whole` given) a box cut out
  // of the volume `whole` describes (sortlast::cropBox) holding the region
  // and its ghost layers: then the rays, samples, step and depth range are
  // the whole's, as if it were drawn, and only the textures are the box's
  // (raycaster.frag, BRICK). Not a property: whoever splits the work sets
  // it; nullopt takes everything. Rebuilds the shader (REGION, BRICK).
  struct Lattice {                  // the whole volume a cut-out box is of:
    glm::mat4 modelToWorld{1.0f};  // its placement
    glm::ivec3 dims{1};            // and its grid
    bool operator==(const Lattice&) const = default;
  };
  void setRegion(std::optional<std::pair<glm::vec3, glm::vec3>> modelBox, std::optional<Lattice> whole = std::nullopt);
  // With a region in MIP mode: each pixel's maximum (raw sample units, rows
  // top to bottom, minus infinity where the region took no sample) of the
  // last picture, the key that MIP pictures of regions composite by. In
  // MinIP mode the maximum of the negated raw values (minus the minimum),
  // so that MinIP pictures composite by the same maximum.
  const std::vector<float>& regionKeys() const { return regionKeys_; }
  // Whether the mode gives regionKeys (mip, minip).
  bool hasRegionKeys() const;

  // The pieces of a ray's setup shared by the shader and the tests (they
  // are ray_setup.h's, which the MultiChannelRayCaster uses too).
  // (near, far) distances from `camera`'s eye to the bounding sphere of
  // `modelToWorld`'s unit cube, near >= camera.nearPlane, far > near.
  static glm::vec2 depthRange(const Camera& camera, const glm::mat4& modelToWorld);
  // World distance between samples: the smallest voxel side / rate.
  static float stepLength(const glm::mat4& modelToWorld, glm::ivec3 dims, float samplingRate);

 protected:
  void initializeResources(EvaluationContext& ctx) override;
  void process(EvaluationContext& ctx) override;

 private:
  const gl::Texture& packedTexture(EvaluationContext& ctx, const std::shared_ptr<const Volume>& volume);
  void updateTransferTexture(float samplingRate, const TransferFunction& tf);
  void updateEmptySpace(EvaluationContext& ctx, const std::shared_ptr<const Volume>& volume);
  glm::vec2 bindGeometry(const Image& geometry, glm::vec2 volumeRange);
  // With a deadline (the editor's frame budget): renders bands of rows into
  // target_ until the picture is done (true) or the deadline has passed
  // (false, continueLater: the next run goes on where this one stopped).
  bool renderBands(const EvaluationContext& ctx, glm::ivec2 size);

  VolumeInport volumeIn_{"volume", "The volume to render"};
  // Geometry and shared plane (see the header comment); their pieces of the
  // shader are under #if defined(GEOMETRY) and CLIP.
  ImageInport geometryIn_{"geometry", "Opaque geometry that stops the rays (optional)", true};
  ClipPlaneInport clipIn_{"clip", "A shared clipping plane (optional; overrides clip_plane)", true};
  ImageOutport imageOut_{"image", "Premultiplied colour and linear depth"};

  OptionProperty mode_{"mode", "Mode",
                       {{"dvr", "Direct volume rendering"}, {"mip", "Maximum intensity projection"},
                        {"minip", "Minimum intensity projection"}, {"iso", "Isosurface"}},
                       "dvr", InvalidationLevel::InvalidResources};
  TransferFunctionProperty transferFunction_{"transfer_function", "Transfer function",
                                             TransferFunction::preset("phantom")};
  FloatProperty samplingRate_{"sampling_rate", "Sampling rate (samples per voxel)", 2.0f, 0.1f, 16.0f};
  FloatProperty isoValue_{"iso_value", "Iso value", 0.5f, 0.0f, 1.0f};
  OptionProperty shading_{"shading", "Shading",
                          {{"phong", "Phong"}, {"tone", "Tone (cool to warm)"}, {"none", "None"}},
                          "phong", InvalidationLevel::InvalidResources};
  CameraProperty camera_{"camera", "Camera", Camera{}};
  FloatProperty dvrDepthThreshold_{"dvr_depth_threshold", "DVR depth at opacity", 0.5f, 0.0f, 1.0f};
  FloatProperty earlyTermination_{"early_termination", "Early ray termination opacity", 0.99f, 0.5f, 1.0f};
  BoolProperty clipEnabled_{"clip_enabled", "Clip", false, InvalidationLevel::InvalidResources};
  Vec4Property clipPlane_{"clip_plane", "Clip plane (normal, offset)", {1.0f, 0.0f, 0.0f, 0.0f},
                          {-1e6f, -1e6f, -1e6f, -1e6f}, {1e6f, 1e6f, 1e6f, 1e6f}};
  BoolProperty planeHighlight_{"plane_highlight", "Highlight the clip plane", false,
                               InvalidationLevel::InvalidResources};
  FloatProperty planeHighlightThickness_{"plane_highlight_thickness", "Highlight thickness (mm)", 1.5f, 0.01f,
                                         100.0f};
  ColorProperty planeHighlightColor_{"plane_highlight_color", "Highlight colour", glm::vec4(1.0f, 0.0f, 0.0f, 1.0f)};
  BoolProperty skipEmptySpace_{"skip_empty_space", "Skip empty space", true, InvalidationLevel::InvalidResources};
  AutoOpacity autoOpacity_;
  // This run's iso value: iso_value, or the automatic threshold in iso mode.
  float iso_ = 0.5f;

  // Banded rendering under a deadline: rows done of the current picture,
  // the last band's rows and its measured cost per pixel.
  int rowsDone_ = 0;
  int lastBandRows_ = 0;
  double nsPerPixel_ = 0.0;

  // GL state, made in initializeResources.
  std::unique_ptr<gl::FullscreenPass> pass_;
  gl::Program program_;
  gl::Program packProgram8_;
  gl::Program packProgram16_;
  std::unique_ptr<gl::RenderTarget> target_;
  gl::Texture transferTexture_;
  float transferSamplingRate_ = 0.0f;  // of the DVR table in transferTexture_
  TransferFunction tableFunction_;     // ... and the function it holds
  int packs_ = 0;
  int programBuilds_ = 0;
  bool programClips_ = false;     // the program was built with CLIP
  bool programGeometry_ = false;  // ... with GEOMETRY
  bool programPacked_ = false;    // ... with PACKED
  bool programSkips_ = false;     // ... with SKIP
  std::optional<std::pair<glm::vec3, glm::vec3>> region_;  // setRegion
  std::optional<Lattice> lattice_;
  // Region + MIP: the target's two textures and the key, drawn at once.
  gl::Texture keyTexture_;
  gl::Framebuffer keyFramebuffer_;
  glm::ivec2 keySize_{0};
  std::vector<float> regionKeys_;
  // The DVR table's opacity bytes (for the empty-space map) and a counter
  // that changes whenever the table is rebuilt.
  std::vector<std::uint8_t> tableAlpha_;
  std::uint64_t tableVersion_ = 0;
  // The empty-space map and what it was built for.
  gl::Texture emptySpace_;
  std::weak_ptr<const Volume> emptySpaceVolume_;
  std::uint64_t emptySpaceTable_ = 0;
  float emptySpaceIso_ = 0.0f;
  glm::vec4 mipLevels_{0.0f};
  int emptySpaceBuilds_ = 0;
  float skippable_ = 0.0f;
  gl::Texture geometryColor_;
  gl::Texture geometryDepth_;
};

}  // namespace voxflow
