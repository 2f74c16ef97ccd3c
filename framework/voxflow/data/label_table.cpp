#include "voxflow/data/label_table.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>

namespace voxflow {

LabelTable::LabelTable(std::vector<Label> labels) : labels_(std::move(labels)) {
  std::sort(labels_.begin(), labels_.end(), [](const Label& a, const Label& b) {
    return a.layer != b.layer ? a.layer < b.layer : a.value < b.value;
  });
  for (std::size_t i = 0; i < labels_.size(); ++i) {
    const Label& l = labels_[i];
    if (i > 0 && labels_[i - 1].value == l.value && labels_[i - 1].layer == l.layer) {
      throw std::invalid_argument("label table: value " + std::to_string(l.value) +
                                  (l.layer != 0 ? " in layer " + std::to_string(l.layer) : std::string()) +
                                  " is named twice ('" + labels_[i - 1].name + "' and '" + l.name + "')");
    }
    for (int c = 0; c < 4; ++c) {
      if (!std::isfinite(l.color[c]) || l.color[c] < 0.0f || l.color[c] > 1.0f) {
        throw std::invalid_argument("label table: the colour of label " + std::to_string(l.value) + " ('" + l.name +
                                    "') has a component outside [0,1]");
      }
    }
    if (l.layer < 0) {
      throw std::invalid_argument("label table: label " + std::to_string(l.value) + " has a negative layer");
    }
  }
}

const Label* LabelTable::find(std::uint32_t value, int layer) const {
  auto it = std::lower_bound(labels_.begin(), labels_.end(), std::pair{layer, value},
                             [](const Label& l, const std::pair<int, std::uint32_t>& key) {
                               return l.layer != key.first ? l.layer < key.first : l.value < key.second;
                             });
  return it != labels_.end() && it->value == value && it->layer == layer ? &*it : nullptr;
}

LabelTable LabelTable::covering(const std::vector<std::uint32_t>& values, const LabelTable& named) {
  return covering(std::vector<std::vector<std::uint32_t>>{values}, named);
}

LabelTable LabelTable::covering(const std::vector<std::vector<std::uint32_t>>& valuesOfLayer, const LabelTable& named) {
  std::vector<Label> out;
  for (std::size_t layer = 0; layer < valuesOfLayer.size(); ++layer) {
    std::vector<std::uint32_t> sorted = valuesOfLayer[layer];
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    for (std::uint32_t v : sorted) {
      if (const Label* l = named.find(v, static_cast<int>(layer))) {
        out.push_back(*l);
      } else if (v != 0) {
        Label l;
        l.value = v;
        l.layer = static_cast<int>(layer);
        l.name = "Label " + std::to_string(v) + (layer != 0 ? " (layer " + std::to_string(layer) + ")" : std::string());
        l.color = defaultColor(v);
        out.push_back(l);
      }
    }
  }
  return LabelTable(std::move(out));
}

glm::vec4 LabelTable::defaultColor(std::uint32_t value) {
  // Golden-angle hue steps at a fixed, moderately high saturation and value:
  // consecutive labels land about 137.5 degrees apart on the colour wheel.
  const double hue = std::fmod(static_cast<double>(value) * 137.50776405, 360.0) / 60.0;
  const double s = 0.75, v = 0.95;
  const double c = v * s;
  const double x = c * (1.0 - std::fabs(std::fmod(hue, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0: r = c, g = x; break;
    case 1: r = x, g = c; break;
    case 2: g = c, b = x; break;
    case 3: g = x, b = c; break;
    case 4: r = x, b = c; break;
    default: r = c, b = x; break;
  }
  const double m = v - c;
  return {static_cast<float>(r + m), static_cast<float>(g + m), static_cast<float>(b + m), 1.0f};
}

}  // namespace voxflow
