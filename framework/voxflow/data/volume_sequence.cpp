#include "voxflow/data/volume_sequence.h"

#include "voxflow/data/value_histogram.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace voxflow {

VolumeSequence::VolumeSequence(std::vector<std::shared_ptr<const Volume>> steps,
                               std::vector<double> times)
    : steps_(std::move(steps)), times_(std::move(times)) {
  if (steps_.empty()) throw std::invalid_argument("VolumeSequence: no time steps");
  if (steps_.size() != times_.size()) {
    throw std::invalid_argument("VolumeSequence: " + std::to_string(steps_.size()) +
                                " steps but " + std::to_string(times_.size()) + " time stamps");
  }
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (!steps_[i]) throw std::invalid_argument("VolumeSequence: step " + std::to_string(i) + " is null");
    // Consumers keep one texture layout for all steps and index them alike.
    if (steps_[i]->dimensions() != steps_[0]->dimensions() ||
        steps_[i]->voxelType() != steps_[0]->voxelType()) {
      throw std::invalid_argument("VolumeSequence: step " + std::to_string(i) +
                                  " differs from step 0 in dimensions or voxel type");
    }
  }
}

VolumeSequence VolumeSequence::withSharedDataRange(std::vector<std::shared_ptr<Volume>> steps,
                                                   std::vector<double> times) {
  glm::dvec2 range(0.0);
  bool first = true;
  for (const auto& s : steps) {
    if (!s) continue;
    const glm::dvec2 r = s->valueRange();
    range = first ? r : glm::dvec2(std::min(range.x, r.x), std::max(range.y, r.y));
    first = false;
  }
  for (auto& s : steps)
    if (s) s->setDataRange(range);
  // One histogram for the series too (value_histogram.h), carried by its
  // steps and computed only when an automatic threshold asks for it.
  return VolumeSequence(asSeries(std::vector<std::shared_ptr<const Volume>>(steps.begin(), steps.end())),
                        std::move(times));
}

}  // namespace voxflow
