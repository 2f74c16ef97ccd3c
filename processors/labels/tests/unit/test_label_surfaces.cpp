// LabelToMesh on label maps of known geometry: a label sphere's mesh is
// closed (every edge in exactly two triangles, Euler characteristic
// V - E + F = 2) and encloses the voxel count times the voxel volume within
// 3%, smoothed or not and with anisotropic voxels; every label gets its own
// part in its colour, a label at the border is closed too, hidden labels
// have no part, and the mesh goes through MeshWriter's glTF part by part.
#include <gmock/gmock.h>

#include <chrono>
#include <map>
#include <thread>
#include <utility>

#include "geometry/mesh_source/gltf_reader.h"
#include "geometry/mesh_writer/mesh_writer.h"
#include "labels/label_to_mesh/label_surfaces.h"
#include "labels/label_to_mesh/label_to_mesh.h"
#include "labels/tests/label_volumes.h"
#include "labels/tests/mesh_topology.h"
#include "temp_dir_test.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"
#include "voxflow/workspace/output_policy.h"

namespace voxflow::test {
namespace {

// The signed volume enclosed (divergence theorem): positive for outward-wound triangles.
double enclosedVolume(const MeshPart& part) {
  double sum = 0.0;
  for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) {
    const glm::dvec3 a(part.positions[part.indices[t]]), b(part.positions[part.indices[t + 1]]),
        c(part.positions[part.indices[t + 2]]);
    sum += glm::dot(a, glm::cross(b, c));
  }
  return sum / 6.0;
}

std::uint64_t voxelsOf(const Volume& v, std::uint32_t value) {
  std::uint64_t n = 0;
  const glm::ivec3 d = v.dimensions();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) n += v.valueAt(x, y, z) == value ? 1 : 0;
  return n;
}

TEST(LabelSurfaces, ASpheresMeshIsClosedAndHoldsItsVoxelVolume) {
  for (const float sigma : {0.0f, 1.0f}) {
    for (const glm::vec3 spacing : {glm::vec3(1.0f), glm::vec3(0.7f, 1.0f, 1.3f)}) {
      const auto v = labelSphere(40, 12.0f, spacing);
      const auto surfaces = labelSurfaces(*v, *v->labels(), sigma);
      ASSERT_EQ(surfaces.size(), 1u);
      const MeshPart& part = surfaces[0].part;
      const Topology topo = topologyOf(part);
      EXPECT_TRUE(topo.everyEdgeInTwoFaces) << "sigma " << sigma;
      EXPECT_EQ(topo.euler(), 2) << "sigma " << sigma << ": V " << topo.vertices << " E " << topo.edges << " F "
                                 << topo.faces;
      const double expected = static_cast<double>(voxelsOf(*v, 1)) * spacing.x * spacing.y * spacing.z;
      const double volume = enclosedVolume(part);
      EXPECT_NEAR(volume / expected, 1.0, 0.03) << "sigma " << sigma << " spacing " << spacing.y;
      EXPECT_EQ(part.name, "sphere");
      EXPECT_EQ(part.baseColor, glm::vec4(0.9f, 0.2f, 0.1f, 1.0f));
      EXPECT_EQ(part.normals.size(), part.positions.size());
    }
  }
}

// Label 1 a slab at x < 8 touching three faces of the grid, label 2 a cube
// inside, label 3 a cube touching the +x face.
std::shared_ptr<Volume> threeLabels() {
  return labelMap({32, 24, 24}, glm::vec3(1.0f),
                  {namedLabel(1, "slab", {1, 0, 0}), namedLabel(2, "inner", {0, 1, 0}),
                   namedLabel(3, "corner", {0, 0, 1})},
                  [](int x, int y, int z) {
                    if (x < 8) return 1;
                    if (x >= 11 && x < 19 && y >= 6 && y < 16 && z >= 6 && z < 16) return 2;
                    if (x >= 23 && y < 8 && z < 8) return 3;
                    return 0;
                  });
}

TEST(LabelSurfaces, EveryLabelIsAClosedPartOfItsOwnEvenAtTheBorder) {
  const auto v = threeLabels();
  const auto surfaces = labelSurfaces(*v, *v->labels(), 1.0f);
  ASSERT_EQ(surfaces.size(), 3u);
  for (const LabelSurface& s : surfaces) {
    const Topology topo = topologyOf(s.part);
    EXPECT_TRUE(topo.everyEdgeInTwoFaces) << s.part.name;
    EXPECT_EQ(topo.euler(), 2) << s.part.name;
    // The smoothing rounds a box's edges and corners off: it takes volume
    // there (most of the small corner box's 9 x 8 x 8), never adds any.
    const double ratio = enclosedVolume(s.part) / static_cast<double>(voxelsOf(*v, s.value));
    EXPECT_GT(ratio, 0.8) << s.part.name;
    EXPECT_LT(ratio, 1.01) << s.part.name;
    EXPECT_EQ(glm::vec3(s.part.baseColor), glm::vec3(v->labels()->find(s.value)->color)) << s.part.name;
  }
  // The parts stay where their labels are: world x of the slab below the inner cube's.
  const Bounds slab = [&] { Mesh m; m.parts().push_back(surfaces[0].part); return m.bounds(); }();
  const Bounds inner = [&] { Mesh m; m.parts().push_back(surfaces[1].part); return m.bounds(); }();
  EXPECT_LT(slab.max.x, inner.min.x);

  // Hidden and recoloured through the settings.
  const LabelStyles styles(*v->labels(),
                           labelSettings(R"([{"label": "inner", "visible": false}, {"label": 3, "opacity": 0.5}])"), "x");
  const Mesh mesh = labelMesh(surfaces, styles);
  ASSERT_EQ(mesh.parts().size(), 2u);
  EXPECT_EQ(mesh.parts()[0].name, "slab");
  EXPECT_EQ(mesh.parts()[1].name, "corner");
  EXPECT_EQ(mesh.parts()[1].baseColor, glm::vec4(0, 0, 1, 0.5f));
  EXPECT_THROW(labelSurfaces(*v, *v->labels(), -1.0f), std::invalid_argument);
}

