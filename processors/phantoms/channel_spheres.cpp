#include "phantoms/channel_spheres.h"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "phantoms/rasterize.h"

namespace voxflow {

VolumeSequence makeChannelSpheres(int size, const ChannelSpheresGeometry& g) {
  if (size < 8) throw std::invalid_argument("makeChannelSpheres: size " + std::to_string(size) + " is below 8");
  const float perUnit = static_cast<float>(size);
  const std::size_t count = static_cast<std::size_t>(size) * size * size;
  constexpr std::size_t kChannels = 3;
  std::vector<std::byte> voxels(count * kChannels, std::byte{0});
  for (std::size_t c = 0; c < kChannels; ++c) {
    // Each sphere is painted on a grid of its own (the rasteriser's n^3
    // layout), then interleaved into its channel.
    std::vector<std::byte> grid = phantom_raster::blankGrid(size);
    const Ellipsoid& sphere = g.spheres[c];
    phantom_raster::forEachVoxelNear(phantom_raster::cells(grid), size, sphere.bounds(),
                                     [&](std::uint8_t& v, glm::vec3 p) {
                                       phantom_raster::paintMax(v, g.peaks[c],
                                                                phantom_raster::coverage(sphere.signedDistance(p), perUnit));
                                     });
    for (std::size_t i = 0; i < count; ++i) voxels[i * kChannels + c] = grid[i];
  }
  auto volume = std::make_shared<const Volume>(glm::ivec3(size), VoxelType::UInt8, static_cast<int>(kChannels),
                                               std::move(voxels), glm::vec3(g.worldSize / perUnit));
  return VolumeSequence({volume}, {0.0});
}

}  // namespace voxflow
