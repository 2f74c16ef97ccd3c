#pragma once
// Per-label measurements of a label map (no GL): voxel count, volume in mm^3
// and bounding box, the data of LabelStatistics' table port, and their CSV
// and JSON forms.
//
// Volume: voxel count x the volume of one voxel, |det| of modelToWorld's
// linear part over the voxel count of the grid (the spacing product for an
// axis-aligned grid, and right for a tilted one too). Bounding box: the
// smallest and largest voxel index per axis, and the world box (mm) around
// those voxels' cells (their corners, not their centres, so one voxel has
// the size of a voxel).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

struct LabelMeasurement {
  std::uint32_t value = 0;
  int layer = 0;  // of a label map of several layers (overlapping segments)
  std::string name;
  std::uint64_t voxels = 0;
  double volumeMm3 = 0.0;
  // Valid where voxels > 0.
  glm::ivec3 voxelMin{0};
  glm::ivec3 voxelMax{0};
  glm::dvec3 worldMin{0.0};
  glm::dvec3 worldMax{0.0};
};

struct LabelStatisticsTable {
  std::vector<LabelMeasurement> rows;  // by layer, then value
  double voxelVolumeMm3 = 0.0;
  int layers = 1;  // the label map's; with more than one, a voxel may count for a label of each layer

  // Columns: value,name,voxels,volume_mm3,voxel_min_x..z,voxel_max_x..z,
  // world_min_x..z,world_max_x..z (mm); a label with no voxels has the box
  // columns empty; a label map of several layers has a layer column after
  // value. Names are quoted as CSV quotes them.
  std::string csv() const;
  // {"voxel_volume_mm3": v, "labels": [{"value", "name", "voxels",
  // "volume_mm3", "voxel_box": {"min", "max"}, "world_box_mm": {"min",
  // "max"}}]}; the boxes are null for a label with no voxels; "layer" too
  // in a label map of several layers.
  std::string json() const;
};

// The measurements of every label of `labels` (a LabelTable: the present
// and named labels) in one pass over `volume`. Throws std::invalid_argument
// for a float volume.
LabelStatisticsTable measureLabels(const Volume& volume, const LabelTable& labels);

template <>
struct DataTraits<LabelStatisticsTable> {
  static std::string_view name() { return "LabelStatistics"; }
  static glm::vec3 color() { return {0.7f, 0.45f, 0.8f}; }
};
using LabelStatisticsInport = DataInport<LabelStatisticsTable>;
using LabelStatisticsOutport = DataOutport<LabelStatisticsTable>;

}  // namespace voxflow
