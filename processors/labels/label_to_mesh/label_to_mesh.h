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
//   label_settings   per-label changes (label_settings_property.h): a hidden
//                    label gets no part; colour and opacity become the part's
//                    base colour (the highlight is the renderers' business)
//
// The surfaces are made in one pass over the volume plus one pass over each
// label's bounding box (label_surfaces.h). A change of label_settings does
// not re-extract: the surfaces of all labels are kept per volume and
// smoothing, and only the visible labels' parts are copied out, recoloured.
//
// Under a deadline (the editor's frame budget) the extraction runs on a
// thread (async_computation.h, as the IsoSurfaceExtractor's): the status is
// "working" with the label being done, the outport keeps the previous mesh,
// and a change of the volume or the smoothing cancels the work under way.
#include <memory>
#include <vector>

#include "voxflow/graph/async_computation.h"

#include "voxflow/graph/processor.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/numeric_property.h"
#include "labels/label_styles.h"
#include "labels/label_to_mesh/label_surfaces.h"

namespace voxflow {

class LabelToMesh : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelToMesh();

  ~LabelToMesh() override;  // cancels an extraction under way and waits for its thread

  int extractionCount() const { return extractions_; }

 protected:
  void process(EvaluationContext& ctx) override;
  void dropUnfinishedWork() override;

 private:
  VolumeInport volumeIn_{"volume", "The label map"};
  MeshOutport meshOut_{"mesh", "One part per label, in world mm"};
  FloatProperty smoothing_{"smoothing", "Smoothing (Gaussian sigma, voxels)", 1.0f, 0.0f, 4.0f};
  LabelSettingsProperty labelSettings_{"label_settings", "Label settings"};

  // Every label's surface (in table colours) for the volume and smoothing,
  // and an extraction under way; with the table they were made for.
  struct Surfaces {
    LabelTable labels;
    std::vector<LabelSurface> parts;
  };
  using Extraction = AsyncComputation<std::shared_ptr<const Surfaces>>;
  Extraction surfaces_;
  int extractions_ = 0;
};

}  // namespace voxflow
