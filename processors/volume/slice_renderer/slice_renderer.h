#pragma once
// SliceRenderer: one axis-aligned slice of a volume through a transfer
// function (paper §5.1: the motion techniques "applied to different time
// steps of the same slice"). CPU; exact and cheap.
//
// Axes follow the volume grid (the scanner convention for NIfTI/DICOM,
// where z is the slice axis of an axial acquisition):
//   axial     constant z, x to the right, y up
//   coronal   constant y, x to the right, z up
//   sagittal  constant x, y to the right, z up
// (The phantoms have y as the head axis, so their "axial" slice is the view
// from the front.)
//
// The slice is fitted into the requested image size (the canvas's, or a
// mosaic cell's) keeping its physical aspect (voxel spacing), centred;
// outside it the image is transparent with depth 1. Colour is the transfer
// function's colour premultiplied by its alpha (the alpha of the slice, not
// per unit length). Depth: the slice's position along its axis as a
// fraction of the volume's extent (0 = first slice), where the transfer
// function's alpha is above 0, else 1; depthRange (0, extent in mm).
//
// Inport:  volume (Volume)
// Outport: image (Image)
// Properties:
//   axis               axial | coronal | sagittal
//   slice              int -1..4095; -1 (default): use `position`
//   position           0..1 along the axis (slice = floor(position * n))
//   transfer_function  default grayscale
//   interpolation      nearest | linear
//   keep_aspect        bool (default true)
//   region             vec4 (u0, v0, u1, v1) in 0..1, default (0, 0, 1, 1):
//                      the part of the slice to show, in the slice's own
//                      axes (u to the right, v up; axial: x and y), e.g. the
//                      heart only
//   opacity, opacity_percentile, opacity_roi_min/max
//                      automatic opacity (volume/auto_opacity.h): default
//                      transfer_function keeps the function's alpha; auto
//                      makes the series' Otsu class above the threshold
//                      opaque and the rest transparent. Ctrl + left drag on
//                      the slice's canvas draws the region of interest whose
//                      voxels choose the threshold (outlined in orange)
#include "volume/auto_opacity.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/transfer_function_property.h"

namespace voxflow {

struct SliceSettings {
  enum class Axis { Axial, Coronal, Sagittal };
  Axis axis = Axis::Axial;
  int slice = -1;  // -1: from position
  float position = 0.5f;
  TransferFunction transferFunction = TransferFunction::preset("grayscale");
  bool linear = true;
  bool keepAspect = true;
  glm::vec4 region{0.0f, 0.0f, 1.0f, 1.0f};  // u0, v0, u1, v1
};

// The slice index these settings pick in `volume` (clamped to the grid).
int sliceIndex(const Volume& volume, const SliceSettings& settings);
// Renders into an image of `size`; (0,0) means the slice's own voxel size.
Image renderSlice(const Volume& volume, const SliceSettings& settings, glm::ivec2 size);
// The point of the volume's model space [0,1]^3 that renderSlice shows at
// `pixel` of an image of `size` (clamped to the region shown; across the
// slice: the slice's centre).
glm::vec3 modelPointAt(const Volume& volume, const SliceSettings& settings, glm::ivec2 size, glm::vec2 pixel);
// The inverse along the slice's axes: the pixel where `model` is shown.
glm::vec2 pixelAt(const Volume& volume, const SliceSettings& settings, glm::ivec2 size, glm::vec3 model);
// The grid axes (0 = x, 1 = y, 2 = z) along the image's columns and rows.
int sliceUAxis(SliceSettings::Axis axis);
int sliceVAxis(SliceSettings::Axis axis);

class SliceRenderer : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  SliceRenderer();
  // The threshold the last automatic run used (-1: none yet).
  float lastAutoThreshold() const { return autoOpacity_.lastThreshold(); }

 protected:
  void process(EvaluationContext& ctx) override;
  void handleEvent(Event& event) override;

 private:
  VolumeInport in_{"volume", "The volume to slice"};
  ImageOutport out_{"image", "The slice, coloured by the transfer function"};
  OptionProperty axis_{"axis", "Axis",
                       {{"axial", "Axial (constant z; x right, y up)"},
                        {"coronal", "Coronal (constant y; x right, z up)"},
                        {"sagittal", "Sagittal (constant x; y right, z up)"}},
                       "axial"};
  IntProperty slice_{"slice", "Slice index (-1: use position)", -1, -1, 4095};
  FloatProperty position_{"position", "Position along the axis", 0.5f, 0.0f, 1.0f};
  TransferFunctionProperty tf_{"transfer_function", "Transfer function", TransferFunction::preset("grayscale")};
  OptionProperty interpolation_{"interpolation", "Interpolation", {{"nearest", "Nearest"}, {"linear", "Linear"}}, "linear"};
  BoolProperty keepAspect_{"keep_aspect", "Keep physical aspect", true};
  Vec4Property region_{"region", "Region (u0, v0, u1, v1)", {0.0f, 0.0f, 1.0f, 1.0f}, glm::vec4(0.0f), glm::vec4(1.0f)};
  AutoOpacity autoOpacity_;
  bool drawingRoi_ = false;
  glm::vec2 roiStart_{0.0f};  // view pixels

  SliceSettings settings() const;  // all but the transfer function and interpolation
  void outlineRoi(Image& image, const Volume& volume, const SliceSettings& s) const;
};

}  // namespace voxflow
