#pragma once
// MotionEdges: the whole motion-edge pattern of the paper (§3, Fig. 1 left,
// Fig. 4 left) in one processor: the current time step rendered (DVR,
// isosurface or MIP through the RayCaster, or a slice through the
// SliceRenderer), enriched with the edges of N preceding and M succeeding
// steps, cold colours for the preceding and warm for the succeeding, older
// steps thinner, composed by blending or by masking with the background.
//
// Design: MotionEdges is a composite processor (voxflow/composite_processor.h):
// its inside is a network of the very atomic processors a user would wire
// by hand (the fig1-motion-edges workspace wires them so):
//
//   sequence -> select_<o> (TimeStepSelector, offset o)
//            -> render_<o> (RayCaster, or slice_<o>: SliceRenderer)
//            -> edges_<o>  (EdgeDetect; o != 0)
//            -> stack_<o>  (Compositor blend: nearer in time on top)
//            -> compose    (Compositor mask or blend with the current step) -> image
//
// for o = -N..M. select_0, render_0 and slice_0 always exist, and their
// properties ARE MotionEdges' renderer and time properties (exposed, not
// copied; saved once): every property of the RayCaster (clipping and plane
// highlight included) and of the SliceRenderer, and the selector's current
// and boundary. Inner links carry them to the renderers and selectors of
// the other offsets. MotionEdges' own properties are the structure (N, M,
// renderer: changing one rebuilds the offset branches), the edge look (set
// on the inner EdgeDetects when it changes) and the composition. Only what
// changed re-runs inside: a new edge colour re-runs the EdgeDetects and
// compositors, not the ray casters; a new current step re-renders the
// steps. Its result is pixel for pixel that of the hand-wired network
// (tests/gl/test_motion_edges.cpp checks this).
//
// Inports: sequence (VolumeSequence)
//          clip (ClipPlane, optional)  a shared clipping plane (a
//                          ClippingPlane) for every step's RayCaster: the
//                          current rendering and the edges of the other
//                          steps are cut by the same plane (Fig. 5)
//          geometry (Image, optional)  opaque geometry in the same camera
//                          (a GeometryRenderer's image) for the current
//                          step's RayCaster only: it stops its rays and, in
//                          mask mode, masks the edges where it is in front
// Outport: image (Image)  at the requested size (the canvas's)
// Properties:
//   current, boundary          select_0's (TimeStepSelector); current offers
//                              itself as the network's time
//   preceding (N, 0..8, 3), succeeding (M, 0..8, 3)
//   renderer                   raycaster | slice
//   mode, transfer_function, opacity, opacity_percentile (auto_opacity.h),
//   sampling_rate, iso_value, shading, camera,
//   dvr_depth_threshold, early_termination, clip_enabled, clip_plane,
//   plane_highlight, plane_highlight_thickness, plane_highlight_color,
//   skip_empty_space           render_0's (RayCaster)
//   axis, slice, position, interpolation, keep_aspect, region
//                              slice_0's (SliceRenderer; it takes
//                              transfer_function and opacity from render_0)
//   kernel, channel, threshold, smoothing, min_length   the EdgeDetects'
//   edge_region   the EdgeDetects' region: edges only inside this rectangle
//                 (fractions of the image, top-left origin). Ctrl + left
//                 drag on the canvas draws it, Ctrl + click clears it; the
//                 picture shows it as a thin grey frame, so a still says
//                 where edges were looked for.
//   cold_ramp, warm_ramp       colour ramps (motion_colors.h)
//   thickness (px of t±1), thickness_falloff (per step, preceding),
//   falloff_succeeding (bool)
//   compose       mask (default: the current rendering unchanged, edges
//                 only on its background) | blend (edges over it)
//   coverage, background_color, tolerance    as Compositor (for mask)
#include <memory>

#include "perception/motion_colors.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/composite/composite_processor.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

class MotionEdges : public CompositeProcessor {
 public:
  static const ProcessorInfo processorInfo;
  MotionEdges();
  ~MotionEdges() override;

  // The inside, ids as in the diagram above ("render_m1", "edges_p2").
  const Network* internalNetwork() const { return &inner(); }
  // How often the offset branches were (re)built.
  int buildCount() const { return builds_; }

 protected:
  void process(EvaluationContext& ctx) override;
  void handleEvent(Event& event) override;

 private:
  void buildBranches();
  void applyEdgeLook();
  void applyComposition();
  void frameEdgeRegion();
  Processor& currentRenderer() const;

  IntProperty preceding_{"preceding", "Preceding steps (N)", 3, 0, 8};
  IntProperty succeeding_{"succeeding", "Succeeding steps (M)", 3, 0, 8};
  OptionProperty renderer_{"renderer", "Renderer", {{"raycaster", "Ray caster (3D)"}, {"slice", "Slice (2D)"}},
                           "raycaster"};
  OptionProperty kernel_{"kernel", "Edge kernel", {{"sobel", "Sobel"}, {"scharr", "Scharr"}, {"prewitt", "Prewitt"}},
                         "sobel"};
  OptionProperty channel_{"channel", "Edge channel",
                          {{"luminance", "Luminance"}, {"alpha", "Alpha (silhouette)"}, {"depth", "Depth"}}, "alpha"};
  FloatProperty threshold_{"threshold", "Edge threshold (gradient length)", 0.1f, 0.0f, 4.0f};
  FloatProperty smoothing_{"smoothing", "Edge pre-filter: Gaussian sigma (px)", 0.0f, 0.0f, 8.0f};
  IntProperty minLength_{"min_length", "Shortest edge fragment kept (px)", 0, 0, 4096};
  Vec4Property edgeRegion_{"edge_region", "Edge region (x0, y0, x1, y1)", {0.0f, 0.0f, 1.0f, 1.0f},
                           glm::vec4(0.0f), glm::vec4(1.0f)};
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

  std::vector<int> offsets_;  // of the built branches, in composition order
  int builds_ = 0;
  bool drawingRegion_ = false;
  glm::vec2 regionStart_{0.0f};                 // where the Ctrl drag began, fractions of the view
  std::shared_ptr<const void> framedImage_;     // the last output that got the region's frame
};

}  // namespace voxflow
