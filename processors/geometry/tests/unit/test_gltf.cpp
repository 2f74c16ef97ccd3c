// glTF in and out: a mesh written by MeshWriter (.glb and .gltf) reads back
// through MeshSource as the same mesh, bit for bit; a hand-made file with an
// external buffer, node transforms and no normals reads with the
// transforms applied and outward normals computed; broken and unsupported
// files fail with the reason, as the processor's status; a glTF written by
// another tool (glTF Transform, fetched by scripts/fetch-data.sh) loads.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "geometry/mesh_source/gltf_reader.h"
#include "geometry/mesh_source/mesh_source.h"
#include "geometry/mesh_writer/gltf_writer.h"
#include "voxflow/workspace/output_policy.h"
#include "geometry/mesh_writer/mesh_writer.h"
#include "temp_dir_test.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/graph/network.h"

namespace voxflow::test {
namespace {

// A closed tetrahedron (outward winding) plus a translucent second part.
Mesh sampleMesh() {
  Mesh mesh;
  MeshPart a;
  a.name = "tetra";
  a.positions = {{0, 0, 0}, {10, 0, 0}, {0, 10, 0}, {0, 0, 10}};
  a.indices = {0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3};
  a.normals = computeVertexNormals(a.positions, a.indices);
  a.baseColor = {0.9f, 0.3f, 0.2f, 1.0f};
  MeshPart b;
  b.name = "quad";
  b.positions = {{-5, -5, 20}, {5, -5, 20}, {5, 5, 20}, {-5, 5, 20}};
  b.indices = {0, 1, 2, 0, 2, 3};
  b.normals = computeVertexNormals(b.positions, b.indices);
  b.baseColor = {0.2f, 0.4f, 1.0f, 0.5f};
  mesh.parts() = {a, b};
  return mesh;
}

void expectSameMesh(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.parts().size(), actual.parts().size());
  for (std::size_t i = 0; i < expected.parts().size(); ++i) {
    const MeshPart& e = expected.parts()[i];
    const MeshPart& a = actual.parts()[i];
    EXPECT_EQ(e.name, a.name);
    EXPECT_EQ(e.positions, a.positions);
    EXPECT_EQ(e.normals, a.normals);
    EXPECT_EQ(e.indices, a.indices);
    EXPECT_EQ(e.baseColor, a.baseColor);
  }
}

std::string base64(const std::vector<unsigned char>& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    unsigned v = bytes[i] << 16;
    if (i + 1 < bytes.size()) v |= bytes[i + 1] << 8;
    if (i + 2 < bytes.size()) v |= bytes[i + 2];
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? table[v & 63] : '=';
  }
  return out;
}

