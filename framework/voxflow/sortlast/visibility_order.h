#pragma once
// Sort-last rendering, step 2: the order in which the bricks are seen. At
// every splitting plane of the k-d tree the half on the eye's side comes
// first; an eye on the plane sees neither half through the other, so either
// order is right (left first). Front-to-back order is what "over"
// compositing needs; max, min and depth compositing need none.
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/sortlast/kd_partition.h"

namespace voxflow::sortlast {

// Ranks front to back seen from `eye`, a point in voxel coordinates (voxel i
// spans [i, i+1) along each axis; model point m is m * dims).
std::vector<int> frontToBack(const KdPartition& partition, glm::vec3 eye);

// The same for parallel rays travelling along `direction` (an orthographic
// view, or an eye infinitely far away).
std::vector<int> frontToBackAlong(const KdPartition& partition, glm::vec3 direction);

// Whether, at `node`, the left child is in front (seen first) from `eye`.
bool leftInFront(const KdNode& node, glm::vec3 eye);

}  // namespace voxflow::sortlast
