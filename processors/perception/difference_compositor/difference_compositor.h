#pragma once
// DifferenceCompositor: the paper's colour coding of the differences
// between two time steps (§3, Fig. 1 right, Fig. 4 right; Voreen's Combine
// "show differences"). Each pixel falls in one of four disjoint sets:
//
//   current only     covered in `current`, not in `succeeding`:
//                    brightness(current) * current_color
//   succeeding only  covered in `succeeding` only:
//                    brightness(succeeding) * succeeding_color
//   intersection     covered in both: the chosen image's pixel as is
//   neither          the current image's pixel (its background) as is
//
// "Covered" differs from the background colour by more than the tolerance
// (or, with coverage = alpha, has alpha above it). Brightness is the Rec. 709
// luminance of the straight colour; the coloured pixel keeps the source's
// alpha (times the colour's), so the transfer function's alpha still shows:
//   out = (color.rgb * color.a * luminance(src.rgb_premultiplied), color.a * src.a)
// i.e. premultiplied, the straight colour color.rgb * brightness.
//
// Inports:  current (Image), succeeding (Image)
// Outport:  image (Image)
// Properties:
//   current_color        straight RGBA, default red (1,0,0,1)
//   succeeding_color     straight RGBA, default green (0,1,0,1)
//   intersection_shows   current | succeeding (default current)
//   coverage             background_color | alpha
//   background_color     straight RGBA, default (0,0,0,0)
//   tolerance            0..1, default 0.01
#include "voxflow/image/image_rules.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

struct DifferenceSettings {
  glm::vec4 currentColor{1, 0, 0, 1};
  glm::vec4 succeedingColor{0, 1, 0, 1};
  bool intersectionShowsCurrent = true;
  image_rules::CoverageRule coverage;
};

enum class DifferenceSet { Neither, CurrentOnly, SucceedingOnly, Both };

// The set a pixel pair falls into.
DifferenceSet classifyDifference(const glm::vec4& current, const glm::vec4& succeeding,
                                 const image_rules::CoverageRule& coverage);
// A source pixel (premultiplied) shown by its brightness times `color` (straight).
glm::vec4 tintByBrightness(const glm::vec4& source, const glm::vec4& color);

Image differenceImage(const Image& current, const Image& succeeding, const DifferenceSettings& settings);

class DifferenceCompositor : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  DifferenceCompositor();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport current_{"current", "Rendering of the current time step"};
  ImageInport succeeding_{"succeeding", "Rendering of the succeeding time step"};
  ImageOutport out_{"image", "Current only, succeeding only and intersection, colour coded"};
  ColorProperty currentColor_{"current_color", "Current-only colour", glm::vec4(1, 0, 0, 1)};
  ColorProperty succeedingColor_{"succeeding_color", "Succeeding-only colour", glm::vec4(0, 1, 0, 1)};
  OptionProperty intersection_{"intersection_shows", "Intersection shows",
                               {{"current", "Current image"}, {"succeeding", "Succeeding image"}}, "current"};
  OptionProperty coverage_{"coverage", "Covered means",
                           {{"background_color", "Differs from the background colour"}, {"alpha", "Alpha above tolerance"}},
                           "background_color"};
  ColorProperty background_{"background_color", "Background colour", glm::vec4(0.0f)};
  FloatProperty tolerance_{"tolerance", "Tolerance", 0.01f, 0.0f, 1.0f};
};

}  // namespace voxflow
