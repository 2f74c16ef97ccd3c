#pragma once
// The one check of what places a volume and maps its values, made by
// Volume's setters (volume.h) and so by every producer: the readers (NIfTI
// sform/qform, MetaImage Offset, DICOM positions), Python's
// model_to_world and data_range, the phantoms and processors. A NaN, an
// infinity or a scale of 1e30 in a header used to pass through to a blank
// image with exit 0; now the producer gets an error that says what was wrong.
#include <optional>
#include <string>

#include <glm/glm.hpp>

namespace voxflow {

// The bound the camera has (camera_property.cpp: coordinates within 1e9 mm):
// a volume placed or sized beyond it cannot be shown.
inline constexpr double kMaxWorldCoordinate = 1e9;

// Why `modelToWorld` (unit cube -> world, see Volume) places nothing that
// can be shown, or nullopt: an element that is not finite, a last row other
// than (0, 0, 0, 1), axes that are degenerate (determinant 0) or longer than
// kMaxWorldCoordinate, a translation beyond it.
std::optional<std::string> whyNotPlacement(const glm::mat4& modelToWorld);

// Why `range` (the values that map onto [0, 1]) is no range, or nullopt:
// either end not finite, or low above high.
std::optional<std::string> whyNotDataRange(glm::dvec2 range);

}  // namespace voxflow
