#pragma once
// Sort-last rendering, step 1: which part of the volume each rank renders.
// A k-d split: the box of voxels is cut across its longest axis, the ranks
// divided in two (floor, ceil) and the voxels in proportion, and each half
// split again until every rank has one brick. Every leaf's depth is then
// floor(log2 N) or ceil(log2 N), which binary swap relies on
// (composite_schedule.h). Ranks number the leaves left to right.
//
// Each splitting plane separates everything on one side from everything on
// the other, so the tree also gives the bricks' visibility order from any eye
// (visibility_order.h), which "over" compositing needs.
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/voxel_box.h"

namespace voxflow::sortlast {

// Ghost layers a rank needs around its brick so that its samples are the
// whole volume's: trilinear values read the voxels within one of a sample;
// gradients (central differences of trilinear values, one voxel to each
// side: shaded DVR, isosurfaces) read within two. The RayCaster tests
// (test_raycaster_regions.cpp) show both, and the seams with fewer.
inline constexpr int kGhostForValues = 1;
inline constexpr int kGhostForGradients = 2;

// Voxels [lo, hi) per axis.
using Box = VoxelBox;

struct KdNode {
  Box box;
  int axis = -1;   // of the splitting plane; -1 for a leaf
  int split = 0;   // the plane: voxels with coordinate < split go left
  int left = -1;   // child node indices, -1 for a leaf
  int right = -1;
  int rank = -1;   // a leaf's rank
  int depth = 0;   // the root is 0
  int ranks = 1;   // how many ranks (leaves) below
  bool isLeaf() const { return left < 0; }
};

struct KdPartition {
  glm::ivec3 dims{0};
  std::vector<KdNode> nodes;  // nodes[0] is the root
  std::vector<Box> bricks;    // per rank, the voxels it owns

  int rankCount() const { return static_cast<int>(bricks.size()); }
  // The brick grown by `ghost` voxels on every side that has a neighbour (not
  // past the volume): what a rank must hold to sample its own region the way
  // the whole volume does (kGhostForValues, kGhostForGradients).
  Box withGhost(int rank, int ghost) const;
};

// Throws std::invalid_argument when ranks < 1 or the volume has fewer voxels
// along the axes it must cut than there are ranks to give a slab each.
KdPartition partitionVolume(glm::ivec3 dims, int ranks);

}  // namespace voxflow::sortlast
