#include "labels/label_ranks.h"

#include <algorithm>
#include <cstring>
#include <iterator>
#include <stdexcept>

#include "labels/label_voxels.h"

namespace voxflow {

std::optional<std::uint32_t> RankedLabels::rankOf(std::uint32_t value) const {
  const auto it = std::lower_bound(values.begin(), values.end(), value);
  if (it == values.end() || *it != value) return std::nullopt;
  return static_cast<std::uint32_t>(it - values.begin());
}

namespace {

template <typename Rank>
std::vector<std::byte> rankedVoxels(const Volume& map, const RankedLabels& ranks) {
  const int layers = map.channels();
  std::vector<std::byte> bytes(map.voxelCount() * static_cast<std::size_t>(layers) * sizeof(Rank));
  for (int layer = 0; layer < layers; ++layer) {
    std::size_t voxel = 0;
    // Label maps are runs of one value: the search only where it changes.
    std::uint32_t lastValue = ranks.values.front();
    Rank rank = 0;
    forEachLabelVoxel(map, layer, [&](int, int, int, std::uint32_t value) {
      if (value != lastValue) {
        rank = static_cast<Rank>(*ranks.rankOf(value));  // every value is present by construction
        lastValue = value;
      }
      std::memcpy(bytes.data() + (voxel * static_cast<std::size_t>(layers) + static_cast<std::size_t>(layer)) * sizeof(Rank),
                  &rank, sizeof(Rank));
      ++voxel;
    });
  }
  return bytes;
}

}  // namespace

RankedLabels rankLabels(const Volume& labelMap) {
  // int16 values (with the negative "no label") fit a colour table as they are.
  if (labelMap.voxelType() == VoxelType::Int16 || labelMap.voxelType() == VoxelType::Float32)
    throw std::invalid_argument("rankLabels: ranks are for unsigned label maps");
  RankedLabels out;
  for (int layer = 0; layer < labelMap.channels(); ++layer) {
    const std::vector<std::uint32_t> present = labelMap.distinctValues(layer);
    std::vector<std::uint32_t> merged;
    std::set_union(out.values.begin(), out.values.end(), present.begin(), present.end(), std::back_inserter(merged));
    out.values = std::move(merged);
  }
  const bool narrow = out.values.size() <= 65536;
  std::vector<std::byte> bytes = narrow ? rankedVoxels<std::uint16_t>(labelMap, out)
                                        : rankedVoxels<std::uint32_t>(labelMap, out);
  auto ranked = std::make_shared<Volume>(labelMap.dimensions(), narrow ? VoxelType::UInt16 : VoxelType::UInt32,
                                         labelMap.channels(), std::move(bytes), labelMap.spacing());
  ranked->setModelToWorld(labelMap.modelToWorld());
  out.volume = std::move(ranked);
  return out;
}

}  // namespace voxflow
