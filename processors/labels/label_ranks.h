#pragma once
// A label map's values replaced by their ranks among the values present:
// the LabelRenderer's style texture holds one texel per value, up to the
// largest, so an atlas whose few hundred labels carry ids up to 2^32 - 1
// (the Allen mouse brain's reach 614454277) would need millions of rows, and
// a value beyond 2^22 does not reach its shader exactly as a float. Drawn
// through the ranks instead, every label keeps its own colour, whatever its
// value. Only the LabelRenderer uses it, and only for such maps.
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "voxflow/data/volume.h"

namespace voxflow {

struct RankedLabels {
  // The values present in any layer, ascending: rank r stands for values[r].
  std::vector<std::uint32_t> values;
  // The map with each voxel's value replaced by its rank (uint16 when the
  // ranks fit, else uint32), same grid, layers and placement.
  std::shared_ptr<const Volume> volume;

  // The rank of `value`, or nullopt when no voxel holds it.
  std::optional<std::uint32_t> rankOf(std::uint32_t value) const;
};

// Throws std::invalid_argument for a float volume (no labels) and an int16
// one (its values, and its negative "no label", never need ranks).
RankedLabels rankLabels(const Volume& labelMap);

}  // namespace voxflow
