#pragma once
// MotionEdges: the whole motion-edge pattern of the paper (§3, Fig. 1 left,
// Fig. 4 left) in one processor: the current time step rendered (DVR,
// isosurface or MIP through the RayCaster, or a slice through the
// SliceRenderer), enriched with the edges of N preceding and M succeeding
// steps, cold colours for the preceding and warm for the succeeding, older
// steps thinner, composed by blending or by masking with the background.
//
// Design: MotionEdges owns an internal Network of the very atomic
// processors a user would wire by hand (the fig1-motion-edges workspace
// wires them so), and evaluates it with its own Evaluator:
//
//   sequence -> select_<o> (TimeStepSelector, offset o, current shared)
//            -> render_<o> (RayCaster or SliceRenderer)
//            -> edges_<o>  (EdgeDetect; o != 0)
//            -> stack_<o>  (Compositor blend: nearer in time on top)
//            -> compose    (Compositor mask or blend with render_0) -> out
//
// for o = -N..M. Nothing is duplicated: the ray casting is the RayCaster's,
// the edges are EdgeDetect's. Before each run MotionEdges copies its
// properties to the internal processors; a property only changes (and so
// only invalidates) where its value really differs, so the internal
// evaluator re-runs exactly what changed: a new edge colour re-runs only
// the EdgeDetects and compositors, not the ray casters; a new current
// time re-renders the steps. N, M and the renderer rebuild the internal
// network. Its result is pixel for pixel that of the hand-wired network
// (tests/gl/test_motion_edges.cpp checks this).
//
// Inport:  sequence (VolumeSequence)
// Outport: image (Image)  at the requested size (the canvas's)
// Properties:
//   current, boundary (clamp|wrap)           as TimeStepSelector
//   preceding (N, 0..8, 3), succeeding (M, 0..8, 3)
//   renderer      raycaster | slice
//   mode, transfer_function, sampling_rate, iso_value, shading, camera
//                 passed to the RayCasters (same ids and defaults)
//   slice_axis, slice_position, slice_region passed to the SliceRenderers
//                                            (axis, position, region)
//   kernel, channel, threshold               passed to the EdgeDetects
//   cold_ramp, warm_ramp                     colour ramps (motion_colors.h)
//   thickness (px of t±1), thickness_falloff (per step, preceding),
//   falloff_succeeding (bool)
//   compose       mask (default: the current rendering unchanged, edges
//                 only on its background) | blend (edges over it)
//   coverage, background_color, tolerance    as Compositor (for mask)
#include <memory>

#include "motion_edges/motion_colors.h"
#include "voxflow/bool_property.h"
#include "voxflow/camera_property.h"
#include "voxflow/color_property.h"
#include "voxflow/evaluator.h"
#include "voxflow/network.h"
#include "voxflow/numeric_property.h"
#include "voxflow/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_sequence_port.h"
#include "voxflow/processor.h"
#include "voxflow/transfer_function_property.h"

namespace voxflow {

class MotionEdges : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  MotionEdges();
  ~MotionEdges() override;

  // The internal network (null before the first run), for tests and the
  // editor's curiosity; ids as in the diagram above ("render_m1", "edges_p2").
  const Network* internalNetwork() const { return net_.get(); }
  // How often the internal network was (re)built.
  int buildCount() const { return builds_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  std::string structureKey() const;
  void build();
  void sync();

  VolumeSequenceInport in_{"sequence", "The time steps"};
  ImageOutport out_{"image", "The current step with the edges of the preceding and succeeding steps"};

  IntProperty current_{"current", "Current step", 0, 0, 4095};
  OptionProperty boundary_{"boundary", "At the ends", {{"clamp", "Clamp to the first/last step"}, {"wrap", "Wrap around"}},
                           "clamp"};
  IntProperty preceding_{"preceding", "Preceding steps (N)", 3, 0, 8};
  IntProperty succeeding_{"succeeding", "Succeeding steps (M)", 3, 0, 8};
  OptionProperty renderer_{"renderer", "Renderer", {{"raycaster", "Ray caster (3D)"}, {"slice", "Slice (2D)"}},
                           "raycaster"};
  OptionProperty mode_{"mode", "Mode",
                       {{"dvr", "Direct volume rendering"}, {"mip", "Maximum intensity projection"}, {"iso", "Isosurface"}},
                       "dvr"};
  TransferFunctionProperty transferFunction_{"transfer_function", "Transfer function", TransferFunction::preset("phantom")};
  FloatProperty samplingRate_{"sampling_rate", "Sampling rate (samples per voxel)", 2.0f, 0.1f, 16.0f};
  FloatProperty isoValue_{"iso_value", "Iso value", 0.5f, 0.0f, 1.0f};
  OptionProperty shading_{"shading", "Shading", {{"phong", "Phong"}, {"tone", "Tone (cool to warm)"}, {"none", "None"}},
                          "phong"};
  CameraProperty camera_{"camera", "Camera", Camera{}};
  OptionProperty sliceAxis_{"slice_axis", "Slice axis",
                            {{"axial", "Axial (constant z)"}, {"coronal", "Coronal (constant y)"},
                             {"sagittal", "Sagittal (constant x)"}},
                            "axial"};
  FloatProperty slicePosition_{"slice_position", "Slice position", 0.5f, 0.0f, 1.0f};
  Vec4Property sliceRegion_{"slice_region", "Slice region (u0, v0, u1, v1)", {0.0f, 0.0f, 1.0f, 1.0f}, glm::vec4(0.0f),
                            glm::vec4(1.0f)};
  OptionProperty kernel_{"kernel", "Edge kernel", {{"sobel", "Sobel"}, {"scharr", "Scharr"}, {"prewitt", "Prewitt"}},
                         "sobel"};
  OptionProperty channel_{"channel", "Edge channel",
                          {{"luminance", "Luminance"}, {"alpha", "Alpha (silhouette)"}, {"depth", "Depth"}}, "alpha"};
  FloatProperty threshold_{"threshold", "Edge threshold (gradient length)", 0.1f, 0.0f, 4.0f};
  TransferFunctionProperty coldRamp_{"cold_ramp", "Cold ramp (preceding)", motion::defaultColdRamp()};
  TransferFunctionProperty warmRamp_{"warm_ramp", "Warm ramp (succeeding)", motion::defaultWarmRamp()};
  FloatProperty thickness_{"thickness", "Edge thickness of t±1 (px)", 3.0f, 1.0f, 32.0f};
  FloatProperty falloff_{"thickness_falloff", "Thickness falloff per step", 0.7f, 0.1f, 1.0f};
  BoolProperty falloffSucceeding_{"falloff_succeeding", "Falloff for succeeding steps too", false};
  OptionProperty compose_{"compose", "Compose",
                          {{"mask", "Mask by the background colour"}, {"blend", "Blend (edges over the rendering)"}},
                          "mask"};
  OptionProperty coverage_{"coverage", "Background test",
                           {{"background_color", "Differs from the background colour"}, {"alpha", "Alpha above tolerance"}},
                           "background_color"};
  ColorProperty background_{"background_color", "Background colour", glm::vec4(0.0f)};
  FloatProperty tolerance_{"tolerance", "Tolerance", 0.01f, 0.0f, 1.0f};

  std::unique_ptr<Network> net_;
  std::unique_ptr<Evaluator> evaluator_;
  std::string builtKey_;
  int builds_ = 0;
};

}  // namespace voxflow
