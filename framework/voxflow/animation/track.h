#pragma once
// A track animates one property, named "processor.property" (resolved
// through the network like `--set`, so links and a composite's exposed
// properties follow). Its keys are sorted by time; before the first key the
// value is the first key's, after the last the last's. How a value blends
// depends on the property's type (ValueKind): numbers per component (ints
// rounded), colours in linear RGB, cameras by orbit, transfer functions on a
// common table; every other type (bool, option, string, path) only steps.
#include <string>
#include <string_view>
#include <vector>

#include "voxflow/animation/key.h"

namespace voxflow::animation {

enum class ValueKind { Discrete, Number, Integer, Color, Camera, TransferFunction };
// The kind of a property type name ("float", "ivec2", "color", "camera", ...).
ValueKind valueKindOf(std::string_view propertyType);

// Checks that `value` has the shape `kind` blends (a number or a list of
// numbers, a colour, a camera, a transfer function); the property itself
// decides later whether it accepts it. Returns what is wrong, or "".
std::string checkValueShape(ValueKind kind, const nlohmann::json& value);

struct Track {
  std::string target;  // "processor.property"
  std::vector<Key> keys;

  void sortKeys();
  // The value at `time` (seconds), in the property's JSON form. Keys must
  // have the shape checkValueShape accepts; null when there are no keys.
  nlohmann::json valueAt(double time, ValueKind kind) const;
  bool operator==(const Track&) const = default;
};

}  // namespace voxflow::animation
