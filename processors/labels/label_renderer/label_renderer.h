#pragma once
// LabelRenderer: renders a label map (a segmentation) in the RayCaster's
// world: each pixel shows the label of the voxels its ray crosses, in the
// label's table colour, never a blend of two labels' values (the label
// values are categories: label 1 next to 3 is not 2). Crisp (the voxels as
// they are) or smooth (a sub-voxel surface per label, with normals).
//
// A label map of several layers (overlapping segments, label_table.h; up
// to 4) is drawn with every layer at once: each layer's runs of a label
// (crisp) or its surfaces (smooth, a surface per layer from that layer's
// own occupancies) are composited as the ray enters them, nearest first, so
// an organ drawn at half opacity shows the tumour inside it.
//
// Inports:
//   volume (Volume)  a label map (Volume::labels() set); anything else is the
//                    error status
// Outports:
//   image (Image)    premultiplied RGBA + linear normalised depth, as the
//                    RayCaster's (the same camera, depth range and size
//                    rules), so that it composites with the RayCaster, the
//                    GeometryRenderer and the depth techniques downstream.
//                    Background: colour (0,0,0,0), depth exactly 1.
//
// Properties:
//   camera           CameraProperty, default Camera{} (the RayCaster's); the
//                    canvas's mouse drives its trackball
//   label_settings   per-label visible, opacity, highlight and colour
//                    (voxflow/properties/label_settings_property.h); lists
//                    the volume's labels for the editor
//   shading          option phong | none, default phong: headlight Phong
//                    (the RayCaster's) with the normal of the label's voxels
//                    around the hit (the Sobel gradient of "is this label"
//                    over 3x3x3 voxels: smooth light on curved organs, the
//                    colour itself still the voxel's label), or the entered
//                    voxel face where that gradient does not face the
//                    viewer. With none, every covered pixel is exactly the
//                    table colour (times opacity over what is behind it).
//   surface          option crisp | smooth, default crisp. crisp: the voxel
//                    walk below. smooth: the ray samples every
//                    1/sampling_rate of the smallest voxel side; at each
//                    sample the label that wins is the one with the largest
//                    trilinear weight among the 8 voxels around it (its
//                    interpolated indicator), so the boundary between
//                    labels is the smooth surface where the winner changes,
//                    found by bisection between samples, and lit by the
//                    gradient of the label's indicator. Still no blended
//                    label: only where each label ends is interpolated.
//                    A label thinner than a step can be missed. Rebuilds
//                    the shader.
//   sampling_rate    float 0.5..8, default 2 (smooth only): samples per voxel
//   context_opacity  float 0..1, default 0.15: while any label is
//                    highlighted, the others are drawn at this fraction of
//                    their opacity, so the highlighted ones show through them
//   early_termination float 0.5..1, default 0.99: a ray stops when its
//                    accumulated opacity reaches this
//   skip_empty_space bool, default true (crisp only): the walk leaps over
//                    bricks of 8^3 voxels that hold no label drawn (a byte
//                    per brick, made with the styles), to the voxel past the
//                    brick's exit face; the walk's picture but for rays that
//                    graze a voxel edge
//
// Algorithm: the ray is built exactly as the RayCaster builds it (camera
// frame, slab test against the unit cube, near and far plane; the depth
// range is RayCaster::depthRange) and walks the voxel grid cell by cell
// (Amanatides and Woo's traversal), so it visits every voxel it crosses and
// no sample falls between two voxels: the picture has no "wood grain" and
// no label is missed however thin. Each time the ray enters a run of voxels
// of a new label whose opacity is above 0, that label's colour is composited
// front to back with its opacity (a label is a surface, not a fog: its
// opacity does not depend on how far the ray travels through it). The depth
// is where the first drawn label is entered.
//
// The label colours live in a small 2D texture (256 values per row), read
// with texelFetch; a change of label_settings re-uploads only that. A map
// with a value beyond 2^22 - 1 (or one needing more rows than a texture
// holds) is drawn through a copy whose voxels are their values' ranks
// (label_ranks.h: made once per volume), so any 32-bit label keeps its own
// colour. Needs an
// OpenGL 4.5 context; without one the status is the error "LabelRenderer
// needs an OpenGL context ...".
#include <memory>

