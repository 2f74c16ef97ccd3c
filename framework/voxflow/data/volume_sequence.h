#pragma once
// Time steps of one volume sharing a grid, with their time stamps: the data
// of volume-sequence ports. Every step is a shared Volume, so a step that is
// on the GPU stays there while the sequence lives.
#include <memory>
#include <vector>

#include "voxflow/data/volume.h"

namespace voxflow {

class VolumeSequence {
 public:
  // Throws std::invalid_argument when steps are empty, times and steps differ
  // in count, or the steps do not share dimensions and voxel type.
  VolumeSequence(std::vector<std::shared_ptr<const Volume>> steps, std::vector<double> times);
  // The same, after giving every step the union of their value ranges as
  // its data range: how readers and phantoms make time series.
  static VolumeSequence withSharedDataRange(std::vector<std::shared_ptr<Volume>> steps, std::vector<double> times);

  std::size_t size() const { return steps_.size(); }
  const std::shared_ptr<const Volume>& step(std::size_t i) const { return steps_.at(i); }
  double time(std::size_t i) const { return times_.at(i); }
  const std::vector<std::shared_ptr<const Volume>>& steps() const { return steps_; }

 private:
  std::vector<std::shared_ptr<const Volume>> steps_;
  std::vector<double> times_;
};

}  // namespace voxflow
