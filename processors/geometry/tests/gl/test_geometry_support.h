#pragma once
// Shared set-up of the geometry GL tests: a processor that hands out a given
// Mesh, a UV sphere of known centre and radius, and a network
// "mesh -> GeometryRenderer -> Canvas" (the composition tests add a volume
// and a RayCaster through test_raycaster_support.h).
#include <cmath>
#include <memory>

#include "geometry/geometry_renderer/geometry_renderer.h"
#include "volume/tests/gl/test_raycaster_support.h"
#include "voxflow/ports/mesh_port.h"

namespace voxflow::test {

class GivenMesh : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenMesh", "Given mesh", "Test", "Emits a given mesh."};
  explicit GivenMesh(std::shared_ptr<const Mesh> m = nullptr) : Processor(processorInfo), mesh(std::move(m)) {
    addPort(out);
  }
  void setMesh(std::shared_ptr<const Mesh> m) {
    mesh = std::move(m);
    invalidate();
  }
  std::shared_ptr<const Mesh> mesh;
  MeshOutport out{"mesh"};

 protected:
  void process(EvaluationContext&) override { out.setData(mesh); }
};

// A UV sphere (rings x segments quads, outward winding and exact normals).
inline MeshPart uvSphere(glm::vec3 centre, float radius, glm::vec4 color, int rings = 96, int segments = 192) {
  MeshPart p;
  p.baseColor = color;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r) {
    const float theta = pi * r / rings;
    for (int s = 0; s <= segments; ++s) {
      const float phi = 2.0f * pi * s / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      p.positions.push_back(centre + radius * n);
      p.normals.push_back(n);
    }
  }
  auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
      // Counter-clockwise seen from outside (theta down from +y, phi from +x towards +z).
      p.indices.insert(p.indices.end(), {at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r + 1, s)});
  return p;
}

inline std::shared_ptr<const Mesh> meshOf(std::vector<MeshPart> parts) {
  auto m = std::make_shared<Mesh>();
  m->parts() = std::move(parts);
  return m;
}

// Where the ray of pixel (x, y) of an n x n image first meets a sphere: the
// eye distance, or a negative number for a miss.
inline double sphereHit(const Camera& cam, int x, int y, int w, int h, glm::dvec3 centre, double radius) {
  const float aspect = static_cast<float>(w) / static_cast<float>(h);
  const glm::dvec3 dir(cam.rayDirection({(x + 0.5f) / w, (y + 0.5f) / h}, aspect));
  const glm::dvec3 oc = glm::dvec3(cam.eye) - centre;
  const double b = glm::dot(oc, dir);
  const double disc = b * b - (glm::dot(oc, oc) - radius * radius);
  return disc <= 0.0 ? -1.0 : -b - std::sqrt(disc);
}

}  // namespace voxflow::test
