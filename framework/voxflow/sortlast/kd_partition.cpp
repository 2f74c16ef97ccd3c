#include "voxflow/sortlast/kd_partition.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace voxflow::sortlast {
namespace {

int longestAxis(const Box& box) {
  const glm::ivec3 s = box.size();
  // Ties go to the lowest axis, so the split is the same on every rank.
  int axis = 0;
  if (s.y > s[axis]) axis = 1;
  if (s.z > s[axis]) axis = 2;
  return axis;
}

std::string text(glm::ivec3 d) {
  return std::to_string(d.x) + "x" + std::to_string(d.y) + "x" + std::to_string(d.z);
}

int build(KdPartition& p, const Box& box, int ranks, int depth, int& nextRank) {
  const int index = static_cast<int>(p.nodes.size());
  p.nodes.push_back({});
  p.nodes[index].box = box;
  p.nodes[index].depth = depth;
  p.nodes[index].ranks = ranks;
  if (ranks == 1) {
    p.nodes[index].rank = nextRank++;
    p.bricks.push_back(box);
    return index;
  }
  const int axis = longestAxis(box);
  const int extent = box.size()[axis];
  const int leftRanks = ranks / 2;
  if (extent < 2)
    throw std::invalid_argument("a volume of " + text(p.dims) + " voxels cannot be split among " +
                                std::to_string(p.nodes[0].ranks) + " ranks (a brick of " + text(box.size()) +
                                " voxels would be cut again)");
  // Voxels in proportion to ranks, every side at least one voxel thick.
  const long long share = (static_cast<long long>(extent) * leftRanks + ranks / 2) / ranks;
  const int split = box.lo[axis] + std::clamp(static_cast<int>(share), 1, extent - 1);
  Box left = box, right = box;
  left.hi[axis] = split;
  right.lo[axis] = split;
  const int l = build(p, left, leftRanks, depth + 1, nextRank);
  const int r = build(p, right, ranks - leftRanks, depth + 1, nextRank);
  KdNode& node = p.nodes[index];
  node.axis = axis;
  node.split = split;
  node.left = l;
  node.right = r;
  return index;
}

}  // namespace

Box KdPartition::withGhost(int rank, int ghost) const {
  Box b = bricks.at(rank);
  b.lo = glm::max(b.lo - glm::ivec3(ghost), glm::ivec3(0));
  b.hi = glm::min(b.hi + glm::ivec3(ghost), dims);
  return b;
}

KdPartition partitionVolume(glm::ivec3 dims, int ranks) {
  if (ranks < 1) throw std::invalid_argument("the number of ranks must be at least 1, got " + std::to_string(ranks));
  if (dims.x < 1 || dims.y < 1 || dims.z < 1)
    throw std::invalid_argument("a volume of " + text(dims) + " voxels has nothing to split");
  KdPartition p;
  p.dims = dims;
  p.nodes.reserve(2 * static_cast<std::size_t>(ranks));
  int nextRank = 0;
  build(p, Box{glm::ivec3(0), dims}, ranks, 0, nextRank);
  return p;
}

}  // namespace voxflow::sortlast
