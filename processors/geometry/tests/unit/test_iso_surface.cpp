// IsoSurfaceExtractor on volumes of known geometry: the vertices of a
// sphere's isosurface lie within half a voxel of the sphere, its normals
// point outwards and it is closed; the label mode finds a labelled box's
// faces; properties that do not change the surface do not re-extract.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <map>
#include <utility>

#include "geometry/iso_surface_extractor/iso_surface_extractor.h"
#include "geometry/iso_surface_extractor/surface_nets.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

class GivenVolume : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenVolume", "Given volume", "Test", "Emits a given volume."};
  explicit GivenVolume(std::shared_ptr<const Volume> v) : Processor(processorInfo), volume(std::move(v)) {
    addPort(out);
  }
  std::shared_ptr<const Volume> volume;
  VolumeOutport out{"volume"};

 protected:
  void process(EvaluationContext&) override { out.setData(volume); }
};

// Collects the extractor's mesh (a sink, so the evaluator runs the chain).
class MeshSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"MeshSink", "Mesh sink", "Test", "Keeps a mesh.", true};
  MeshSink() : Processor(processorInfo) { addPort(in); }
  MeshInport in{"mesh"};
  std::shared_ptr<const Mesh> mesh;

 protected:
  void process(EvaluationContext&) override { mesh = in.data(); }
};

// A uint8 volume of dims with `spacing`; value(world position of the voxel centre).
template <class F>
std::shared_ptr<const Volume> byteVolume(glm::ivec3 dims, glm::vec3 spacing, F value) {
  std::vector<std::byte> bytes(static_cast<std::size_t>(dims.x) * dims.y * dims.z);
  const glm::vec3 extent = glm::vec3(dims) * spacing;
  std::size_t i = 0;
  for (int z = 0; z < dims.z; ++z)
    for (int y = 0; y < dims.y; ++y)
      for (int x = 0; x < dims.x; ++x)
        bytes[i++] = static_cast<std::byte>(value((glm::vec3(x, y, z) + 0.5f) * spacing - 0.5f * extent));
  return std::make_shared<const Volume>(dims, VoxelType::UInt8, std::move(bytes), spacing);
}

struct Fixture {
  explicit Fixture(std::shared_ptr<const Volume> v) {
    net.add(std::make_unique<GivenVolume>(std::move(v)), "source");
    extractor = static_cast<IsoSurfaceExtractor*>(&net.add(std::make_unique<IsoSurfaceExtractor>(), "iso"));
    sink = static_cast<MeshSink*>(&net.add(std::make_unique<MeshSink>(), "sink"));
    net.connect("source.volume", "iso.volume");
    net.connect("iso.mesh", "sink.mesh");
  }
  void set(const std::string& id, const nlohmann::json& value) {
    auto err = extractor->property(id)->fromJson(value);
    ASSERT_FALSE(err.has_value()) << *err;
  }
  const Mesh& run() {
    EvaluationContext ctx;
    Evaluator(net).evaluate(ctx);
    EXPECT_TRUE(extractor->status().isReady()) << extractor->status().toString();
    static const Mesh empty;
    return sink->mesh ? *sink->mesh : empty;
  }
  Network net;
  IsoSurfaceExtractor* extractor;
  MeshSink* sink;
};

// Every edge of a closed, consistently wound surface is used once in each direction.
void expectClosed(const MeshPart& p) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for (std::size_t t = 0; t < p.indices.size(); t += 3)
    for (int k = 0; k < 3; ++k) ++edges[{p.indices[t + k], p.indices[t + (k + 1) % 3]}];
  int bad = 0;
  for (const auto& [e, count] : edges)
    if (count != 1 || edges.count({e.second, e.first}) == 0 || edges.at({e.second, e.first}) != 1) ++bad;
  EXPECT_EQ(bad, 0) << "edges not shared by exactly two oppositely wound triangles";
}

