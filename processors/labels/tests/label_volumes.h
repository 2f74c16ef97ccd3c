#pragma once
// Label maps of known geometry for the labels module's tests (a sphere, a
// box, neighbouring boxes), built voxel by voxel, and a processor that hands
// one out.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"
#include "voxflow/graph/processor.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/label_settings_property.h"

namespace voxflow::test {

inline Label namedLabel(std::uint32_t value, const char* name, glm::vec3 rgb) {
  Label l;
  l.value = value;
  l.name = name;
  l.color = glm::vec4(rgb, 1.0f);
  return l;
}

// The label settings a JSON list (text) gives; a list the property refuses
// fails the test that wrote it.
inline LabelSettings labelSettings(const std::string& json) {
  LabelSettings s;
  if (auto err = LabelSettings::fromJson(nlohmann::json::parse(json), s)) throw std::invalid_argument(*err);
  return s;
}

// A uint8 label map of `dims` whose voxel (x, y, z) holds f(x, y, z), with `table`.
template <class F>
std::shared_ptr<Volume> labelMap(glm::ivec3 dims, glm::vec3 spacing, std::vector<Label> table, F f) {
  std::vector<std::byte> bytes(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  std::size_t i = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x) bytes[i++] = static_cast<std::byte>(f(x, y, z));
  auto v = std::make_shared<Volume>(dims, VoxelType::UInt8, std::move(bytes), spacing);
  v->setLabels(std::make_shared<const LabelTable>(std::move(table)));
  return v;
}

// A uint8 label map of `layers` layers (channels, label_table.h) whose voxel
// (x, y, z) holds f(x, y, z, layer) in each layer, with `table` (each
// label's Label::layer set by the caller).
template <class F>
std::shared_ptr<Volume> layeredLabelMap(glm::ivec3 dims, int layers, std::vector<Label> table, F f) {
  std::vector<std::byte> bytes(static_cast<std::size_t>(dims.x) * dims.y * dims.z * layers);
  std::size_t i = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        for (int l = 0; l < layers; ++l) bytes[i++] = static_cast<std::byte>(f(x, y, z, l));
  auto v = std::make_shared<Volume>(dims, VoxelType::UInt8, layers, std::move(bytes));
  v->setLabels(std::make_shared<const LabelTable>(std::move(table)));
  return v;
}

inline Label layerLabel(std::uint32_t value, int layer, const char* name, glm::vec3 rgb) {
  Label l = namedLabel(value, name, rgb);
  l.layer = layer;
  return l;
}

// Overlapping segments as a segmentation stores them: an organ, label 1 in
// layer 0, a ball of radius 10 voxels about the centre of an n^3 grid, and a
// tumour inside it reaching out of it, label 1 in layer 1 (the same value, as
// Slicer numbers each layer), a ball of radius 5 centred 7 voxels along +x.
inline std::shared_ptr<Volume> organWithTumour(int n = 32) {
  const glm::vec3 c(0.5f * (n - 1));
  return layeredLabelMap(glm::ivec3(n), 2,
                         {layerLabel(1, 0, "organ", {0.9f, 0.2f, 0.1f}), layerLabel(1, 1, "tumour", {0.1f, 0.8f, 0.2f})},
                         [&](int x, int y, int z, int layer) {
                           const glm::vec3 p(x, y, z);
                           if (layer == 0) return glm::length(p - c) <= 10.0f ? 1 : 0;
                           return glm::length(p - c - glm::vec3(7.0f, 0.0f, 0.0f)) <= 5.0f ? 1 : 0;
                         });
}

// Label 1 where the voxel centre lies within `radius` voxels of the grid's centre.
inline std::shared_ptr<Volume> labelSphere(int n, float radius, glm::vec3 spacing = glm::vec3(1.0f)) {
  const glm::vec3 c(0.5f * (n - 1));
  return labelMap(glm::ivec3(n), spacing, {namedLabel(1, "sphere", {0.9f, 0.2f, 0.1f})}, [&](int x, int y, int z) {
    return glm::length(glm::vec3(x, y, z) - c) <= radius ? 1 : 0;
  });
}

// Emits a fixed volume.
class GivenLabels : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenLabels", "Given labels", "Test", "Emits a given volume."};
  explicit GivenLabels(std::shared_ptr<const Volume> v) : Processor(processorInfo), volume(std::move(v)) {
    addPort(out);
  }
  std::shared_ptr<const Volume> volume;
  VolumeOutport out{"volume"};

 protected:
  void process(EvaluationContext&) override { out.setData(volume); }
};

}  // namespace voxflow::test
