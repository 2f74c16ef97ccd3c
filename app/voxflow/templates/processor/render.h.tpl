#pragma once
// @NAME@: renders a volume as its maximum intensity along the view axis
// (orthographic, looking along -z in model space), drawn in a colour.
// One fragment shader (@SNAKE@.frag) marches each pixel's ray.
//
// Inports:    volume (Volume)
// Outports:   image (Image)  premultiplied colour = colour * maximum,
//                            depth = where along the ray the maximum was
//                            (1 where the ray saw nothing)
// Properties: color   (colour, straight RGBA; default white)
//             samples (int 8..1024: samples per ray; default 128)
// Needs a GL context. Re-runs when the input or a property changes; the
// program is built once (initializeResources).
#include <memory>

#include "voxflow/properties/color_property.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();
  ~@NAME@() override;

 protected:
  void initializeResources(voxflow::EvaluationContext& ctx) override;
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::VolumeInport in_{"volume", "The volume to project"};
  voxflow::ImageOutport out_{"image", "Its maximum intensity projection"};
  voxflow::ColorProperty color_{"color", "Colour", {1.0f, 1.0f, 1.0f, 1.0f}};
  voxflow::IntProperty samples_{"samples", "Samples", 128, 8, 1024};
  voxflow::gl::Program program_;
  std::unique_ptr<voxflow::gl::FullscreenPass> pass_;
  std::unique_ptr<voxflow::gl::RenderTarget> target_;
};

}  // namespace plugin
