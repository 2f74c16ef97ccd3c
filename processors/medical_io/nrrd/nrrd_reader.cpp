#include "medical_io/nrrd/nrrd_reader.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>

#include "medical_io/nrrd/nrrd_header.h"
#include "medical_io/nrrd/nrrd_layout.h"
#include "medical_io/nrrd/nrrd_voxels.h"
#include "medical_io/nrrd/slicer_segmentation.h"
#include "medical_io/segmentation/segment_layers.h"
#include "voxflow/io/model_to_world.h"
#include "voxflow/io/size_limits.h"
#include "voxflow/io/voxel_buffer.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const fs::path& path, const std::string& what) {
  throw std::runtime_error(path.string() + ": " + what);
}

bool hasSegmentFields(const NrrdHeader& h) {
  return std::any_of(h.keyValues.begin(), h.keyValues.end(), [](const auto& kv) {
    const std::string& k = kv.first;
    return k.size() > 8 && k.rfind("Segment", 0) == 0 && std::isdigit(static_cast<unsigned char>(k[7]));
  });
}

// Everything known before the voxels are read.
struct Parsed {
  NrrdHeader header;
  bool segmentation = false;
  NrrdLayout layout;
  std::vector<SlicerSegment> segments;
  int layers = 1;  // of a segmentation
};

Parsed parse(const fs::path& path) {
  Parsed p;
  p.header = readNrrdHeader(path);
  p.segmentation = hasSegmentFields(p.header);
  p.layout = nrrdLayout(path, p.header, p.segmentation);
  if (p.segmentation) {
    if (p.layout.hasFirstAxis) p.layers = p.layout.firstAxis;
    p.segments = readSlicerSegments(path, p.header, p.layers);
  }
  return p;
}

std::vector<Label> segmentLabels(const Parsed& p) {
  std::vector<Label> labels;
  for (const auto& s : p.segments) labels.push_back(s.label);
  return labels;
}

// Layer `k` of `layers` interleaved label maps (elements of `size` bytes).
std::vector<std::byte> layerOf(const std::vector<std::byte>& all, int layers, int k, std::size_t size) {
  const std::size_t n = all.size() / size / static_cast<std::size_t>(layers);
  std::vector<std::byte> out = io::voxelBuffer(n * size);
  for (std::size_t i = 0; i < n; ++i)
    std::memcpy(out.data() + i * size, all.data() + (i * static_cast<std::size_t>(layers) + k) * size, size);
  return out;
}

std::uint32_t valueAt(const std::byte* p, VoxelType t) {
  if (t == VoxelType::UInt8) return static_cast<std::uint8_t>(*p);
  if (t == VoxelType::UInt32) {
    std::uint32_t v;
    std::memcpy(&v, p, 4);
    return v;
  }
  std::uint16_t v;
  std::memcpy(&v, p, 2);
  return v;  // int16: the bit pattern, only compared with 0 and written back
}

// The layers merged into one label map, or nullopt when a voxel is set in
// two of them (*overlap says where).
std::optional<std::vector<std::byte>> merged(const std::vector<std::byte>& all, int layers, VoxelType t,
                                             glm::ivec3 dims, std::string* overlap) {
  const std::size_t size = voxelSize(t);
  const std::size_t n = all.size() / size / static_cast<std::size_t>(layers);
  std::vector<std::byte> out = io::voxelBuffer(n * size);
  for (std::size_t i = 0; i < n; ++i) {
    int from = -1;
    for (int k = 0; k < layers; ++k) {
      const std::byte* v = all.data() + (i * static_cast<std::size_t>(layers) + k) * size;
      if (valueAt(v, t) == 0) continue;
      if (from >= 0) {
        const std::size_t x = i % dims.x, y = i / dims.x % dims.y, z = i / dims.x / dims.y;
        *overlap = "voxel (" + std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                   ") is set in layers " + std::to_string(from) + " and " + std::to_string(k);
        return std::nullopt;
      }
      from = k;
      std::memcpy(out.data() + i * size, v, size);
    }
  }
  return out;
}

bool typeDependsOnValues(const std::string& type) {
  return type == "int32" || type == "uint32" || type == "int64" || type == "uint64";
}

