#include "voxflow/io/label_tables/label_map_table.h"

namespace voxflow {

LabelTable labelMapTable(const std::vector<std::uint32_t>& present, const LabelTable& named, VoxelType type) {
  std::vector<Label> labels;
  for (const Label& l : named.labels())
    if (l.value <= largestWholeValue(type)) labels.push_back(l);
  const LabelTable covered = LabelTable::covering(present, named);
  for (const Label& l : covered.labels())
    if (!named.find(l.value)) labels.push_back(l);
  return LabelTable(std::move(labels));
}

}  // namespace voxflow
