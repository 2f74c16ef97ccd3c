#pragma once
// A volume's placement in the terms Python users (and nibabel, SimpleITK,
// pydicom) think in: the world position of the first voxel's centre, the
// directions of the voxel axes and the distance between voxel centres.
//
// Volume itself keeps one 4x4, modelToWorld, that maps the unit cube
// [0,1]^3 over the grid's whole extent onto the world: voxel (i, j, k) has
// its centre at model ((i + 0.5) / nx, (j + 0.5) / ny, (k + 0.5) / nz), so
// the cube's corners are the outer faces of the outer voxels, half a voxel
// beyond their centres. Everything here converts between the two forms.
// World coordinates are patient coordinates where a reader placed the
// volume: LPS millimetres (+x left, +y posterior, +z superior).
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "voxflow/data/volume.h"

namespace voxflow::python {

struct VolumeGeometry {
  glm::dvec3 origin{0.0};     // world position of voxel (0, 0, 0)'s centre (mm)
  glm::dmat3 direction{1.0};  // column a: unit world direction of increasing index a (i = x, j = y, k = z)
  glm::dvec3 spacing{1.0};    // world distance between neighbouring voxel centres along i, j, k (mm)
};

// Voxel index (i, j, k, 1) -> world: modelToWorld after index -> model.
glm::dmat4 indexToWorld(const glm::mat4& modelToWorld, glm::ivec3 dims);
VolumeGeometry geometryOf(const glm::mat4& modelToWorld, glm::ivec3 dims);
// The model-to-world of a grid of `dims` voxels placed by `g` (direction
// columns are used as given: unit length is the caller's check).
glm::mat4 modelToWorldOf(const VolumeGeometry& g, glm::ivec3 dims);

// Where each voxel axis points, one letter per axis in world (LPS) terms:
// L/R for +x/-x, P/A for +y/-y, S/I for +z/-z: the letter names where
// the axis points to ("LPS" for an identity direction, as an axial DICOM
// series usually is; "RAS" for one flipped in x and y). For oblique axes each axis gets the
// world axis it is closest to, no world axis twice (the assignment with the
// largest sum of |cosines|), as nibabel's aff2axcodes does.
std::string orientationCode(const glm::dmat3& direction);

// Why `spacing` (mm per voxel, as given) contradicts `modelToWorld`, whose
// axis lengths divided by `dims` are the spacing it implies; nullopt when
// they agree to a relative 1e-4 (float32 rounding of a reader's matrix).
std::optional<std::string> whySpacingDisagrees(glm::vec3 spacing, const glm::mat4& modelToWorld, glm::ivec3 dims);

// "(0.859375, 0.859375, 7.07)": short numbers for messages and reprs.
std::string vectorText(const glm::dvec3& v);

}  // namespace voxflow::python