// A unit right triangle's buffer: 3 float positions, then 3 uint16 indices.
std::vector<unsigned char> triangleBuffer(std::uint16_t lastIndex = 2) {
  const float positions[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  const std::uint16_t indices[3] = {0, 1, lastIndex};
  std::vector<unsigned char> bytes(sizeof positions + sizeof indices);
  std::memcpy(bytes.data(), positions, sizeof positions);
  std::memcpy(bytes.data() + sizeof positions, indices, sizeof indices);
  return bytes;
}

// A glTF document for triangleBuffer() under `uri`, one node with `node`'s
// transform members; tests edit the JSON to break it.
nlohmann::json triangleGltf(const std::string& uri, std::size_t bufferLength, const nlohmann::json& node) {
  nlohmann::json n = node;
  n["mesh"] = 0;
  return {
      {"asset", {{"version", "2.0"}}},
      {"scene", 0},
      {"scenes", {{{"nodes", {0}}}}},
      {"nodes", {n}},
      {"meshes", {{{"name", "triangle"}, {"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}, {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
        {{"bufferView", 1}, {"componentType", 5123}, {"count", 3}, {"type", "SCALAR"}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}}, {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 6}}}},
      {"buffers", {{{"uri", uri}, {"byteLength", bufferLength}}}}};
}

class Gltf : public TempDirTest {
 protected:
  std::filesystem::path writeBytes(const std::string& name, const std::vector<unsigned char>& bytes) {
    return write(name, std::string(bytes.begin(), bytes.end()));
  }
  // The reader's message for a file made of `doc`, or "" when it loads.
  std::string errorOf(const nlohmann::json& doc, const std::string& name = "broken.gltf") {
    const auto path = write(name, doc.dump());
    try {
      readGltf(path);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(Gltf, GlbRoundTripIsTheSameMesh) {
  const Mesh mesh = sampleMesh();
  writeGltf(mesh, dir_ / "mesh.glb");
  std::ifstream in(dir_ / "mesh.glb", std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
  expectSameMesh(mesh, readGltf(dir_ / "mesh.glb"));
}

TEST_F(Gltf, EmbeddedGltfRoundTripIsTheSameMesh) {
  const Mesh mesh = sampleMesh();
  writeGltf(mesh, dir_ / "mesh.gltf");
  std::ifstream in(dir_ / "mesh.gltf");
  const nlohmann::json doc = nlohmann::json::parse(in);
  ASSERT_EQ(doc["buffers"].size(), 1u);
  EXPECT_EQ(doc["buffers"][0]["uri"].get<std::string>().rfind("data:", 0), 0u) << "buffer is embedded";
  expectSameMesh(mesh, readGltf(dir_ / "mesh.gltf"));
}

TEST_F(Gltf, ThroughTheProcessorsTheMeshIsTheSame) {
  // MeshSource(file) -> MeshWriter(copy.glb), then MeshSource(copy.glb).
  writeGltf(sampleMesh(), dir_ / "a.gltf");
  Network net;
  auto& source = net.add(std::make_unique<MeshSource>(), "source");
  auto& writer = static_cast<MeshWriter&>(net.add(std::make_unique<MeshWriter>(), "writer"));
  net.connect("source.mesh", "writer.mesh");
  ASSERT_FALSE(source.property("file")->fromJson((dir_ / "a.gltf").string()).has_value());
  ASSERT_FALSE(writer.property("file")->fromJson((dir_ / "copy.glb").string()).has_value());
  OutputPolicy outputs;
  outputs.allowFolder(dir_);
  EvaluationContext ctx;
  ctx.outputs = &outputs;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(writer.status().isReady()) << writer.status().toString();
  EXPECT_EQ(writer.writeCount(), 1);
  expectSameMesh(sampleMesh(), readGltf(dir_ / "copy.glb"));
}

TEST_F(Gltf, ExternalBufferNodeTransformsAndComputedNormals) {
  writeBytes("tri.bin", triangleBuffer());
  // A parent scales by 10, its child turns 90 degrees about x and moves by (5,0,0).
  nlohmann::json doc = triangleGltf("tri.bin", 42, nlohmann::json::object());
  doc["nodes"] = {{{"scale", {10, 10, 10}}, {"children", {1}}},
                  {{"mesh", 0}, {"translation", {5, 0, 0}}, {"rotation", {0.70710678, 0, 0, 0.70710678}}}};
  const auto path = write("tri.gltf", doc.dump());
  const Mesh mesh = readGltf(path);
  ASSERT_EQ(mesh.parts().size(), 1u);
  const MeshPart& p = mesh.parts()[0];
  EXPECT_EQ(p.name, "triangle");
  ASSERT_EQ(p.positions.size(), 3u);
  // World = S(10) * (T(5,0,0) * R_x(90)) * local: y goes to z.
  const glm::vec3 expected[3] = {{50, 0, 0}, {60, 0, 0}, {50, 0, 10}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.positions[i][k], expected[i][k], 1e-4) << i << "," << k;
  // The triangle faced +z (counter-clockwise seen from +z); turned, it faces -y.
  for (const glm::vec3& n : p.normals) {
    EXPECT_NEAR(n.x, 0.0, 1e-5);
    EXPECT_NEAR(n.y, -1.0, 1e-5);
    EXPECT_NEAR(n.z, 0.0, 1e-5);
  }
  EXPECT_EQ(p.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST_F(Gltf, EmbeddedDataUriBufferLoads) {
  const auto bytes = triangleBuffer();
  const auto doc = triangleGltf("data:application/octet-stream;base64," + base64(bytes), bytes.size(), {});
  const auto path = write("embedded.gltf", doc.dump());
  EXPECT_EQ(readGltf(path).triangleCount(), 1u);
}

TEST_F(Gltf, MissingFileNamesIt) {
  try {
    readGltf(dir_ / "nope.glb");
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("no such file"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("nope.glb"), std::string::npos) << e.what();
  }
}

TEST_F(Gltf, TruncatedGlbFails) {
  writeGltf(sampleMesh(), dir_ / "whole.glb");
  std::ifstream in(dir_ / "whole.glb", std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto path = write("cut.glb", bytes.substr(0, bytes.size() / 2));
  try {
    readGltf(path);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("cut.glb"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not a valid glTF binary"), std::string::npos) << e.what();
  }
}

TEST_F(Gltf, OutOfRangeIndexFails) {
  writeBytes("tri.bin", triangleBuffer(7));
  const std::string e = errorOf(triangleGltf("tri.bin", 42, {}));
  EXPECT_NE(e.find("index 7"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
}

TEST_F(Gltf, OutOfRangeAccessorFails) {
  writeBytes("tri.bin", triangleBuffer());
  nlohmann::json doc = triangleGltf("tri.bin", 42, {});
  doc["meshes"][0]["primitives"][0]["indices"] = 9;
  const std::string e = errorOf(doc);
  // tinygltf or the reader catches it; either way the message says which.
  EXPECT_NE(e.find("indices accessor"), std::string::npos) << e;
  EXPECT_NE(e.find("out of"), std::string::npos) << e;
}

TEST_F(Gltf, AccessorPastItsBufferViewFails) {
  writeBytes("tri.bin", triangleBuffer());
  nlohmann::json doc = triangleGltf("tri.bin", 42, {});
  doc["accessors"][0]["count"] = 300;
  const std::string e = errorOf(doc);
  EXPECT_NE(e.find("POSITION accessor 0 (300 elements)"), std::string::npos) << e;
}

TEST_F(Gltf, AbsentBufferFails) {
  const std::string e = errorOf(triangleGltf("missing.bin", 42, {}));
  EXPECT_NE(e.find("broken.gltf"), std::string::npos) << e;
  EXPECT_NE(e.find("missing.bin"), std::string::npos) << e;
}

TEST_F(Gltf, BufferOutsideTheFilesFolderIsRefused) {
  std::filesystem::create_directories(dir_ / "sub");
  writeBytes("tri.bin", triangleBuffer());
  const auto path = dir_ / "sub" / "escape.gltf";
  std::ofstream(path) << triangleGltf("../tri.bin", 42, {}).dump();
  try {
    readGltf(path);
    FAIL() << "read a buffer outside the file's folder";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("must lie in the glTF file's folder"), std::string::npos) << e.what();
  }
}

TEST_F(Gltf, RequiredExtensionFails) {
  writeBytes("tri.bin", triangleBuffer());
  nlohmann::json doc = triangleGltf("tri.bin", 42, {});
  doc["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  doc["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  const std::string e = errorOf(doc);
  EXPECT_NE(e.find("KHR_draco_mesh_compression"), std::string::npos) << e;
  EXPECT_NE(e.find("not supported"), std::string::npos) << e;
}

TEST_F(Gltf, NotGltfAtAllFails) {
  const auto path = write("junk.gltf", "this is not json");
  EXPECT_THROW(readGltf(path), std::runtime_error);
}

TEST_F(Gltf, MeshWriterWritesOnlyWhereTheUserAllowed) {
  writeGltf(sampleMesh(), dir_ / "a.gltf");
  std::filesystem::create_directories(dir_ / "out");
  Network net;
  auto& source = net.add(std::make_unique<MeshSource>(), "source");
  auto& writer = static_cast<MeshWriter&>(net.add(std::make_unique<MeshWriter>(), "writer"));
  net.connect("source.mesh", "writer.mesh");
  ASSERT_FALSE(source.property("file")->fromJson((dir_ / "a.gltf").string()).has_value());
  ASSERT_FALSE(writer.property("file")->fromJson((dir_ / "elsewhere.glb").string()).has_value());
  OutputPolicy outputs;
  outputs.allowFolder(dir_ / "out");
  EvaluationContext ctx;
  ctx.outputs = &outputs;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(writer.status().isError());
  EXPECT_NE(writer.status().reason().find("elsewhere.glb"), std::string::npos) << writer.status().toString();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "elsewhere.glb"));
  // A relative name goes inside the allowed folder.
  ASSERT_FALSE(writer.property("file")->fromJson("inside.glb").has_value());
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(writer.status().isReady()) << writer.status().toString();
  expectSameMesh(sampleMesh(), readGltf(dir_ / "out" / "inside.glb"));
}

TEST_F(Gltf, MeshSourceStatusCarriesTheReason) {
  Network net;
  auto& source = net.add(std::make_unique<MeshSource>(), "source");
  auto& writer = net.add(std::make_unique<MeshWriter>(), "writer");
  net.connect("source.mesh", "writer.mesh");
  ASSERT_FALSE(writer.property("file")->fromJson((dir_ / "out.glb").string()).has_value());
  ASSERT_FALSE(source.property("file")->fromJson((dir_ / "absent.gltf").string()).has_value());
  EvaluationContext ctx;
  Evaluator(net).evaluate(ctx);
  ASSERT_TRUE(source.status().isError());
  EXPECT_NE(source.status().reason().find("no such file"), std::string::npos) << source.status().toString();
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out.glb"));
}

TEST_F(Gltf, FileWrittenByAnotherToolLoads) {
  // scripts/fetch-data.sh makes it with glTF Transform (npm @gltf-transform/core).
  const std::filesystem::path cache = std::filesystem::path(VOXFLOW_SOURCE_DIR) / "data-cache" / "gltf";
  const auto glb = cache / "box-gltf-transform.glb";
  const auto gltf = cache / "box-gltf-transform.gltf";
  if (!std::filesystem::exists(glb) || !std::filesystem::exists(gltf))
    GTEST_SKIP() << "no " << glb << ": run scripts/fetch-data.sh (needs npm)";
  for (const auto& path : {glb, gltf}) {
    const Mesh mesh = readGltf(path);
    // The script's box: 2 x 2 x 2 mm centred at (10, 0, 0) by its node, 12 triangles, red.
    EXPECT_EQ(mesh.triangleCount(), 12u) << path;
    const Bounds b = mesh.bounds();
    EXPECT_NEAR(b.min.x, 9.0, 1e-5);
    EXPECT_NEAR(b.max.x, 11.0, 1e-5);
    EXPECT_NEAR(b.min.y, -1.0, 1e-5);
    EXPECT_NEAR(b.max.z, 1.0, 1e-5);
    ASSERT_FALSE(mesh.parts().empty());
    EXPECT_NEAR(mesh.parts()[0].baseColor.r, 1.0, 1e-6);
    EXPECT_NEAR(mesh.parts()[0].baseColor.g, 0.0, 1e-6);
  }
}

}  // namespace
}  // namespace voxflow::test
