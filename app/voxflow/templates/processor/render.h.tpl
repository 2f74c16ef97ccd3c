#pragma once
// @NAME@: a GL renderer (volume in, image out), scaffolded by
// `voxflow new-processor --kind render`. It starts as a working example to
// replace: the maximum intensity along the view axis (orthographic,
// looking along -z in model space), drawn in a colour, by one fragment
// shader (@SNAKE@.frag) that marches each pixel's ray. Rewrite this
// comment, the description in @SNAKE@.cpp, the ports, the properties,
// process() and the shader to say and do what @NAME@ does.
//
// As scaffolded (the example):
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
  voxflow::VolumeInport in_{"volume", "The volume to render"};
  voxflow::ImageOutport out_{"image", "The rendered image (example: a maximum intensity projection)"};
  voxflow::ColorProperty color_{"color", "Colour", {1.0f, 1.0f, 1.0f, 1.0f}};
  voxflow::IntProperty samples_{"samples", "Samples", 128, 8, 1024};
  voxflow::gl::Program program_;
  std::unique_ptr<voxflow::gl::FullscreenPass> pass_;
  std::unique_ptr<voxflow::gl::RenderTarget> target_;
};

}  // namespace plugin
