#pragma once
// Empty-space maps for the ray casters: from a volume's BrickRanges and what
// a renderer shows (a transfer function, an iso value, a MIP's current
// maximum), which bricks can be skipped, and how far.
//
// A map holds, per brick, the Chebyshev distance in bricks to the nearest
// brick that must be sampled: 0 for such a brick, d > 0 when every brick
// within d - 1 of it (a cube of 2d - 1 bricks on a side) may be skipped, so a
// ray can leap to where it leaves that cube without missing anything. The
// distance is capped at 255 (one byte per brick, the map's texture format).
//
// All values here are normalised (the volume's dataRange() to [0,1], what
// transfer functions see): `toNormalized` maps a stored value v to
// v * x + y (VolumeTextures::valueMapping composed with the texture's divisor,
// see normalizedMapping).
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/data/brick_ranges.h"

namespace voxflow {

// stored value -> normalised value, as Volume::normalizedAt (constant volume: 0).
glm::vec2 normalizedMapping(const Volume& volume);

// Bricks that hold a visible sample: some entry of `alphaTable` (the
// transfer function's opacity table over [0,1], entry i at value
// i / (size - 1), read nearest) within the brick's range is non-zero. One
// entry of margin on each side covers the rounding of the shader's lookup.
std::vector<std::uint8_t> bricksVisibleIn(const BrickRanges& ranges, glm::vec2 toNormalized,
                                          std::span<const std::uint8_t> alphaTable);
// Bricks whose maximum reaches `threshold` (ISO: those that can hold the surface).
std::vector<std::uint8_t> bricksReaching(const BrickRanges& ranges, glm::vec2 toNormalized, float threshold);
// Bricks whose maximum exceeds `level` (MIP: those that could raise a
// maximum of `level`; the others may be skipped once a ray's maximum is at
// least `level`).
std::vector<std::uint8_t> bricksAbove(const BrickRanges& ranges, glm::vec2 toNormalized, float level);

// The four MIP levels: quantiles (1/4, 1/2, 3/4, 15/16) of the bricks'
// normalised maxima, ascending. A ray whose maximum reaches level k skips
// the bricks that cannot exceed it.
std::array<float, 4> mipLevels(const BrickRanges& ranges, glm::vec2 toNormalized);

// Per brick: 0 where `mustSample` is non-zero, else the Chebyshev distance to
// the nearest such brick, capped at 255 (255 everywhere when there is none).
std::vector<std::uint8_t> chebyshevDistances(glm::ivec3 bricks, std::span<const std::uint8_t> mustSample);

}  // namespace voxflow
