#pragma once
// The geometry of a stack of DICOM slices, from their Image Position and
// Image Orientation (Patient) alone: the order along the slice normal, the
// spacing between slices (from the positions, not Slice Thickness, which is
// often wrong or a thickness rather than a distance) and the model-to-world
// transform in patient coordinates (LPS, mm).
//
// Refused, each with a message that names the slices: mixed orientations,
// mixed image sizes or pixel spacings, two slices at one position (several
// echoes or time points mixed into one series), slice spacing that is not
// uniform (missing slices, variable thickness) and slices that do not lie
// along their normal (gantry tilt: the stack would be a sheared volume).
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

struct DicomSlice {
  std::string name;          // for messages: the file name
  glm::dvec3 position{0.0};  // Image Position (Patient): centre of the first pixel
  glm::dvec3 rowDirection{1.0, 0.0, 0.0};     // first triple of Image Orientation: along a row (x)
  glm::dvec3 columnDirection{0.0, 1.0, 0.0};  // second triple: down a column (y)
  glm::dvec2 pixelSpacing{1.0};  // (x, y) = Pixel Spacing's (column spacing, row spacing)
  int columns = 0, rows = 0;
  bool hasPosition = false;
};

struct DicomGeometry {
  std::vector<std::size_t> order;  // indices into the slices, along the normal
  glm::ivec3 dimensions{0};
  glm::dvec3 spacing{1.0};         // mm
  glm::dmat4 modelToWorld{1.0};    // Volume's unit cube -> patient LPS mm
};

// Throws std::runtime_error prefixed by `where` (the folder or file).
// `sliceThickness` is used for the spacing of a single slice only.
DicomGeometry dicomGeometry(const std::vector<DicomSlice>& slices, const std::string& where,
                            double sliceThickness = 1.0);

// The transform from Volume's model space ([0,1]^3, voxel centres at
// (i+0.5)/dims) to world for a grid whose voxel (0,0,0) centre is at
// `origin`, with unit axis directions `axes` (columns) and `spacing`.
glm::dmat4 gridModelToWorld(const glm::dmat3& axes, const glm::dvec3& spacing, const glm::dvec3& origin,
                            glm::ivec3 dims);

}  // namespace voxflow
