#include "voxflow/sortlast/visibility_order.h"

#include <functional>

namespace voxflow::sortlast {
namespace {

void walk(const KdPartition& p, int node, const std::function<bool(const KdNode&)>& leftFirst,
          std::vector<int>& order) {
  const KdNode& n = p.nodes[node];
  if (n.isLeaf()) {
    order.push_back(n.rank);
    return;
  }
  const bool l = leftFirst(n);
  walk(p, l ? n.left : n.right, leftFirst, order);
  walk(p, l ? n.right : n.left, leftFirst, order);
}

}  // namespace

bool leftInFront(const KdNode& node, glm::vec3 eye) {
  return eye[node.axis] <= static_cast<float>(node.split);
}

std::vector<int> frontToBack(const KdPartition& partition, glm::vec3 eye) {
  std::vector<int> order;
  order.reserve(partition.bricks.size());
  walk(partition, 0, [&](const KdNode& n) { return leftInFront(n, eye); }, order);
  return order;
}

std::vector<int> frontToBackAlong(const KdPartition& partition, glm::vec3 direction) {
  std::vector<int> order;
  order.reserve(partition.bricks.size());
  // Rays going towards +axis meet the lower (left) half first.
  walk(partition, 0, [&](const KdNode& n) { return direction[n.axis] >= 0.0f; }, order);
  return order;
}

}  // namespace voxflow::sortlast
