#include "labels/label_statistics/label_statistics_table.h"

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include <nlohmann/json.hpp>

#include "labels/label_voxels.h"

namespace voxflow {
namespace {

std::string csvQuoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

// The shortest text that reads back as the same double ("60", "0.125").
std::string number(double v) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, result.ptr);
}

}  // namespace

LabelStatisticsTable measureLabels(const Volume& volume, const LabelTable& labels) {
  if (volume.voxelType() == VoxelType::Float32)
    throw std::invalid_argument("measureLabels: a float volume is no label map");
  const glm::ivec3 dims = volume.dimensions();
  LabelStatisticsTable table;
  const glm::dmat4 m(volume.modelToWorld());
  const double cells = static_cast<double>(dims.x) * dims.y * dims.z;
  table.voxelVolumeMm3 = std::abs(glm::determinant(glm::dmat3(m))) / cells;

  const int layers = volume.channels();
  table.layers = layers;
  std::vector<std::unordered_map<std::uint32_t, std::size_t>> rowOf(static_cast<std::size_t>(layers));
  for (const Label& l : labels.labels()) {
    if (l.layer >= layers) continue;  // a table made for more layers than the volume has
    rowOf[static_cast<std::size_t>(l.layer)][l.value] = table.rows.size();
    LabelMeasurement row;
    row.value = l.value;
    row.layer = l.layer;
    row.name = l.name;
    row.voxelMin = glm::ivec3(std::numeric_limits<int>::max());
    row.voxelMax = glm::ivec3(std::numeric_limits<int>::min());
    table.rows.push_back(row);
  }
  for (int layer = 0; layer < layers; ++layer) {
    const auto& rows = rowOf[static_cast<std::size_t>(layer)];
    std::optional<std::uint32_t> lastValue;
    LabelMeasurement* last = nullptr;
    forEachLabelVoxel(volume, layer, [&](int x, int y, int z, std::uint32_t v) {
      if (v != lastValue) {  // one look-up per run of a label
        lastValue = v;
        auto it = rows.find(v);
        last = it == rows.end() ? nullptr : &table.rows[it->second];
      }
      if (!last) return;
      ++last->voxels;
      last->voxelMin = glm::min(last->voxelMin, glm::ivec3(x, y, z));
      last->voxelMax = glm::max(last->voxelMax, glm::ivec3(x, y, z));
    });
  }
  for (LabelMeasurement& row : table.rows) {
    row.volumeMm3 = static_cast<double>(row.voxels) * table.voxelVolumeMm3;
    if (row.voxels == 0) {
      row.voxelMin = row.voxelMax = glm::ivec3(0);
      continue;
    }
    // The cells of the voxels from voxelMin to voxelMax: model corners
    // voxelMin / dims and (voxelMax + 1) / dims.
    const glm::dvec3 lo = glm::dvec3(row.voxelMin) / glm::dvec3(dims);
    const glm::dvec3 hi = glm::dvec3(row.voxelMax + 1) / glm::dvec3(dims);
    row.worldMin = glm::dvec3(std::numeric_limits<double>::max());
    row.worldMax = glm::dvec3(std::numeric_limits<double>::lowest());
    for (int c = 0; c < 8; ++c) {
      const glm::dvec3 corner((c & 1) ? hi.x : lo.x, (c & 2) ? hi.y : lo.y, (c & 4) ? hi.z : lo.z);
      const glm::dvec3 w(m * glm::dvec4(corner, 1.0));
      row.worldMin = glm::min(row.worldMin, w);
      row.worldMax = glm::max(row.worldMax, w);
    }
  }
  return table;
}

std::string LabelStatisticsTable::csv() const {
  std::string out = std::string(layers > 1 ? "value,layer," : "value,") +
      "name,voxels,volume_mm3,voxel_min_x,voxel_min_y,voxel_min_z,voxel_max_x,voxel_max_y,voxel_max_z,"
      "world_min_x,world_min_y,world_min_z,world_max_x,world_max_y,world_max_z\n";
  for (const LabelMeasurement& r : rows) {
    out += std::to_string(r.value) + "," + (layers > 1 ? std::to_string(r.layer) + "," : std::string()) + csvQuoted(r.name) + "," + std::to_string(r.voxels) + "," +
           number(r.volumeMm3);
    if (r.voxels == 0) {
      out += ",,,,,,,,,,,,\n";
      continue;
    }
    for (int k = 0; k < 3; ++k) out += "," + std::to_string(r.voxelMin[k]);
    for (int k = 0; k < 3; ++k) out += "," + std::to_string(r.voxelMax[k]);
    for (int k = 0; k < 3; ++k) out += "," + number(r.worldMin[k]);
    for (int k = 0; k < 3; ++k) out += "," + number(r.worldMax[k]);
    out += "\n";
  }
  return out;
}

std::string LabelStatisticsTable::json() const {
  nlohmann::json labels = nlohmann::json::array();
  for (const LabelMeasurement& r : rows) {
    nlohmann::json row{{"value", r.value}, {"name", r.name}, {"voxels", r.voxels}, {"volume_mm3", r.volumeMm3}};
    if (layers > 1) row["layer"] = r.layer;
    if (r.voxels == 0) {
      row["voxel_box"] = nullptr;
      row["world_box_mm"] = nullptr;
    } else {
      row["voxel_box"] = {{"min", {r.voxelMin.x, r.voxelMin.y, r.voxelMin.z}},
                          {"max", {r.voxelMax.x, r.voxelMax.y, r.voxelMax.z}}};
      row["world_box_mm"] = {{"min", {r.worldMin.x, r.worldMin.y, r.worldMin.z}},
                             {"max", {r.worldMax.x, r.worldMax.y, r.worldMax.z}}};
    }
    labels.push_back(std::move(row));
  }
  return nlohmann::json{{"voxel_volume_mm3", voxelVolumeMm3}, {"labels", std::move(labels)}}.dump(2) + "\n";
}

}  // namespace voxflow
