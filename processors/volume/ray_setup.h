#pragma once
// The set-up of the eye rays that the ray casters of this module
// (RayCaster, MultiChannelRayCaster) march: what the C++ side computes once
// per picture and hands to volume/ray_setup.glsl, which builds each pixel's
// ray from it. Kept in one place so that both renderers put the same
// samples at the same places: a multi-channel picture of one channel lines
// up with the RayCaster's picture of that channel to the sample.
//
// Conventions (raycaster.h, "Geometry"): the volume's model space is the
// unit cube, placed by Volume::modelToWorld(); t along a ray is the world
// distance from the eye; depth is linear in t between depthRange().
#include <glm/glm.hpp>

#include "voxflow/properties/camera.h"
#include "voxflow/gl/program.h"

namespace voxflow::ray_setup {

// Gradient magnitude (normalised value per smallest voxel side) at which
// gradient shading is fully on; flatter regions fade to unshaded, where a
// gradient has no direction worth lighting.
constexpr float kGradientReferencePerVoxel = 0.02f;

// (near, far) distances from `camera`'s eye to the bounding sphere of
// `modelToWorld`'s unit cube, near >= camera.nearPlane, far > near.
glm::vec2 depthRange(const Camera& camera, const glm::mat4& modelToWorld);

// World distance between samples: the smallest voxel side / rate.
float stepLength(const glm::mat4& modelToWorld, glm::ivec3 dims, float samplingRate);

// Central differences in voxel steps (f(i+1) - f(i-1) per axis) to the world
// gradient: the model gradient is dims * the index gradient, and a gradient
// transforms by the inverse transpose of model-to-world.
glm::mat3 gradientToWorldMatrix(const glm::mat4& modelToWorld, glm::ivec3 dims);

// Sets ray_setup.glsl's uniforms for a picture of `size` pixels of the
// volume placed by `modelToWorld` seen by `camera`: eye, camForward,
// camRight, camUp, tanHalfFov, nearFarPlane, worldToModel and depthRange
// (`depthRange`, usually depthRange() above).
void setCameraUniforms(const gl::Program& program, const Camera& camera, glm::ivec2 size,
                       const glm::mat4& modelToWorld, glm::vec2 depthRange);

}  // namespace voxflow::ray_setup
