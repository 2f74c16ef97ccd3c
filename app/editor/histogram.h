#pragma once
// The histogram a transfer function is edited over: counts of the
// normalised values of a volume (what the transfer function sees), cached
// per volume and channel so it is computed once. A one-channel volume's
// values are normalised by its data range, one channel of a multi-channel
// volume by that channel's range (as the MultiChannelRayCaster does).
#include <memory>
#include <vector>

#include "voxflow/data/volume.h"

namespace voxflow::editor {

// `bins` counts over [0,1] of `channel`; at most about two million voxels
// are sampled. A channel the volume does not have gives an empty histogram.
std::vector<float> computeHistogram(const Volume& volume, int bins, int channel = 0);

class HistogramCache {
 public:
  // The histogram of `volume`'s `channel` (null: empty), computed on first use.
  const std::vector<float>& get(const std::shared_ptr<const Volume>& volume, int channel = 0, int bins = 128);

 private:
  std::weak_ptr<const Volume> volume_;
  const Volume* address_ = nullptr;
  int bins_ = 0;
  std::vector<std::vector<float>> counts_;  // per channel; empty: not computed yet
  std::vector<float> none_;
};

}  // namespace voxflow::editor
