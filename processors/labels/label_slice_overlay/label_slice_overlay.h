#pragma once
// LabelSliceOverlay: a label map's slice drawn over a slice view (a
// SliceRenderer's image, a mosaic cell): each label filled in its table
// colour at fill_opacity and outlined, opaque, outline_width pixels wide on
// its inside, so the anatomy underneath stays visible and every region's
// edge is exact. A label map of several layers (overlapping segments) is
// drawn layer by layer, each over the one before, so a tumour inside an
// organ shows both. CPU, like the SliceRenderer.
//
// Inports:
//   image (Image, optional)  the slice view to draw over; without it the
//                            overlay is drawn over transparency
//   labels (Volume)          the label map (same physical extent as the
//                            volume under the slice view; its own grid)
// Outports:
//   image (Image)            the input's size (else the size asked for, else
//                            the slice's voxels); overlay "over" the input,
//                            the input's depth kept (without an input: the
//                            slice's depth where a label is drawn, as the
//                            SliceRenderer's)
// Properties:
//   axis, slice, position, keep_aspect, region
//                  the SliceRenderer's, with the same ids and meaning (link
//                  them to the slice view's: the workspaces do), so each
//                  pixel shows the label voxel under the slice view's pixel
//   fill_opacity   float 0..1, default 0.35: of a label's area
//   outline_width  int 0..16, default 1: pixels of a label within this
//                  distance (Euclidean, in pixels) of a pixel of another
//                  label, of background or of the slice's edge are its
//                  outline; 0: none
//   label_settings per-label changes (label_settings_property.h; hidden
//                  labels are neither filled nor outlined; opacity scales
//                  fill and outline)
//   context_opacity float 0..1, default 0.15: while a label is
//                  highlighted, the others' opacity is scaled by this
//
// Labels are sampled nearest (the voxel that contains the pixel's point of
// the slice, as the SliceRenderer's "nearest"): never interpolated.
#include <memory>

#include "voxflow/graph/processor.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "labels/label_styles.h"
#include "volume/slice_renderer/slice_renderer.h"

namespace voxflow {

struct LabelOverlaySettings {
  float fillOpacity = 0.35f;
  int outlineWidth = 1;
  float contextOpacity = 0.15f;
};

// The overlay of `labels`' slice (as `slice` picks it) over `under` (null:
// transparent) at `size` (under's size where it is given; (0,0): the
// slice's voxel size).
Image overlayLabels(const Volume& labels, const LabelStyles& styles, const SliceSettings& slice,
                    const LabelOverlaySettings& settings, const Image* under, glm::ivec2 size);

class LabelSliceOverlay : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelSliceOverlay();

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  ImageInport imageIn_{"image", "The slice view to draw over (optional)", true};
  VolumeInport labelsIn_{"labels", "The label map"};
  ImageOutport imageOut_{"image", "The labels over the slice view"};
  OptionProperty axis_{"axis", "Axis",
                       {{"axial", "Axial (constant z; x right, y up)"},
                        {"coronal", "Coronal (constant y; x right, z up)"},
                        {"sagittal", "Sagittal (constant x; y right, z up)"}},
                       "axial"};
  IntProperty slice_{"slice", "Slice index (-1: use position)", -1, -1, 4095};
  FloatProperty position_{"position", "Position along the axis", 0.5f, 0.0f, 1.0f};
  BoolProperty keepAspect_{"keep_aspect", "Keep physical aspect", true};
  Vec4Property region_{"region", "Region (u0, v0, u1, v1)", {0.0f, 0.0f, 1.0f, 1.0f}, glm::vec4(0.0f), glm::vec4(1.0f)};
  FloatProperty fillOpacity_{"fill_opacity", "Fill opacity", 0.35f, 0.0f, 1.0f};
  IntProperty outlineWidth_{"outline_width", "Outline width (pixels)", 1, 0, 16};
  LabelSettingsProperty labelSettings_{"label_settings", "Label settings"};
  FloatProperty contextOpacity_{"context_opacity", "Opacity of the others while highlighting", 0.15f, 0.0f, 1.0f};

  std::weak_ptr<const Volume> presentVolume_;
  std::shared_ptr<const LabelTable> present_;
};

}  // namespace voxflow