struct Loaded {
  Parsed parsed;
  VolumeSequence sequence;
  VoxelType type;
  std::string layerMode;  // a segmentation's: "single", "merged", "layers" or "layer N"
  std::string overlap;    // read as "layers" because of an overlap: where
};

Loaded load(const fs::path& path, const VolumeReadOptions& options) {
  Parsed p = parse(path);
  const NrrdHeader& h = p.header;
  const NrrdLayout& l = p.layout;
  const int layer =
      p.segmentation && p.layers > 1 ? chooseSegmentLayer(path, options.series, segmentLabels(p), p.layers) : -1;
  // Merging into one layer needs each value to name one segment across all layers.
  bool valuesShared = false;
  for (std::size_t i = 0; i < p.segments.size(); ++i)
    for (std::size_t j = i + 1; j < p.segments.size(); ++j)
      valuesShared = valuesShared || p.segments[i].label.value == p.segments[j].label.value;
  if (l.framesFirst)  // the interleaved frames and the steps made of them
    io::checkAllocation(path, 2 * h.voxelCount() * h.typeSize, nrrdShapeText(h) + " voxels and their frames");
  // Only a part where one value per voxel is stored as it is read
  // (part_read.h); the others read the whole and the caller keeps its box.
  std::optional<NrrdPart> part;
  if (options.part && !p.segmentation && !l.framesFirst && l.firstAxis == 1 && !typeDependsOnValues(h.type))
    part = NrrdPart{l.dims, options.part->box(l.dims)};
  auto parts = readNrrdVoxels(path, h, l.framesFirst ? 1 : static_cast<std::size_t>(l.timesteps),
                              part ? &*part : nullptr);
  const VoxelType type = convertNrrdVoxels(path, h, parts);
  if (l.framesFirst) {
    // Frame t of every voxel is element t of each run of `timesteps`.
    std::vector<std::vector<std::byte>> frames;
    for (int t = 0; t < l.timesteps; ++t) frames.push_back(layerOf(parts[0], l.timesteps, t, voxelSize(type)));
    parts = std::move(frames);
  }
  if (p.segmentation && type == VoxelType::Float32)
    fail(path, "is a segmentation (it names segments) but its voxels are " + h.type + ", not integers");
  // A segmentation of several layers: the layer chosen; else one label map
  // when the layers do not overlap (nor share a value) at any step; else
  // every layer at once, one per channel (segment_layers.h).
  std::string mode = "single";
  std::string overlap;
  int channels = p.segmentation ? 1 : l.firstAxis;
  if (p.segmentation && p.layers > 1) {
    if (layer >= 0) {
      for (auto& voxels : parts) voxels = layerOf(voxels, p.layers, layer, voxelSize(type));
      mode = "layer " + std::to_string(layer);
    } else {
      std::vector<std::vector<std::byte>> one;
      for (std::size_t t = 0; t < parts.size() && !valuesShared; ++t) {
        auto m = merged(parts[t], p.layers, type, l.dims, &overlap);
        if (!m) break;
        one.push_back(std::move(*m));
      }
      if (one.size() == parts.size()) {
        parts = std::move(one);
        mode = "merged";
      } else {
        checkLayerCount(path, segmentLabels(p), p.layers);
        channels = p.layers;
        mode = "layers";
      }
    }
  }
  std::shared_ptr<const LabelTable> table;
  if (p.segmentation) {
    std::vector<Label> labels = labelsOfLayer(segmentLabels(p), layer);
    if (mode == "merged")
      for (Label& label : labels) label.layer = 0;
    table = std::make_shared<const LabelTable>(std::move(labels));
  }
  std::vector<std::shared_ptr<Volume>> steps;
  for (auto& voxels : parts) {
    auto v = std::make_shared<Volume>(part ? part->box.size() : l.dims, type, channels, std::move(voxels), l.spacing);
    if (l.indexToLps && !part) v->setModelToWorld(glm::mat4(indexToModelToWorld(*l.indexToLps, l.dims)));
    if (table) {
      try {
        v->setLabels(table);
      } catch (const std::invalid_argument& e) {
        fail(path, std::string("its segments do not fit its voxels: ") + e.what());
      }
    }
    steps.push_back(std::move(v));
  }
  std::vector<double> times = l.times.empty() ? std::vector<double>{0.0} : l.times;
  if (part)
    options.part->place(steps, l.dims, part->box,
                        l.indexToLps ? glm::mat4(indexToModelToWorld(*l.indexToLps, l.dims))
                                     : defaultModelToWorld(l.dims, l.spacing),
                        options.centred);
  applyReadOptions(path, steps, options);
  options.report(1.0f, "read " + path.filename().string());
  VolumeSequence sequence = VolumeSequence::withSharedDataRange(steps, std::move(times));
  if (part) options.part->agreeOnRange(steps);
  return {std::move(p), std::move(sequence), type, mode, overlap};
}

}  // namespace

