#include "labels/label_to_mesh/label_surfaces.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_transform.hpp>

#include "geometry/iso_surface_extractor/surface_nets.h"
#include "labels/label_voxels.h"

namespace voxflow {
namespace {

struct Box {
  glm::ivec3 lo{std::numeric_limits<int>::max()};
  glm::ivec3 hi{std::numeric_limits<int>::min()};
  void add(glm::ivec3 p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
};

std::vector<float> gaussianKernel(float sigma) {
  const int radius = static_cast<int>(std::ceil(3.0f * sigma));
  std::vector<float> k(static_cast<std::size_t>(2 * radius + 1));
  float sum = 0.0f;
  for (int i = -radius; i <= radius; ++i) sum += k[static_cast<std::size_t>(i + radius)] = std::exp(-0.5f * i * i / (sigma * sigma));
  for (float& w : k) w /= sum;
  return k;
}

// Separable convolution of `g` with `kernel` along each axis; values beyond
// the grid are 0 (outside the label).
void convolve(ScalarGrid& g, const std::vector<float>& kernel) {
  const int radius = static_cast<int>(kernel.size() / 2);
  const glm::ivec3 n = g.dims;
  std::vector<float> tmp(g.values.size());
  for (int axis = 0; axis < 3; ++axis) {
    const std::size_t stride = axis == 0 ? 1 : axis == 1 ? static_cast<std::size_t>(n.x)
                                                         : static_cast<std::size_t>(n.x) * n.y;
    for (int z = 0; z < n.z; ++z)
      for (int y = 0; y < n.y; ++y)
        for (int x = 0; x < n.x; ++x) {
          const int i = axis == 0 ? x : axis == 1 ? y : z;
          const std::size_t at = (static_cast<std::size_t>(z) * n.y + y) * n.x + x;
          const int a = std::max(-radius, -i), b = std::min(radius, n[axis] - 1 - i);
          float sum = 0.0f;
          for (int k = a; k <= b; ++k)
            sum += kernel[static_cast<std::size_t>(k + radius)] *
                   g.values[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(at) + k * static_cast<std::ptrdiff_t>(stride))];
          tmp[at] = sum;
        }
    g.values.swap(tmp);
  }
}

}  // namespace

std::vector<LabelSurface> labelSurfaces(const Volume& volume, const LabelTable& labels, float sigma,
                                        const std::function<bool()>& cancelled) {
  if (!std::isfinite(sigma) || sigma < 0.0f)
    throw std::invalid_argument("labelSurfaces: smoothing " + std::to_string(sigma) + " must be a finite sigma >= 0");
  const glm::ivec3 dims = volume.dimensions();
  std::vector<LabelSurface> surfaces;
  const int margin = static_cast<int>(std::ceil(3.0f * sigma)) + 1;
  const std::vector<float> kernel = sigma > 0.0f ? gaussianKernel(sigma) : std::vector<float>{};
  // Voxel centre i lies at model (i + 0.5) / dims.
  const glm::mat4 indexToModel =
      glm::scale(glm::translate(glm::mat4(1.0f), 0.5f / glm::vec3(dims)), 1.0f / glm::vec3(dims));
  // Layer by layer (one in most label maps; overlapping segments lie in
  // layers of their own, label_table.h).
  for (int layer = 0; layer < volume.channels(); ++layer) {
    const std::vector<std::uint32_t> values = labelValuesOfLayer(volume, layer);

    // The one pass: every label's bounding box.
    std::map<std::uint32_t, Box> boxes;
    for (const Label& l : labels.labels())
      if (l.layer == layer) boxes[l.value];
    if (boxes.empty()) continue;
    {
      std::size_t i = 0;
      auto last = boxes.end();
      std::uint32_t lastValue = std::numeric_limits<std::uint32_t>::max();
      for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
          for (int x = 0; x < dims.x; ++x, ++i) {
            const std::uint32_t v = values[i];
            if (v != lastValue) {  // runs of one label are the rule: one look-up per run
              last = boxes.find(v);
              lastValue = v;
            }
            if (last != boxes.end()) last->second.add({x, y, z});
          }
    }

    for (const auto& [value, box] : boxes) {
      if (cancelled && cancelled()) return surfaces;
      if (box.lo.x > box.hi.x) continue;  // not present
      const Label& label = *labels.find(value, layer);
      // The box with the margin, reaching beyond the volume where the label
      // touches its border (those voxels are outside the label).
      const glm::ivec3 lo = box.lo - margin, hi = box.hi + margin;
      ScalarGrid grid;
      grid.dims = hi - lo + 1;
      grid.values.assign(static_cast<std::size_t>(grid.dims.x) * grid.dims.y * grid.dims.z, 0.0f);
      for (int z = std::max(lo.z, 0); z <= std::min(hi.z, dims.z - 1); ++z)
        for (int y = std::max(lo.y, 0); y <= std::min(hi.y, dims.y - 1); ++y)
          for (int x = std::max(lo.x, 0); x <= std::min(hi.x, dims.x - 1); ++x)
            if (values[(static_cast<std::size_t>(z) * dims.y + y) * dims.x + x] == value)
              grid.values[(static_cast<std::size_t>(z - lo.z) * grid.dims.y + (y - lo.y)) * grid.dims.x +
                          (x - lo.x)] = 1.0f;
      if (!kernel.empty()) convolve(grid, kernel);
      const glm::mat4 cropToIndex = glm::translate(glm::mat4(1.0f), glm::vec3(lo));
      MeshPart part = extractSurfaceNets(grid, 0.5f, volume.modelToWorld() * indexToModel * cropToIndex);
      if (part.indices.empty()) continue;  // smoothed away (a label thinner than the smoothing)
      part.name = label.name;
      part.baseColor = label.color;
      surfaces.push_back({value, layer, std::move(part)});
    }
  }
  return surfaces;
}

Mesh labelMesh(const std::vector<LabelSurface>& surfaces, const LabelStyles& styles) {
  Mesh mesh;
  for (const LabelSurface& s : surfaces) {
    const LabelStyle* style = styles.find(s.value, s.layer);
    if (!style || !style->visible) continue;
    MeshPart part = s.part;
    part.name = style->name;
    part.baseColor = glm::vec4(style->color, style->opacity);
    mesh.parts().push_back(std::move(part));
  }
  return mesh;
}

}  // namespace voxflow
