#pragma once
// A triangle mesh in world coordinates (mm): the data of mesh ports.
//
// A Mesh is a list of parts; each part is one indexed triangle list with its
// own base colour (RGBA, straight alpha: the opacity). A glTF primitive
// becomes one part, with its node's transform already applied, so that a
// consumer never needs the scene graph; an isosurface is one part.
//
// Immutable once on a port (ports carry std::shared_ptr<const Mesh>). No GL:
// the GeometryRenderer uploads it.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

struct MeshPart {
  std::string name;
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;         // unit, one per position
  std::vector<std::uint32_t> indices;     // three per triangle, each < positions.size()
  glm::vec4 baseColor{0.8f, 0.8f, 0.8f, 1.0f};

  std::size_t triangleCount() const { return indices.size() / 3; }
};

// The axis-aligned bounds of a set of points; empty() when there are none.
struct Bounds {
  glm::vec3 min{1e30f};
  glm::vec3 max{-1e30f};
  bool empty() const { return min.x > max.x; }
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return empty() ? 0.0f : 0.5f * glm::length(max - min); }
  void add(glm::vec3 p) {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
};

class Mesh {
 public:
  std::vector<MeshPart>& parts() { return parts_; }
  const std::vector<MeshPart>& parts() const { return parts_; }
  std::size_t triangleCount() const;
  std::size_t vertexCount() const;
  Bounds bounds() const;

  // Throws std::invalid_argument naming the part and the problem when a part
  // has an index out of range, a count of indices that is not a multiple of
  // three, or normals that do not match the positions.
  void validate() const;

 private:
  std::vector<MeshPart> parts_;
};

// Area-weighted vertex normals of a triangle list (what a file without
// normals gets): each vertex the normalised sum of its triangles' cross
// products. A vertex of no (or only degenerate) triangles gets (0,0,1).
std::vector<glm::vec3> computeVertexNormals(const std::vector<glm::vec3>& positions,
                                            const std::vector<std::uint32_t>& indices);

}  // namespace voxflow
