#pragma once
// A transfer function as the lookup table the ray casters of this module
// read per sample (RayCaster: one row; MultiChannelRayCaster: one row per
// channel), built here once so that both classify a value identically.
//
// The table has kTransferTableSize entries over the normalised value [0,1],
// read with GL_NEAREST (one texel per lookup, the cheapest fetch on
// llvmpipe): 4096 entries put each value within 1/8190 of its entry. A
// normalised value n reads the entry at n * kTableScale + kTableOffset.
#include <cstdint>
#include <vector>

#include "voxflow/properties/transfer_function.h"

namespace voxflow::transfer_table {

constexpr int kTransferTableSize = 4096;
constexpr float kTableScale = (kTransferTableSize - 1.0f) / kTransferTableSize;
constexpr float kTableOffset = 0.5f / kTransferTableSize;

// For compositing (read once per sample): RGBA8 texels, colour as it is and
// in alpha the square root of the opacity per step, 1 - (1 - a)^(1 / rate)
// for a key alpha a meant for a slab one voxel thick and `samplingRate`
// samples per voxel. 8 bits a channel is the cheapest fetch; the square root
// keeps the small per-step opacities precise (the shader squares it).
std::vector<std::uint8_t> compositingTexels(const TransferFunction& tf, float samplingRate);

// For maximum intensity and isosurfaces (read once per pixel): RGBA32F
// texels, colour and opacity as the function gives them.
std::vector<float> exactTexels(const TransferFunction& tf);

}  // namespace voxflow::transfer_table