TEST(IsoSurface, SphereVerticesWithinHalfAVoxel) {
  // A smooth radial ramp (value 100 on the sphere, 10 per voxel inwards) on
  // an anisotropic grid, centred off the grid's centre.
  const glm::vec3 spacing{1.0f, 1.2f, 1.5f};
  const glm::vec3 centre{3.0f, -2.0f, 4.0f};
  const float radius = 18.0f;
  auto volume = byteVolume({64, 56, 48}, spacing, [&](glm::vec3 p) {
    return std::clamp(100.0f + 10.0f * (radius - glm::length(p - centre)), 0.0f, 255.0f);
  });
  Fixture f(volume);
  const glm::dvec2 range = volume->valueRange();
  f.set("iso_value", (100.0 - range.x) / (range.y - range.x));
  const Mesh& mesh = f.run();
  ASSERT_EQ(mesh.parts().size(), 1u);
  const MeshPart& part = mesh.parts()[0];
  ASSERT_GT(part.positions.size(), 1000u);
  // Half a voxel: the smallest voxel side, 1 mm, is the strict choice.
  const float halfVoxel = 0.5f * std::min({spacing.x, spacing.y, spacing.z});
  float worst = 0.0f;
  int inward = 0;
  for (std::size_t i = 0; i < part.positions.size(); ++i) {
    const glm::vec3 d = part.positions[i] - centre;
    worst = std::max(worst, std::abs(glm::length(d) - radius));
    if (glm::dot(part.normals[i], glm::normalize(d)) < 0.9f) ++inward;
  }
  std::printf("sphere isosurface: %zu vertices, farthest %.3f mm from the sphere (half voxel %.2f mm)\n",
              part.positions.size(), worst, halfVoxel);
  EXPECT_LT(worst, halfVoxel) << "farthest vertex from the sphere, mm";
  EXPECT_EQ(inward, 0) << "normals more than 25 degrees off the outward radial direction";
  expectClosed(part);
}

TEST(IsoSurface, LabelModeOutlinesALabelledBox) {
  // Label 7 fills world x in [-10, 10], y in [-6, 6], z in [-4, 4]; another
  // label (9) next to it must not be taken.
  auto volume = byteVolume({40, 40, 40}, glm::vec3(1.0f), [](glm::vec3 p) {
    if (std::abs(p.x) < 10 && std::abs(p.y) < 6 && std::abs(p.z) < 4) return 7.0f;
    if (p.x > 12) return 9.0f;
    return 0.0f;
  });
  Fixture f(volume);
  f.set("mode", "label");
  f.set("label", 7.0);
  f.set("label_tolerance", 0.5);
  const Mesh& mesh = f.run();
  ASSERT_EQ(mesh.parts().size(), 1u);
  const Bounds b = mesh.bounds();
  // Voxel centres inside run from +-9.5 (x); the boundary of the mask lies
  // halfway to the next voxel centre: at +-10, +-6, +-4.
  EXPECT_NEAR(b.min.x, -10.0, 0.51);
  EXPECT_NEAR(b.max.x, 10.0, 0.51);
  EXPECT_NEAR(b.max.y, 6.0, 0.51);
  EXPECT_NEAR(b.min.z, -4.0, 0.51);
  expectClosed(mesh.parts()[0]);
}

TEST(IsoSurface, ColourChangeDoesNotReExtract) {
  auto volume = byteVolume({16, 16, 16}, glm::vec3(1.0f), [](glm::vec3 p) { return glm::length(p) < 5 ? 200.0f : 0.0f; });
  Fixture f(volume);
  f.run();
  EXPECT_EQ(f.extractor->extractionCount(), 1);
  f.set("color", nlohmann::json::array({1.0, 0.0, 0.0, 1.0}));
  const Mesh& mesh = f.run();
  EXPECT_EQ(f.extractor->extractionCount(), 1);
  EXPECT_EQ(mesh.parts()[0].baseColor, glm::vec4(1, 0, 0, 1));
  f.set("iso_value", 0.3);
  f.run();
  EXPECT_EQ(f.extractor->extractionCount(), 2);
}

TEST(IsoSurface, TooSmallVolumeIsAnError) {
  auto volume = byteVolume({1, 8, 8}, glm::vec3(1.0f), [](glm::vec3) { return 0.0f; });
  Fixture f(volume);
  EvaluationContext ctx;
  Evaluator(f.net).evaluate(ctx);
  EXPECT_TRUE(f.extractor->status().isError());
  EXPECT_NE(f.extractor->status().reason().find("at least 2 voxels"), std::string::npos);
}

}  // namespace
}  // namespace voxflow::test
