#pragma once
// A 1D transfer function: piecewise-linear colour and opacity over the
// normalised data value [0,1], given by keys. Between keys colour and alpha
// are interpolated linearly; outside the first/last key they are held.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <glm/glm.hpp>

namespace voxflow {

struct TransferKey {
  float position;   // normalised data value in [0,1]
  glm::vec4 color;  // RGBA, alpha is opacity per unit sample distance
  bool operator==(const TransferKey&) const = default;
};

class TransferFunction {
 public:
  TransferFunction() = default;
  explicit TransferFunction(std::vector<TransferKey> keys);  // sorts them

  const std::vector<TransferKey>& keys() const { return keys_; }
  void addKey(TransferKey key);
  void removeKey(std::size_t index);
  void moveKey(std::size_t index, float position);  // keeps keys sorted
  void setKeyColor(std::size_t index, glm::vec4 color);

  glm::vec4 evaluate(float value) const;
  // `n` evenly spaced samples over [0,1], for a lookup texture.
  std::vector<glm::vec4> sample(int n) const;

  // Named presets: "grayscale", "ct-bone", "ct-skin-bone", "mri-brain",
  // "phantom", "hot". presetNames() lists them in order.
  static TransferFunction preset(const std::string& name);
  static std::vector<std::string> presetNames();

  bool operator==(const TransferFunction&) const = default;

 private:
  void sortKeys();
  std::vector<TransferKey> keys_;
};

void to_json(nlohmann::json& j, const TransferFunction& tf);
// Throws nlohmann::json::exception or std::invalid_argument on malformed input.
void from_json(const nlohmann::json& j, TransferFunction& tf);

}  // namespace voxflow
