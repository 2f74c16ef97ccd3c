#pragma once
// What a rank keeps of a volume it had to read whole: the box of its brick
// and ghost layers, cut out as a volume of its own (so its memory and its
// GPU texture are the box's, not the whole's), placed in the world where it
// lay in the whole, with the whole's data range, so that one transfer
// function means the same on every rank. The RayCaster draws it on the
// whole volume's lattice (RayCaster::setRegion with the whole's Lattice).
#include <memory>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"
#include "voxflow/sortlast/kd_partition.h"

namespace voxflow::sortlast {

// Throws std::invalid_argument for a box not inside the volume or empty.
std::shared_ptr<const Volume> cropBox(const Volume& volume, const Box& box);

}  // namespace voxflow::sortlast
