#pragma once
// Placing a volume: readers know where voxel (i, j, k) lies in patient
// coordinates; Volume wants the transform of its unit cube (voxel centres
// at (i+0.5)/dims). These convert between the two and print the result.
#include <nlohmann/json.hpp>
#include <glm/glm.hpp>

namespace voxflow {

// Volume's model-to-world from a voxel-index-to-world affine.
glm::dmat4 indexToModelToWorld(const glm::dmat4& indexToWorld, glm::ivec3 dims);

// Volume's default placement of a grid: its physical size (dims * spacing)
// centred at the world origin, axes along the world's.
glm::mat4 defaultModelToWorld(glm::ivec3 dims, glm::vec3 spacing);

// A 4x4 matrix as JSON rows (row-major, as it is written on paper).
nlohmann::json matrixJson(const glm::dmat4& m);

// The same matrix moved so that the volume's centre is the world origin
// (orientation kept): how VolumeSource shows a volume whose file places it
// far from the origin, where the default cameras look.
glm::dmat4 centredAtOrigin(const glm::dmat4& modelToWorld);

}  // namespace voxflow