#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/texture.h"
#include "voxflow/graph/processor.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "labels/label_ranks.h"
#include "labels/label_styles.h"

namespace voxflow {

class LabelRenderer : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelRenderer();
  ~LabelRenderer() override;

  // The styles the last picture used (for tests and the legend).
  const LabelStyles& styles() const { return styles_; }
  // Whether the last picture was drawn through the map's ranks (label_ranks.h; for tests).
  bool drawsThroughRanks() const { return drawsRanks_; }

 protected:
  void initializeResources(EvaluationContext& ctx) override;
  void process(EvaluationContext& ctx) override;

 private:
  void updateStyles(const std::shared_ptr<const Volume>& volume);
  void updateOccupancy(const std::shared_ptr<const Volume>& volume);

  VolumeInport volumeIn_{"volume", "The label map to render"};
  ImageOutport imageOut_{"image", "Premultiplied colour and linear depth"};
  CameraProperty camera_{"camera", "Camera", Camera{}};
  LabelSettingsProperty labelSettings_{"label_settings", "Label settings"};
  OptionProperty shading_{"shading", "Shading", {{"phong", "Phong (voxel faces)"}, {"none", "None (table colours)"}},
                          "phong", InvalidationLevel::InvalidResources};
  OptionProperty surface_{"surface", "Surface", {{"crisp", "Crisp (voxels)"}, {"smooth", "Smooth (sub-voxel)"}},
                          "crisp", InvalidationLevel::InvalidResources};
  FloatProperty samplingRate_{"sampling_rate", "Sampling rate (smooth; samples per voxel)", 2.0f, 0.5f, 8.0f};
  FloatProperty contextOpacity_{"context_opacity", "Opacity of the others while highlighting", 0.15f, 0.0f, 1.0f};
  FloatProperty earlyTermination_{"early_termination", "Early ray termination opacity", 0.99f, 0.5f, 1.0f};
  BoolProperty skipEmptySpace_{"skip_empty_space", "Skip empty space (crisp)", true,
                               InvalidationLevel::InvalidResources};

  std::unique_ptr<gl::FullscreenPass> pass_;
  gl::Program program_;
  std::unique_ptr<gl::RenderTarget> target_;
  gl::Texture styleTexture_;
  // Crisp with skip_empty_space: per brick of 8^3 voxels, whether any
  // voxel in it has a label drawn; made for occupancyVolume_ with the
  // labels drawn then (occupancyDrawn_, by value).
  gl::Texture occupancy_;
  std::weak_ptr<const Volume> occupancyVolume_;
  std::vector<std::vector<bool>> occupancyDrawn_;
  std::vector<std::vector<bool>> drawn_;  // by layer, then value: whether the styles draw it (opacity above 0)
  int rowsPerLayer_ = 1;                  // of styleTexture_
  int programLayers_ = 1;                 // the LAYERS program_ was built for
  // What styleTexture_ holds: for this volume, settings and context opacity.
  std::weak_ptr<const Volume> stylesVolume_;
  LabelSettings stylesSettings_;
  float stylesContext_ = -1.0f;
  std::shared_ptr<const LabelTable> present_;  // the volume's labels (LabelStyles::presentLabels)
  LabelStyles styles_;
  // A map whose values the style texture cannot index directly (one beyond
  // 2^22 - 1, or more rows than a texture holds) is drawn through its ranks
  // (label_ranks.h), made once for rankedFrom_; drawsRanks_ says whether
  // the last styles did.
  RankedLabels ranked_;
  std::weak_ptr<const Volume> rankedFrom_;
  bool drawsRanks_ = false;
  std::uint32_t styleMax_ = 0;  // the largest index styleTexture_ holds: a value, or a rank
};

}  // namespace voxflow
