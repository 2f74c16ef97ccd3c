#pragma once
// DepthDarkening: unsharp masking of the depth buffer (Luft, Colditz and
// Deussen, "Image Enhancement by Unsharp Masking the Depth Buffer", SIGGRAPH
// 2006). The difference between the blurred and the original depth,
//   dD = G_sigma * D - D,
// is negative where a pixel lies behind its neighbourhood: just outside the
// silhouette of a nearer structure, and in the creases between vessels.
// Darkening there by strength * dD makes overlapping structures separate in
// depth without changing the rendering anywhere else, which a plain
// ray-cast image of a vessel tree lacks.
//
// Depth is the Image's normalised linear depth (0 near, 1 far, 1.0 where
// nothing was hit); background pixels count as depth 1 in the blur, so the
// halo behind an object's silhouette is where the darkening is strongest.
//
// Inports:    image (Image)
// Outports:   image (Image)  colour * (1 - strength * max(-dD, 0)), clamped at 0;
//                            with `halo`, uncovered pixels get a black shadow of
//                            alpha strength * max(-dD, 0) instead. Depth passes through.
// Properties: sigma    (float 1..32 px, the blur's standard deviation; default 6)
//             strength (float 0..50, lambda of the paper; default 8)
//             halo     (bool: also darken the background around objects; default on)
// Re-runs when the input or a property changes. CPU only (no GL).
#include <vector>

#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace depth_darkening {

// G_sigma * depth - depth per pixel (row-major, width * height), with a
// separable Gaussian truncated at 3 sigma and clamped borders.
std::vector<float> depthDifference(const voxflow::Image& image, float sigma);

class DepthDarkening : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  DepthDarkening();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::ImageInport in_{"image", "A rendering with depth"};
  voxflow::ImageOutport out_{"image", "The rendering, darkened where it lies behind its surroundings"};
  voxflow::FloatProperty sigma_{"sigma", "Sigma (px)", 6.0f, 1.0f, 32.0f};
  voxflow::FloatProperty strength_{"strength", "Strength", 8.0f, 0.0f, 50.0f};
  voxflow::BoolProperty halo_{"halo", "Halo on background", true};
};

}  // namespace depth_darkening