class LabelToMeshFiles : public TempDirTest {};

TEST_F(LabelToMeshFiles, ThroughMeshWriterEachLabelIsAPrimitiveInItsColour) {
  Network net;
  net.add(std::make_unique<GivenLabels>(threeLabels()), "source");
  auto& toMesh = static_cast<LabelToMesh&>(net.add(std::make_unique<LabelToMesh>(), "mesh"));
  auto& writer = net.add(std::make_unique<MeshWriter>(), "writer");
  net.connect("source.volume", "mesh.volume");
  net.connect("mesh.mesh", "writer.mesh");
  ASSERT_FALSE(writer.property("file")->fromJson((dir_ / "labels.glb").string()).has_value());
  OutputPolicy outputs;
  outputs.allowFolder(dir_);
  EvaluationContext ctx;
  ctx.outputs = &outputs;
  Evaluator evaluator(net);
  evaluator.evaluate(ctx);
  ASSERT_TRUE(toMesh.status().isReady()) << toMesh.status().toString();
  ASSERT_TRUE(writer.status().isReady()) << writer.status().toString();
  const Mesh read = readGltf(dir_ / "labels.glb");
  ASSERT_EQ(read.parts().size(), 3u);
  EXPECT_EQ(glm::vec3(read.parts()[0].baseColor), glm::vec3(1, 0, 0));
  EXPECT_EQ(glm::vec3(read.parts()[2].baseColor), glm::vec3(0, 0, 1));
  EXPECT_EQ(toMesh.extractionCount(), 1);
  // The labels the editor lists are those the surfaces were made for.
  const auto* settings = dynamic_cast<const LabelSettingsProperty*>(toMesh.property("label_settings"));
  ASSERT_TRUE(settings && settings->available());
  EXPECT_EQ(settings->available()->size(), 3u);

  // Hiding a label only picks parts: no new extraction.
  ASSERT_FALSE(toMesh.property("label_settings")->fromJson(R"([{"label": 2, "visible": false}])").has_value());
  evaluator.evaluate(ctx);
  EXPECT_EQ(readGltf(dir_ / "labels.glb").parts().size(), 2u);
  EXPECT_EQ(toMesh.extractionCount(), 1);
  // A volume that is no label map is refused by name.
  Network plain;
  plain.add(std::make_unique<GivenLabels>(
                std::make_shared<Volume>(glm::ivec3(4), VoxelType::UInt8, std::vector<std::byte>(64))),
            "source");
  auto& m = plain.add(std::make_unique<LabelToMesh>(), "mesh");
  plain.connect("source.volume", "mesh.volume");
  auto& w = plain.add(std::make_unique<MeshWriter>(), "writer");
  plain.connect("mesh.mesh", "writer.mesh");
  Evaluator(plain).evaluate(ctx);
  EXPECT_NE(m.status().toString().find("not a label map"), std::string::npos) << m.status().toString();
  EXPECT_FALSE(dynamic_cast<const LabelSettingsProperty*>(m.property("label_settings"))->available());
  (void)w;
}

TEST(LabelToMeshDeadline, UnderADeadlineTheSurfacesAreMadeOnAThreadAndAreTheSame) {
  const auto v = threeLabels();
  Network net;
  net.add(std::make_unique<GivenLabels>(v), "source");
  auto& toMesh = static_cast<LabelToMesh&>(net.add(std::make_unique<LabelToMesh>(), "mesh"));
  net.connect("source.volume", "mesh.volume");
  EvaluationContext full;
  net.find("source")->run(full);
  EvaluationContext ctx;
  ctx.deadline = std::chrono::steady_clock::now();  // already past
  toMesh.run(ctx);
  EXPECT_TRUE(toMesh.status().isWorking()) << toMesh.status().toString();
  EXPECT_FALSE(toMesh.outport("mesh")->hasData()) << "nothing until the thread is done";
  for (int runs = 0; toMesh.hasUnfinishedWork() && runs < 5000; ++runs) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    toMesh.run(ctx);
  }
  ASSERT_TRUE(toMesh.status().isReady()) << toMesh.status().toString();
  const auto mesh = std::static_pointer_cast<const Mesh>(toMesh.outport("mesh")->anyData());
  ASSERT_TRUE(mesh);
  const auto direct = labelSurfaces(*v, LabelStyles::presentLabels(*v, "x"), 1.0f);
  ASSERT_EQ(mesh->parts().size(), direct.size());
  for (std::size_t i = 0; i < direct.size(); ++i) EXPECT_EQ(mesh->parts()[i].indices, direct[i].part.indices);
  EXPECT_EQ(toMesh.extractionCount(), 1);
}

}  // namespace
}  // namespace voxflow::test
