#pragma once
// LabelToMesh: the surfaces of all labels of a label map as one mesh, one
// part per label in its colour, named after it, for the GeometryRenderer
// (smooth organs next to or instead of the crisp voxels) and MeshWriter's
// glTF (one primitive and material per label).
//
// Inports:
//   volume (Volume)  a label map; anything else is the error status
// Outports:
//   mesh (Mesh)      world mm, normals out of each label (label_surfaces.h)
// Properties:
//   smoothing        float 0..4, default 1: sigma of the Gaussian on each
//                    label's mask, in voxels (0: the voxel staircase)
//   label_settings   string, the JSON list of labels/label_styles.h: a hidden
//                    label gets no part; colour and opacity become the part's
//                    base colour (the highlight is the renderers' business)
//
// The surfaces are made in one pass over the volume plus one pass over each
// label's bounding box (label_surfaces.h). A change of label_settings that
// only recolours does not re-extract: the surfaces are kept per volume and
// smoothing, and only the visible labels' parts are copied out.
#include <map>
#include <memory>

#include "voxflow/graph/processor.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/string_property.h"
#include "labels/label_styles.h"
#include "labels/label_to_mesh/label_surfaces.h"

namespace voxflow {

class LabelToMesh : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelToMesh();

  int extractionCount() const { return extractions_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  VolumeInport volumeIn_{"volume", "The label map"};
  MeshOutport meshOut_{"mesh", "One part per label, in world mm"};
  FloatProperty smoothing_{"smoothing", "Smoothing (Gaussian sigma, voxels)", 1.0f, 0.0f, 4.0f};
  StringProperty labelSettings_{"label_settings", "Label settings (JSON list)", ""};

  // Every label's surface (all labels, in table colours) for this volume
  // and smoothing.
  std::weak_ptr<const Volume> surfacesVolume_;
  float surfacesSmoothing_ = -1.0f;
  LabelTable present_;
  std::vector<LabelSurface> surfaces_;
  int extractions_ = 0;
};

}  // namespace voxflow
