#pragma once
// The table a label map carries: what a file's table (a NIfTI's aux_file
// colour table) names that the voxel type can hold, and "Label N" in a
// default colour for every value present that it does not name
// (LabelTable::covering). Entries beyond the type cannot occur in the
// volume (a FreeSurfer LUT names values up to 14175 for a uint8 volume too)
// and Volume::setLabels refuses them, so they are left out.
#include <cstdint>
#include <vector>

#include "voxflow/data/label_table.h"
#include "voxflow/data/voxel_type.h"

namespace voxflow {

LabelTable labelMapTable(const std::vector<std::uint32_t>& present, const LabelTable& named, VoxelType type);

}  // namespace voxflow
