#pragma once
// Compositor: combines two images per pixel (the final step of the paper's
// motion-edge technique, §3: "blending the images or masking them by
// considering the background color").
//
// Inports:  a (Image), b (Image)
// Outport:  image (Image)  the size of the larger input; depth range spans both
// Properties:
//   mode              blend       a over b (premultiplied alpha: a + b (1 - a.alpha));
//                                 depth is the nearer of the two
//                     mask        a where a is covered, b's pixel only where a
//                                 shows the background ("masking by the
//                                 background colour"): a's covered pixels
//                                 are passed through unchanged, bit for bit
//                     depth_test  the nearer pixel over the farther (a wins ties)
//   coverage          background_color | alpha: what "a shows the background"
//                     means for mask (see image_rules.h)
//   background_color  straight RGBA, default transparent (0,0,0,0)
//   tolerance         0..1, default 0.01
//
// CPU; exact per-pixel rules. The same function serves MotionEdges.
#include "voxflow/image/image_rules.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

enum class CompositeMode { Blend, Mask, DepthTest };

Image compositeImages(const Image& a, const Image& b, CompositeMode mode,
                      const image_rules::CoverageRule& coverage = {});

class Compositor : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  Compositor();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport a_{"a", "First image (on top for blend; the masking image for mask)"};
  ImageInport b_{"b", "Second image (underneath; shown where a is background for mask)"};
  ImageOutport out_{"image", "The composed image"};
  OptionProperty mode_{"mode", "Mode",
                       {{"blend", "Blend (a over b)"},
                        {"mask", "Mask by background colour (b only where a is background)"},
                        {"depth_test", "Depth test (nearer over farther)"}},
                       "blend"};
  OptionProperty coverage_{"coverage", "Background test",
                           {{"background_color", "Differs from the background colour"}, {"alpha", "Alpha above tolerance"}},
                           "background_color"};
  ColorProperty background_{"background_color", "Background colour", glm::vec4(0.0f)};
  FloatProperty tolerance_{"tolerance", "Tolerance", 0.01f, 0.0f, 1.0f};
};

}  // namespace voxflow
