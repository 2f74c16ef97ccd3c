// What every reader does to its steps before making the sequence
// (volume_reader.h): the placement and an explicit label table.
#include <algorithm>
#include <set>
#include <string>
#include <stdexcept>

#include "voxflow/io/label_tables/label_map_table.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/volume_reader.h"

namespace voxflow {
namespace {

void attachLabelTable(const std::filesystem::path& path, const std::vector<std::shared_ptr<Volume>>& steps,
                      const LabelTable& named) {
  // One table for every step, covering the values present in any of them,
  // so a label keeps its colour over time.
  std::set<std::uint32_t> present;
  for (const auto& v : steps) {
    if (v->channels() != 1 || v->voxelType() == VoxelType::Float32)
      throw std::runtime_error(path.string() + ": a label table was given, but the volume has " +
                               (v->channels() != 1 ? std::to_string(v->channels()) + " channels"
                                                   : std::string("float voxels")) +
                               "; a label map has one channel of whole numbers (clear label_table to read it as "
                               "intensities)");
    for (std::uint32_t value : v->distinctValues()) present.insert(value);
  }
  // A table that names none of the labels present is the wrong table for
  // this file (refused rather than shown in made-up colours).
  const bool namesOne = std::any_of(present.begin(), present.end(),
                                    [&](std::uint32_t value) { return value != 0 && named.find(value); });
  const bool onlyBackground = present.empty() || (present.size() == 1 && *present.begin() == 0);
  if (!namesOne && !onlyBackground) {
    std::string values;
    int shown = 0;
    for (std::uint32_t value : present) {
      if (value == 0) continue;
      if (shown++ == 8) {
        values += ", ...";
        break;
      }
      values += (values.empty() ? "" : ", ") + std::to_string(value);
    }
    throw std::runtime_error(path.string() + ": the label table names none of the labels in the volume (" + values +
                             "): is it the table of another segmentation?");
  }
  const auto table = std::make_shared<const LabelTable>(
      labelMapTable({present.begin(), present.end()}, named, steps.front()->voxelType()));
  for (const auto& v : steps) {
    try {
      v->setLabels(table);
    } catch (const std::invalid_argument& e) {
      throw std::runtime_error(path.string() + ": the label table cannot be attached: " + e.what());
    }
  }
}

}  // namespace

void applyReadOptions(const std::filesystem::path& path, const std::vector<std::shared_ptr<Volume>>& steps,
                      const VolumeReadOptions& options) {
  const bool partPlaced = options.part && options.part->read();
  if (options.centred && !partPlaced)
    for (const auto& v : steps) v->setModelToWorld(glm::mat4(centredAtOrigin(glm::dmat4(v->modelToWorld()))));
  if (options.labelTable && !steps.empty()) attachLabelTable(path, steps, *options.labelTable);
}

}  // namespace voxflow
