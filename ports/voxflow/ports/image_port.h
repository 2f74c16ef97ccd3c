#pragma once
// Ports carrying a rendered image (colour + depth). Events from a canvas
// travel upstream through image inports.
#include "voxflow/data/image.h"
#include "voxflow/graph/data_port.h"

namespace voxflow {

template <>
struct DataTraits<Image> {
  static std::string_view name() { return "Image"; }
  static glm::vec3 color() { return {0.35f, 0.85f, 0.45f}; }
};

using ImageInport = DataInport<Image>;
using ImageOutport = DataOutport<Image>;

}  // namespace voxflow
