#include "medical_io/segmentation/segment_layers.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "voxflow/data/volume.h"

namespace voxflow {

std::vector<int> firstFitLayers(std::size_t count, const std::function<bool(std::size_t, std::size_t)>& overlap) {
  std::vector<int> layerOf(count, -1);
  std::vector<std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < count; ++i) {
    std::size_t l = 0;
    for (; l < members.size(); ++l)
      if (std::none_of(members[l].begin(), members[l].end(), [&](std::size_t j) { return overlap(i, j); })) break;
    if (l == members.size()) members.emplace_back();
    members[l].push_back(i);
    layerOf[i] = static_cast<int>(l);
  }
  return layerOf;
}

std::string segmentLayerList(const std::vector<Label>& segments, int layers) {
  std::string out;
  for (int l = 0; l < layers; ++l) {
    out += std::string(l == 0 ? "" : "; ") + "layer " + std::to_string(l) + ":";
    bool any = false;
    for (const Label& s : segments) {
      if (s.layer != l) continue;
      out += std::string(any ? ", " : " ") + std::to_string(s.value) + " " + s.name;
      any = true;
    }
    if (!any) out += " no segments";
  }
  return out;
}

int chooseSegmentLayer(const std::filesystem::path& path, const std::string& series,
                       const std::vector<Label>& segments, int layers) {
  if (series.empty()) return -1;
  const bool digits = series.size() < 9 && std::all_of(series.begin(), series.end(),
                                                       [](unsigned char c) { return std::isdigit(c); });
  if (!digits || std::stoi(series) >= layers)
    throw std::runtime_error(path.string() + ": layer '" + series + "' is not one of the " + std::to_string(layers) +
                             (layers == 1 ? " layer" : " layers") + " of this segmentation (choose by index): " +
                             segmentLayerList(segments, layers));
  return std::stoi(series);
}

void checkLayerCount(const std::filesystem::path& path, const std::vector<Label>& segments, int layers) {
  if (layers <= Volume::kMaxChannels) return;
  throw std::runtime_error(path.string() + ": its segments overlap in " + std::to_string(layers) +
                           " layers; a label map holds at most " + std::to_string(Volume::kMaxChannels) +
                           " layers at once, so " + kChooseLayerHint + ": " + segmentLayerList(segments, layers));
}

std::vector<Label> labelsOfLayer(const std::vector<Label>& segments, int layer) {
  std::vector<Label> out;
  for (Label s : segments) {
    if (layer >= 0 && s.layer != layer) continue;
    if (layer >= 0) s.layer = 0;
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace voxflow