const VolumeReaderInfo& NrrdReader::info() const {
  static const VolumeReaderInfo kInfo{
      "nrrd", {".nrrd", ".nhdr", ".seg.nrrd"},
      "NRRD (.nrrd, .nhdr + data file), raw or gzip, 3D, 4D channels or time; space directions/origin; "
      "3D Slicer segmentations (.seg.nrrd) with their segments and layers",
      false};
  return kInfo;
}

bool NrrdReader::recognizes(std::span<const unsigned char> head) const {
  return hasNrrdMagic(std::string(reinterpret_cast<const char*>(head.data()), std::min<std::size_t>(head.size(), 8)));
}

nlohmann::json NrrdReader::describe(const fs::path& path, const VolumeReadOptions& options) const {
  // Header only, unless the type or a segmentation's layers depend on the
  // voxels (nrrd_reader.h): then they are read.
  std::optional<Loaded> loaded;
  Parsed parsedOnly;
  {
    Parsed p = parse(path);
    const bool needsVoxels = typeDependsOnValues(p.header.type) ||
                             (p.segmentation && p.layers > 1 && options.series.empty());
    if (needsVoxels) loaded = load(path, options);
    else parsedOnly = std::move(p);
  }
  const Parsed& p = loaded ? loaded->parsed : parsedOnly;
  const NrrdHeader& h = p.header;
  const NrrdLayout& l = p.layout;
  nlohmann::json j;
  j["format"] = "nrrd";
  j["encoding"] = h.gzip ? "gzip" : "raw";
  j["compressed"] = h.gzip;
  if (h.detached) j["data_file"] = h.dataFile.string();
  j["dimensions"] = {l.dims.x, l.dims.y, l.dims.z};
  j["timesteps"] = l.timesteps;
  j["channels"] = loaded ? loaded->sequence.step(0)->channels() : p.segmentation ? 1 : l.firstAxis;
  j["spacing"] = {l.spacing.x, l.spacing.y, l.spacing.z};
  j["stored_type"] = h.type;
  if (loaded) {
    j["voxel_type"] = voxelTypeName(loaded->type);
  } else {
    static const std::map<std::string, VoxelType> kKept{{"uint8", VoxelType::UInt8},   {"int8", VoxelType::Int16},
                                                        {"int16", VoxelType::Int16},   {"uint16", VoxelType::UInt16},
                                                        {"float", VoxelType::Float32}, {"double", VoxelType::Float32}};
    j["voxel_type"] = voxelTypeName(kKept.at(h.type));
  }
  j["big_endian"] = h.bigEndian;
  if (!h.space.empty()) j["space"] = h.space;
  if (!h.kinds.empty()) j["kinds"] = h.kinds;
  if (!h.content.empty()) j["content"] = h.content;
  if (l.indexToLps) {
    j["model_to_world"] = matrixJson(indexToModelToWorld(*l.indexToLps, l.dims));
    j["coordinates"] = l.coordinates;
  }
  if (!l.times.empty()) j["times"] = l.times;
  if (p.segmentation) {
    j["segmentation"] = "3D Slicer";
    j["segments"] = segmentsJson(p.segments);
    j["layers"] = p.layers;
    if (loaded) j["layer"] = loaded->layerMode;
    else j["layer"] = p.layers == 1 ? std::string("single") : "layer " + options.series;
    if (loaded && !loaded->overlap.empty()) j["overlap"] = loaded->overlap;
  }
  return j;
}

VolumeSequence NrrdReader::read(const fs::path& path, const VolumeReadOptions& options) const {
  return load(path, options).sequence;
}

}  // namespace voxflow
