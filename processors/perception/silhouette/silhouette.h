#pragma once
// Silhouette: the outline of rendered geometry, as an overlay (the body's
// silhouette of the paper's Fig. 5, drawn as in medical illustrations).
//
// An edge pixel is a covered pixel (alpha > 0.5) next to (4-neighbourhood)
//   - an uncovered one: the outline against the background; or
//   - a covered one more than depth_threshold mm farther away (world depth,
//     Image::worldDepth): an occluding contour inside the picture; or, with
//     crease_threshold > 0,
//   - a kink of the surface: the second difference of the world depth
//     across the pixel (d[-1] - 2 d[0] + d[+1], in mm) exceeds
//     crease_threshold: where the surface normal jumps (a crease), found
//     from the depth alone.
// The edge pixels are dilated to `thickness` pixels (coverage
// clamp(thickness/2 + 0.5 - distance, 0, 1), as EdgeDetect does).
//
// Inport:  image (Image)  a GeometryRenderer's (or a RayCaster's) image
// Outport: image (Image)  `color` times the coverage, premultiplied, over
//          transparent; depth: the nearest input depth within the line's
//          reach (so the outline takes part in depth tests), 1 elsewhere;
//          the input's depth range. Compose it over a picture with a
//          Compositor (blend).
// Properties: color (default black), thickness (px, 1..32, default 2),
//   depth_threshold (mm, default 10), crease_threshold (mm, default 0: off).
// CPU, exact per-pixel rules; re-runs on any change.
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

struct SilhouetteRule {
  float depthThreshold = 10.0f;  // mm
  float creaseThreshold = 0.0f;  // mm, 0: off
  float thickness = 2.0f;        // px
  glm::vec4 color{0.0f, 0.0f, 0.0f, 1.0f};
};

Image silhouette(const Image& in, const SilhouetteRule& rule);

class Silhouette : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  Silhouette();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport in_{"image", "The rendered geometry"};
  ImageOutport out_{"image", "The outline, over transparent"};
  ColorProperty color_{"color", "Colour", glm::vec4(0.0f, 0.0f, 0.0f, 1.0f)};
  FloatProperty thickness_{"thickness", "Thickness (px)", 2.0f, 1.0f, 32.0f};
  FloatProperty depthThreshold_{"depth_threshold", "Depth jump (mm)", 10.0f, 0.0f, 1e6f};
  FloatProperty creaseThreshold_{"crease_threshold", "Crease (mm, 0 = off)", 0.0f, 0.0f, 1e6f};
};

}  // namespace voxflow
