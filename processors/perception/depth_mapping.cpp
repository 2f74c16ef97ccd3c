#include "perception/depth_mapping.h"

#include <algorithm>

namespace voxflow::depth {

std::vector<DepthGroup> groupDepths(std::vector<float> depths, float tolerance) {
  depths.erase(std::remove_if(depths.begin(), depths.end(), [](float d) { return !(d < 1.0f); }), depths.end());
  std::sort(depths.begin(), depths.end());
  std::vector<DepthGroup> groups;
  for (float d : depths) {
    if (groups.empty() || d - groups.back().farthest > tolerance) {
      groups.push_back({d, d, 1});
    } else {
      groups.back().farthest = d;
      groups.back().count++;
    }
  }
  return groups;
}

RelativeMapping::RelativeMapping(std::vector<float> depths, float tolerance, float spread)
    : groups_(groupDepths(std::move(depths), tolerance)), spread_(std::clamp(spread, 0.0f, 1.0f)) {
  if (groups_.empty()) return;
  const float tMax = raw(groups_.size() - 1, groups_.back().farthest);
  stretch_ = tMax > 0.0f ? 1.0f / tMax : 1.0f;
  for (std::size_t i = 0; i < groups_.size(); ++i) {
    groups_[i].tStart = raw(i, groups_[i].nearest) * stretch_;
    groups_[i].tEnd = raw(i, groups_[i].farthest) * stretch_;
  }
}

float RelativeMapping::raw(std::size_t i, float d) const {
  const auto& g = groups_[i];
  const float span = g.farthest - g.nearest;
  const float f = span > 0.0f ? std::clamp((d - g.nearest) / span, 0.0f, 1.0f) : 0.0f;
  return (static_cast<float>(i) + spread_ * f) / static_cast<float>(groups_.size());
}

float RelativeMapping::map(float d) const {
  if (groups_.empty()) return d;
  // The first group whose far end is not nearer than d.
  auto it = std::lower_bound(groups_.begin(), groups_.end(), d,
                             [](const DepthGroup& g, float x) { return g.farthest < x; });
  if (it == groups_.end()) return groups_.back().tEnd;
  if (d < it->nearest) {
    // Between two groups (or before the first): the nearer edge.
    if (it == groups_.begin()) return it->tStart;
    auto prev = it - 1;
    return (d - prev->farthest) < (it->nearest - d) ? prev->tEnd : it->tStart;
  }
  return std::min(1.0f, raw(static_cast<std::size_t>(it - groups_.begin()), d) * stretch_);
}

std::optional<Gradient> gradientFromName(std::string_view name) {
  if (name == "red-black") return Gradient::RedBlack;
  if (name == "rainbow") return Gradient::Rainbow;
  if (name == "custom") return Gradient::Custom;
  return std::nullopt;
}

TransferFunction gradientFunction(Gradient g, const TransferFunction& custom) {
  using K = TransferKey;
  switch (g) {
    case Gradient::RedBlack: return TransferFunction({K{0.0f, {1, 0, 0, 1}}, K{1.0f, {0, 0, 0, 1}}});
    case Gradient::Rainbow:
      return TransferFunction({K{0.0f, {1, 0, 0, 1}}, K{1.0f / 3.0f, {0, 1, 0, 1}}, K{2.0f / 3.0f, {1, 1, 0, 1}},
                               K{1.0f, {0, 0, 1, 1}}});
    case Gradient::Custom: return custom;
  }
  return custom;
}

glm::vec4 gradientColor(const TransferFunction& gradient, float t) {
  return glm::vec4(glm::vec3(gradient.evaluate(std::clamp(t, 0.0f, 1.0f))), 1.0f);
}

}  // namespace voxflow::depth
