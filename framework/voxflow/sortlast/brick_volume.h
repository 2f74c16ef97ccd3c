#pragma once
// What a rank keeps of a volume it had to read whole: the voxels of its
// brick and ghost layers; every other voxel becomes the volume's smallest
// value (nothing under a transfer function), and the data range stays the
// whole volume's, so one transfer function means the same on every rank.
#include <memory>

#include "voxflow/data/volume.h"
#include "voxflow/sortlast/kd_partition.h"

namespace voxflow::sortlast {

std::shared_ptr<const Volume> keepBox(const Volume& volume, const Box& keep);

}  // namespace voxflow::sortlast
