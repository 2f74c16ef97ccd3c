#include "voxflow/data/mesh.h"

#include <stdexcept>

namespace voxflow {

std::size_t Mesh::triangleCount() const {
  std::size_t n = 0;
  for (const MeshPart& p : parts_) n += p.triangleCount();
  return n;
}

std::size_t Mesh::vertexCount() const {
  std::size_t n = 0;
  for (const MeshPart& p : parts_) n += p.positions.size();
  return n;
}

Bounds Mesh::bounds() const {
  Bounds b;
  for (const MeshPart& p : parts_)
    for (const glm::vec3& v : p.positions) b.add(v);
  return b;
}

void Mesh::validate() const {
  for (std::size_t i = 0; i < parts_.size(); ++i) {
    const MeshPart& p = parts_[i];
    const std::string which = "mesh part " + std::to_string(i) + (p.name.empty() ? "" : " '" + p.name + "'");
    if (p.indices.size() % 3 != 0)
      throw std::invalid_argument(which + ": " + std::to_string(p.indices.size()) +
                                  " indices is not a whole number of triangles");
    if (p.normals.size() != p.positions.size())
      throw std::invalid_argument(which + ": " + std::to_string(p.normals.size()) + " normals for " +
                                  std::to_string(p.positions.size()) + " positions");
    for (std::uint32_t index : p.indices)
      if (index >= p.positions.size())
        throw std::invalid_argument(which + ": index " + std::to_string(index) + " out of range (" +
                                    std::to_string(p.positions.size()) + " vertices)");
  }
}

std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices) {
  std::vector<glm::vec3> normals(positions.size(), glm::vec3(0.0f));
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t a = indices[t], b = indices[t + 1], c = indices[t + 2];
    if (a >= positions.size() || b >= positions.size() || c >= positions.size()) continue;
    // The cross product's length is twice the area: larger triangles weigh more.
    const glm::vec3 n = glm::cross(positions[b] - positions[a], positions[c] - positions[a]);
    normals[a] += n;
    normals[b] += n;
    normals[c] += n;
  }
  for (glm::vec3& n : normals) {
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return normals;
}

}  // namespace voxflow
