#pragma once
// IsoSurfaceExtractor: a triangle mesh from a volume, so that what is
// segmented in a volume (an organ of the heart phantom, a bone of a CT)
// becomes context geometry that a GeometryRenderer draws with tone shading.
//
// Inports:
//   volume (Volume)
// Outports:
//   mesh (Mesh)   one part, in world coordinates (the volume's modelToWorld),
//                 normals pointing outwards (towards the lower values, or
//                 out of the label), coloured `color`
// Properties:
//   mode          iso | label, default iso
//                 iso: the surface where the normalised value (the volume's
//                 data range to [0,1], as RayCaster's iso_value) equals
//                 iso_value; inside is the higher values
//                 label: the boundary of the voxels whose stored value lies
//                 within label_tolerance of `label` (a segmented volume, or
//                 a phantom whose tissues have distinct intensities)
//   iso_value     float 0..1, default 0.5
//   label         float, the stored value of the label, default 1
//   label_tolerance float >= 0, default 0.5 (stored units)
//   smoothing     int 0..8, default 0 (iso), the passes of a 3x3x3 box
//                 filter on the label mask before extraction (label mode
//                 only: it rounds the voxel staircase off)
//   color         straight RGBA, default (0.85, 0.75, 0.65, 1): the part's
//                 base colour; alpha is its opacity
//   name          string, the part's name (what MeshWriter calls it)
//
// Algorithm: naive surface nets (surface_nets.h), CPU. Every property except
// color and name re-extracts; those two only recolour. The volume must be
// at least 2 voxels in each direction.
//
// Under a deadline (the editor's frame budget) the extraction runs on a
// thread (async_computation.h: it reads only the immutable volume and a copy
// of the settings): the status is "working" with its progress, the outport
// keeps the previous mesh until the new one is done, and a change of the
// volume or the settings cancels the extraction under way.
#include <memory>

#include "voxflow/graph/async_computation.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/numeric_property.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/properties/string_property.h"

namespace voxflow {

class IsoSurfaceExtractor : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  IsoSurfaceExtractor();
  ~IsoSurfaceExtractor() override;  // cancels an extraction under way and waits for its thread

  int extractionCount() const { return extractions_; }

 protected:
  void process(EvaluationContext& ctx) override;
  void dropUnfinishedWork() override;

 private:
  struct Settings {
    bool iso;
    float isoValue, label, tolerance;
    int smoothing;
  };
  Settings settings() const;
  // The surface of `volume`; with `progress` (on a thread) reports per slice
  // and stops with BackgroundProgress::Cancelled when cancelled.
  static std::shared_ptr<const MeshPart> extract(const Volume& volume, const Settings& s,
                                                 BackgroundProgress* progress);
  std::string extractionKey() const;
  using Extraction = AsyncComputation<std::shared_ptr<const MeshPart>>;

  VolumeInport volumeIn_{"volume", "The volume to extract the surface from"};
  MeshOutport meshOut_{"mesh", "The surface, in world coordinates"};
  OptionProperty mode_{"mode", "Mode", {{"iso", "Iso value"}, {"label", "Label value"}}, "iso"};
  FloatProperty isoValue_{"iso_value", "Iso value (normalised)", 0.5f, 0.0f, 1.0f};
  FloatProperty label_{"label", "Label (stored value)", 1.0f, -1e9f, 1e9f};
  FloatProperty labelTolerance_{"label_tolerance", "Label tolerance", 0.5f, 0.0f, 1e9f};
  IntProperty smoothing_{"smoothing", "Smoothing passes (label)", 0, 0, 8};
  ColorProperty color_{"color", "Colour", glm::vec4(0.85f, 0.75f, 0.65f, 1.0f)};
  StringProperty name_{"name", "Name", "isosurface"};

  Extraction surface_;  // the surface for extractionKey() and the volume, and an extraction under way
  int extractions_ = 0;
};

}  // namespace voxflow
