#include "geometry/mesh_writer/gltf_writer.h"

#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "voxflow/io/atomic_file.h"

namespace voxflow {
namespace {

// Appends `bytes` to the buffer (4-byte aligned, as accessors need) and adds
// a buffer view over them; returns the view's index.
int addView(tinygltf::Model& model, const void* bytes, std::size_t size, int target) {
  std::vector<unsigned char>& data = model.buffers[0].data;
  while (data.size() % 4 != 0) data.push_back(0);
  tinygltf::BufferView view;
  view.buffer = 0;
  view.byteOffset = data.size();
  view.byteLength = size;
  view.target = target;
  const auto* p = static_cast<const unsigned char*>(bytes);
  data.insert(data.end(), p, p + size);
  model.bufferViews.push_back(view);
  return static_cast<int>(model.bufferViews.size() - 1);
}

int addAccessor(tinygltf::Model& model, int view, int componentType, int type, std::size_t count) {
  tinygltf::Accessor a;
  a.bufferView = view;
  a.componentType = componentType;
  a.type = type;
  a.count = count;
  model.accessors.push_back(a);
  return static_cast<int>(model.accessors.size() - 1);
}

}  // namespace

void writeGltf(const Mesh& mesh, const std::filesystem::path& path) {
  try {
    mesh.validate();
  } catch (const std::exception& e) {
    throw std::runtime_error(path.string() + ": cannot write an invalid mesh: " + e.what());
  }
  tinygltf::Model model;
  model.asset.version = "2.0";
  model.asset.generator = "Voxflow MeshWriter";
  model.buffers.emplace_back();
  tinygltf::Scene scene;
  for (const MeshPart& part : mesh.parts()) {
    if (part.positions.empty() || part.indices.empty()) continue;  // glTF has no empty primitives
    tinygltf::Primitive prim;
    prim.mode = TINYGLTF_MODE_TRIANGLES;
    const int positions = addAccessor(
        model, addView(model, part.positions.data(), part.positions.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, part.positions.size());
    Bounds b;
    for (const glm::vec3& p : part.positions) b.add(p);
    model.accessors[static_cast<std::size_t>(positions)].minValues = {b.min.x, b.min.y, b.min.z};
    model.accessors[static_cast<std::size_t>(positions)].maxValues = {b.max.x, b.max.y, b.max.z};
    prim.attributes["POSITION"] = positions;
    prim.attributes["NORMAL"] = addAccessor(
        model, addView(model, part.normals.data(), part.normals.size() * sizeof(glm::vec3), TINYGLTF_TARGET_ARRAY_BUFFER),
        TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_TYPE_VEC3, part.normals.size());
    prim.indices = addAccessor(model,
                               addView(model, part.indices.data(), part.indices.size() * sizeof(std::uint32_t),
                                       TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER),
                               TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT, TINYGLTF_TYPE_SCALAR, part.indices.size());
    tinygltf::Material material;
    material.name = part.name;
    material.pbrMetallicRoughness.baseColorFactor = {part.baseColor.r, part.baseColor.g, part.baseColor.b,
                                                     part.baseColor.a};
    material.alphaMode = part.baseColor.a < 1.0f ? "BLEND" : "OPAQUE";
    model.materials.push_back(material);
    prim.material = static_cast<int>(model.materials.size() - 1);
    tinygltf::Mesh m;
    m.name = part.name;
    m.primitives.push_back(prim);
    model.meshes.push_back(m);
    tinygltf::Node node;
    node.mesh = static_cast<int>(model.meshes.size() - 1);
    node.name = part.name;
    model.nodes.push_back(node);
    scene.nodes.push_back(static_cast<int>(model.nodes.size() - 1));
  }
  if (scene.nodes.empty()) throw std::runtime_error(path.string() + ": the mesh has no triangles to write");
  model.buffers[0].data.resize((model.buffers[0].data.size() + 3) / 4 * 4, 0);
  model.scenes.push_back(scene);
  model.defaultScene = 0;
  const bool binary = path.extension() == ".glb";
  writeFileAtomically(path, [&](std::ostream& out) {
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToStream(&model, out, /*prettyPrint=*/!binary, binary))
      throw std::runtime_error("tinygltf could not serialise the mesh");
  });
}

}  // namespace voxflow
