#pragma once
// The histogram a transfer function is edited over: counts of the
// normalised values of a volume (what the transfer function sees), cached
// per volume so it is computed once.
#include <memory>
#include <vector>

#include "voxflow/data/volume.h"

namespace voxflow::editor {

// `bins` counts over [0,1]; at most about two million voxels are sampled.
std::vector<float> computeHistogram(const Volume& volume, int bins);

class HistogramCache {
 public:
  // The histogram of `volume` (null: empty), computed on first use.
  const std::vector<float>& get(const std::shared_ptr<const Volume>& volume, int bins = 128);

 private:
  std::weak_ptr<const Volume> volume_;
  const Volume* address_ = nullptr;
  std::vector<float> counts_;
};

}  // namespace voxflow::editor
