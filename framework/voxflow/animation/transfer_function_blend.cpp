#include "voxflow/animation/transfer_function_blend.h"

#include <algorithm>

namespace voxflow::animation {

std::vector<float> commonPositions(const std::array<const TransferFunction*, 4>& functions) {
  std::vector<float> positions;
  for (const auto* f : functions)
    if (f)
      for (const auto& k : f->keys()) positions.push_back(k.position);
  std::sort(positions.begin(), positions.end());
  positions.erase(std::unique(positions.begin(), positions.end(), [](float a, float b) { return b - a < 1e-6f; }),
                  positions.end());
  return positions;
}

TransferFunction blendTransferFunctions(const std::array<const TransferFunction*, 4>& functions,
                                        const std::array<double, 4>& weights) {
  std::vector<TransferKey> keys;
  for (float position : commonPositions(functions)) {
    glm::dvec4 sum(0.0);
    for (std::size_t k = 0; k < 4; ++k)
      if (functions[k] && weights[k] != 0.0) sum += weights[k] * glm::dvec4(functions[k]->evaluate(position));
    keys.push_back({position, glm::clamp(glm::vec4(sum), glm::vec4(0.0f), glm::vec4(1.0f))});
  }
  return TransferFunction(std::move(keys));
}

}  // namespace voxflow::animation
