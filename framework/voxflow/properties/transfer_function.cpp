#include "voxflow/properties/transfer_function.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "voxflow/properties/json_glm.h"

namespace voxflow {

namespace {

// A NaN position or colour (from arithmetic gone wrong) is dropped: NaN
// would break the sort order every lookup relies on.
bool isNumber(const TransferKey& k) { return !std::isnan(k.position) && !glm::any(glm::isnan(k.color)); }

}  // namespace

TransferFunction::TransferFunction(std::vector<TransferKey> keys) : keys_(std::move(keys)) { sortKeys(); }

void TransferFunction::sortKeys() {
  std::stable_sort(keys_.begin(), keys_.end(),
                   [](const TransferKey& a, const TransferKey& b) { return a.position < b.position; });
}

void TransferFunction::addKey(TransferKey key) {
  if (!isNumber(key)) return;
  key.position = std::clamp(key.position, 0.0f, 1.0f);
  keys_.push_back(key);
  sortKeys();
}

void TransferFunction::removeKey(std::size_t index) {
  if (index < keys_.size()) keys_.erase(keys_.begin() + static_cast<std::ptrdiff_t>(index));
}

void TransferFunction::moveKey(std::size_t index, float position) {
  if (index >= keys_.size() || std::isnan(position)) return;
  keys_[index].position = std::clamp(position, 0.0f, 1.0f);
  sortKeys();
}

void TransferFunction::setKeyColor(std::size_t index, glm::vec4 color) {
  if (index < keys_.size() && !glm::any(glm::isnan(color))) keys_[index].color = glm::clamp(color, 0.0f, 1.0f);
}

glm::vec4 TransferFunction::evaluate(float v) const {
  if (keys_.empty()) return glm::vec4(0.0f);
  if (v <= keys_.front().position) return keys_.front().color;
  if (v >= keys_.back().position) return keys_.back().color;
  auto hi = std::upper_bound(keys_.begin(), keys_.end(), v,
                             [](float x, const TransferKey& k) { return x < k.position; });
  auto lo = hi - 1;
  const float span = hi->position - lo->position;
  const float t = span > 0.0f ? (v - lo->position) / span : 1.0f;
  return glm::mix(lo->color, hi->color, t);
}

std::vector<glm::vec4> TransferFunction::sample(int n) const {
  std::vector<glm::vec4> out(static_cast<std::size_t>(std::max(n, 1)));
  for (int i = 0; i < n; ++i) out[i] = evaluate(n > 1 ? static_cast<float>(i) / (n - 1) : 0.0f);
  return out;
}

std::vector<std::string> TransferFunction::presetNames() {
  return {"grayscale", "phantom", "ct-bone", "ct-skin-bone", "mri-brain", "hot"};
}

TransferFunction TransferFunction::preset(const std::string& name) {
  using K = TransferKey;
  if (name == "grayscale") return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{1.0f, {1, 1, 1, 1}}});
  if (name == "phantom")  // the project's phantoms: soft context, bright structures
    return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{0.15f, {0, 0, 0, 0}}, K{0.3f, {0.8f, 0.5f, 0.4f, 0.05f}},
                             K{0.6f, {0.95f, 0.85f, 0.7f, 0.6f}}, K{1.0f, {1, 1, 1, 1}}});
  if (name == "ct-bone")  // int16 HU -1024..3071 normalised: bone from ~ +300 HU
    return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{0.32f, {0, 0, 0, 0}}, K{0.36f, {0.9f, 0.8f, 0.6f, 0.3f}},
                             K{0.5f, {1, 1, 0.95f, 0.9f}}, K{1.0f, {1, 1, 1, 1}}});
  if (name == "ct-skin-bone")
    return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{0.2f, {0, 0, 0, 0}}, K{0.23f, {0.85f, 0.55f, 0.45f, 0.02f}},
                             K{0.3f, {0.85f, 0.55f, 0.45f, 0.02f}}, K{0.36f, {0.95f, 0.9f, 0.8f, 0.5f}},
                             K{1.0f, {1, 1, 1, 1}}});
  if (name == "mri-brain")
    return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{0.25f, {0, 0, 0, 0}}, K{0.35f, {0.6f, 0.45f, 0.4f, 0.02f}},
                             K{0.6f, {0.95f, 0.85f, 0.75f, 0.15f}}, K{1.0f, {1, 1, 1, 0.6f}}});
  if (name == "hot")
    return TransferFunction({K{0.0f, {0, 0, 0, 0}}, K{0.33f, {0.8f, 0, 0, 0.2f}}, K{0.66f, {1, 0.8f, 0, 0.6f}},
                             K{1.0f, {1, 1, 1, 1}}});
  std::string list;
  for (const auto& n : presetNames()) list += (list.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown transfer function preset '" + name + "' (known: " + list + ")");
}

void to_json(nlohmann::json& j, const TransferFunction& tf) {
  j = nlohmann::json::array();
  for (const auto& k : tf.keys()) j.push_back({{"pos", jsonNumber(k.position)}, {"color", k.color}});
}

void from_json(const nlohmann::json& j, TransferFunction& tf) {
  if (j.is_string()) {
    tf = TransferFunction::preset(j.get<std::string>());
    return;
  }
  if (j.is_object() && j.contains("preset")) {
    tf = TransferFunction::preset(j.at("preset").get<std::string>());
    return;
  }
  if (!j.is_array()) throw std::invalid_argument("expected an array of {\"pos\", \"color\"} keys or a preset name");
  // Every number strict (json_number.h) and in 0..1: a colour of 1e30 or a
  // position of 1e39 is refused, not rendered as a blank image.
  auto fail = [](std::size_t i, const std::string& what) {
    throw std::invalid_argument("key " + std::to_string(i) + ": " + what);
  };
  std::vector<TransferKey> keys;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const auto& k = j[i];
    if (!k.is_object() || !k.contains("pos") || !k.contains("color"))
      fail(i, "expected {\"pos\": number, \"color\": [r, g, b(, a)]}, got " + jsonTypeName(k));
    TransferKey key{0.0f, glm::vec4(1.0f)};
    if (auto err = numberFromJson<float>(k["pos"], key.position, 0.0f, 1.0f)) fail(i, "position " + *err);
    const auto& c = k["color"];
    if (!c.is_array() || (c.size() != 3 && c.size() != 4))
      fail(i, "expected a colour [r, g, b] or [r, g, b, a], got " + jsonTypeName(c));
    for (std::size_t n = 0; n < c.size(); ++n)
      if (auto err = numberFromJson<float>(c[n], key.color[static_cast<int>(n)], 0.0f, 1.0f))
        fail(i, "colour component " + std::to_string(n) + ": " + *err);
    keys.push_back(key);
  }
  tf = TransferFunction(std::move(keys));
}

}  // namespace voxflow
