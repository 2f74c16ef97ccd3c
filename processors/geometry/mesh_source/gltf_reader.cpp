#include "geometry/mesh_source/gltf_reader.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "voxflow/io/size_limits.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"

namespace voxflow {
namespace {

namespace fs = std::filesystem;

// The node hierarchy is walked recursively; a file may claim any depth or
// even a cycle, which this bounds.
constexpr int kMaxNodeDepth = 256;
// A node may be the child of many: a 1 kB file whose 40 nodes each hold the
// next one twice is a tree of 2^40 instances. One budget for the whole file
// counts every instance and every vertex made, whatever path reaches it.
constexpr std::uint64_t kMaxNodeInstances = std::uint64_t(1) << 20;
// glTF buffers are at most 4 GiB (the .glb length field); text is bounded
// far below that, as every text from outside is.
constexpr std::uint64_t kMaxGltfFileBytes = std::uint64_t(1) << 32;

struct Budget {
  std::uint64_t instances = 0;
  std::uint64_t bytes = 0;  // of the mesh being made
};

struct Failure : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --- file access for tinygltf: only under the glTF file's folder -----------

bool isUnder(const fs::path& file, const fs::path& base) {
  std::error_code ec;
  const fs::path b = fs::weakly_canonical(base, ec);
  if (ec) return false;
  const fs::path f = fs::weakly_canonical(file, ec);
  if (ec) return false;
  auto bi = b.begin(), fi = f.begin();
  for (; bi != b.end(); ++bi, ++fi)
    if (fi == f.end() || *bi != *fi) return false;
  return true;
}

struct FileAccess {
  fs::path baseDir;
};

bool fileExists(const std::string& path, void* user) {
  const auto* access = static_cast<const FileAccess*>(user);
  std::error_code ec;
  // Says whether it exists; readWholeFile refuses one outside the folder,
  // with a message that says so (not a misleading "not found").
  return !access->baseDir.empty() && fs::is_regular_file(path, ec);
}

// No shell-style expansion: a uri is a relative path and nothing else.
std::string expandPath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  const auto* access = static_cast<const FileAccess*>(user);
  if (access->baseDir.empty() || !isUnder(path, access->baseDir)) {
    if (err) *err += "refusing to read '" + path + "': external files must lie in the glTF file's folder\n";
    return false;
  }
  try {
    const std::string bytes = readRegularFile(path, "glTF buffer", kMaxGltfFileBytes);
    out->assign(bytes.begin(), bytes.end());
  } catch (const FileReadError& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
  return true;
}

bool refuseWrite(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the reader writes no files\n";
  return false;
}

// Images are not used: nothing is decoded (no image decoder sees file bytes).
bool skipImage(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) {
  return true;
}

// --- accessors -------------------------------------------------------------

std::size_t componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_INT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

// The bytes of accessor `index` after every bounds check: element i starts at
// data + i * stride and holds `components` values of `componentType`.
struct AccessorView {
  const unsigned char* data = nullptr;
  std::size_t count = 0;
  std::size_t stride = 0;
  int componentType = 0;
};

AccessorView accessorView(const tinygltf::Model& model, int index, int components, const std::string& what) {
  const std::string name = what + " accessor " + std::to_string(index);
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size())
    throw Failure(what + " refers to accessor " + std::to_string(index) + ", but the file has " +
                  std::to_string(model.accessors.size()));
  const tinygltf::Accessor& a = model.accessors[static_cast<std::size_t>(index)];
  if (a.sparse.isSparse) throw Failure(name + " is sparse (not supported)");
  const int actualComponents = tinygltf::GetNumComponentsInType(static_cast<std::uint32_t>(a.type));
  if (actualComponents != components)
    throw Failure(name + " has " + std::to_string(actualComponents) + " components per element, expected " +
                  std::to_string(components));
  const std::size_t size = componentSize(a.componentType);
  if (size == 0) throw Failure(name + " has an unknown component type " + std::to_string(a.componentType));
  if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= model.bufferViews.size())
    throw Failure(name + " refers to buffer view " + std::to_string(a.bufferView) + ", but the file has " +
                  std::to_string(model.bufferViews.size()));
  const tinygltf::BufferView& view = model.bufferViews[static_cast<std::size_t>(a.bufferView)];
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size())
    throw Failure("buffer view " + std::to_string(a.bufferView) + " refers to buffer " + std::to_string(view.buffer) +
                  ", but the file has " + std::to_string(model.buffers.size()));
  const tinygltf::Buffer& buffer = model.buffers[static_cast<std::size_t>(view.buffer)];
  const std::size_t element = size * static_cast<std::size_t>(components);
  const std::size_t stride = view.byteStride > 0 ? view.byteStride : element;
  if (stride < element) throw Failure("buffer view " + std::to_string(a.bufferView) + ": stride smaller than an element");
  // Offsets, lengths and counts are the file's 64-bit claims: every sum and
  // product is checked, or a byteOffset near 2^64 wraps past the test below
  // and points far before the buffer.
  const auto viewEndChecked = io::checkedSum(view.byteOffset, view.byteLength);
  if (!viewEndChecked)
    throw Failure("buffer view " + std::to_string(a.bufferView) + ": byteOffset " + std::to_string(view.byteOffset) +
                  " + byteLength " + std::to_string(view.byteLength) + " overflows");
  const std::uint64_t viewEnd = *viewEndChecked;
  if (viewEnd > buffer.data.size())
    throw Failure("buffer view " + std::to_string(a.bufferView) + " ends at byte " + std::to_string(viewEnd) +
                  ", past the end of buffer " + std::to_string(view.buffer) + " (" +
                  std::to_string(buffer.data.size()) + " bytes" +
                  (buffer.data.empty() ? ": absent or empty)" : ")"));
  if (a.count > 0) {
    const auto span = io::checkedProduct({static_cast<std::uint64_t>(stride), a.count - 1});
    const auto lastChecked = span ? io::checkedSum(*span, static_cast<std::uint64_t>(a.byteOffset) + element)
                                  : std::nullopt;
    const std::uint64_t last = lastChecked && a.byteOffset <= view.byteLength ? *lastChecked : ~std::uint64_t{0};
    if (last > view.byteLength)
      throw Failure(name + " (" + std::to_string(a.count) + " elements) reaches byte " + std::to_string(last) +
                    " of buffer view " + std::to_string(a.bufferView) + ", which has " +
                    std::to_string(view.byteLength));
  }
  return {buffer.data.data() + view.byteOffset + a.byteOffset, a.count, stride, a.componentType};
}

std::vector<glm::vec3> readVec3(const tinygltf::Model& model, int index, const std::string& what) {
  const AccessorView v = accessorView(model, index, 3, what);
  if (v.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    throw Failure(what + " accessor " + std::to_string(index) +
                  " is not float (quantised attributes are not supported)");
  std::vector<glm::vec3> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) std::memcpy(&out[i], v.data + i * v.stride, sizeof(glm::vec3));
  return out;
}

std::vector<std::uint32_t> readIndices(const tinygltf::Model& model, int index) {
  const AccessorView v = accessorView(model, index, 1, "indices");
  std::vector<std::uint32_t> out(v.count);
  for (std::size_t i = 0; i < v.count; ++i) {
    const unsigned char* p = v.data + i * v.stride;
    switch (v.componentType) {
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = *p; break;
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        std::uint16_t s;
        std::memcpy(&s, p, 2);
        out[i] = s;
        break;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[i], p, 4); break;
      default: throw Failure("indices accessor " + std::to_string(index) + " is not of an unsigned integer type");
    }
  }
  return out;
}

// --- scene -----------------------------------------------------------------

glm::mat4 nodeMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    glm::mat4 m;
    for (int i = 0; i < 16; ++i) glm::value_ptr(m)[i] = static_cast<float>(node.matrix[static_cast<std::size_t>(i)]);
    return m;  // glTF stores column-major, as glm does
  }
  glm::mat4 m(1.0f);
  if (node.translation.size() == 3)
    m = glm::translate(m, glm::vec3(node.translation[0], node.translation[1], node.translation[2]));
  if (node.rotation.size() == 4)  // glTF (x, y, z, w); glm::quat(w, x, y, z)
    m *= glm::mat4_cast(glm::normalize(glm::quat(static_cast<float>(node.rotation[3]), static_cast<float>(node.rotation[0]),
                                                 static_cast<float>(node.rotation[1]), static_cast<float>(node.rotation[2]))));
  if (node.scale.size() == 3) m = glm::scale(m, glm::vec3(node.scale[0], node.scale[1], node.scale[2]));
  return m;
}

void addPrimitive(const tinygltf::Model& model, const tinygltf::Primitive& prim, const glm::mat4& transform,
                  const std::string& name, Mesh& out) {
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
    throw Failure(name + ": primitive mode " + std::to_string(prim.mode) + " is not supported (only triangles)");
  for (const auto& [ext, value] : prim.extensions)
    throw Failure(name + ": primitive uses the extension " + ext + " (not supported)");
  const auto position = prim.attributes.find("POSITION");
  if (position == prim.attributes.end()) throw Failure(name + ": primitive has no POSITION attribute");
  MeshPart part;
  part.name = name;
  part.positions = readVec3(model, position->second, name + " POSITION");
  if (prim.indices >= 0) {
    part.indices = readIndices(model, prim.indices);
  } else {
    part.indices.resize(part.positions.size());
    for (std::size_t i = 0; i < part.indices.size(); ++i) part.indices[i] = static_cast<std::uint32_t>(i);
  }
  if (part.indices.size() % 3 != 0)
    throw Failure(name + ": " + std::to_string(part.indices.size()) + " indices is not a whole number of triangles");
  for (std::size_t i = 0; i < part.indices.size(); ++i)
    if (part.indices[i] >= part.positions.size())
      throw Failure(name + ": index " + std::to_string(part.indices[i]) + " (at " + std::to_string(i) +
                    ") out of range: there are " + std::to_string(part.positions.size()) + " vertices");
  for (glm::vec3& p : part.positions) p = glm::vec3(transform * glm::vec4(p, 1.0f));
  // A mirroring transform turns the triangles' winding over; turn it back.
  if (glm::determinant(glm::mat3(transform)) < 0.0f)
    for (std::size_t t = 0; t + 2 < part.indices.size(); t += 3) std::swap(part.indices[t + 1], part.indices[t + 2]);
  const auto normal = prim.attributes.find("NORMAL");
  if (normal != prim.attributes.end()) {
    part.normals = readVec3(model, normal->second, name + " NORMAL");
    if (part.normals.size() != part.positions.size())
      throw Failure(name + ": " + std::to_string(part.normals.size()) + " normals for " +
                    std::to_string(part.positions.size()) + " positions");
    const glm::mat3 normalMatrix = glm::inverseTranspose(glm::mat3(transform));
    const bool identity = transform == glm::mat4(1.0f);  // keep the file's normals bit for bit
    for (glm::vec3& n : part.normals) {
      if (identity && std::abs(glm::length(n) - 1.0f) < 1e-5f) continue;
      const glm::vec3 t = normalMatrix * n;
      const float length = glm::length(t);
      n = length > 0.0f ? t / length : glm::vec3(0.0f, 0.0f, 1.0f);
    }
  } else {
    part.normals = computeVertexNormals(part.positions, part.indices);
  }
  if (prim.material >= 0) {
    if (static_cast<std::size_t>(prim.material) >= model.materials.size())
      throw Failure(name + ": material " + std::to_string(prim.material) + " out of range (" +
                    std::to_string(model.materials.size()) + " materials)");
    const auto& factor = model.materials[static_cast<std::size_t>(prim.material)].pbrMetallicRoughness.baseColorFactor;
    if (factor.size() == 4)
      part.baseColor = glm::clamp(glm::vec4(factor[0], factor[1], factor[2], factor[3]), 0.0f, 1.0f);
  }
  out.parts().push_back(std::move(part));
}

void addNode(const tinygltf::Model& model, int index, const glm::mat4& parent, int depth, Mesh& out, Budget& budget) {
  if (index < 0 || static_cast<std::size_t>(index) >= model.nodes.size())
    throw Failure("node " + std::to_string(index) + " out of range (" + std::to_string(model.nodes.size()) + " nodes)");
  if (depth > kMaxNodeDepth)
    throw Failure("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) + " (a cycle?)");
  if (++budget.instances > kMaxNodeInstances)
    throw Failure("the scene places more than " + std::to_string(kMaxNodeInstances) +
                  " node instances (nodes shared by many parents multiply)");
  const tinygltf::Node& node = model.nodes[static_cast<std::size_t>(index)];
  const glm::mat4 transform = parent * nodeMatrix(node);
  if (node.mesh >= 0) {
    if (static_cast<std::size_t>(node.mesh) >= model.meshes.size())
      throw Failure("node " + std::to_string(index) + " refers to mesh " + std::to_string(node.mesh) +
                    ", but the file has " + std::to_string(model.meshes.size()));
    const tinygltf::Mesh& mesh = model.meshes[static_cast<std::size_t>(node.mesh)];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      std::string name = mesh.name.empty() ? "mesh " + std::to_string(node.mesh) : mesh.name;
      if (mesh.primitives.size() > 1) name += " primitive " + std::to_string(p);
      addPrimitive(model, mesh.primitives[p], transform, name, out);
      const MeshPart& made = out.parts().back();
      budget.bytes += made.positions.size() * 2 * sizeof(glm::vec3) + made.indices.size() * sizeof(std::uint32_t);
      if (budget.bytes > io::allocationLimit())
        throw Failure("the scene's instances make more than the allocation limit of " +
                      std::to_string(io::allocationLimit() >> 20) + " MiB of triangles");
    }
  }
  for (int child : node.children) addNode(model, child, transform, depth + 1, out, budget);
}

Mesh toMesh(const tinygltf::Model& model) {
  for (const std::string& ext : model.extensionsRequired)
    throw Failure("the file requires the extension " + ext + ", which is not supported");
  Mesh mesh;
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    std::size_t scene = model.defaultScene >= 0 ? static_cast<std::size_t>(model.defaultScene) : 0;
    if (scene >= model.scenes.size())
      throw Failure("default scene " + std::to_string(scene) + " out of range (" + std::to_string(model.scenes.size()) +
                    " scenes)");
    roots = model.scenes[scene].nodes;
  } else {
    // No scene: every node that is nobody's child is a root.
    std::vector<bool> child(model.nodes.size(), false);
    for (const auto& n : model.nodes)
      for (int c : n.children)
        if (c >= 0 && static_cast<std::size_t>(c) < child.size()) child[static_cast<std::size_t>(c)] = true;
    for (std::size_t i = 0; i < child.size(); ++i)
      if (!child[i]) roots.push_back(static_cast<int>(i));
  }
  Budget budget;
  for (int root : roots) addNode(model, root, glm::mat4(1.0f), 0, mesh, budget);
  if (mesh.triangleCount() == 0) throw Failure("the scene holds no triangles");
  return mesh;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  for (char& c : s)
    if (c == '\n') c = ';';
  return s;
}

}  // namespace

Mesh readGltfFromMemory(std::span<const std::uint8_t> bytes, const std::string& name, const fs::path& baseDir) {
  if (bytes.size() > 0xffffffffu) throw std::runtime_error(name + ": larger than 4 GiB, which glTF cannot be");
  FileAccess access{baseDir};
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&fileExists, &expandPath, &readWholeFile, &refuseWrite, &access});
  loader.SetImageLoader(&skipImage, nullptr);
  tinygltf::Model model;
  std::string err, warn;
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  // tinygltf parses JSON with no bound on nesting (json_parse.h says why
  // that matters): the text, or a .glb's JSON chunk, is checked first.
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary) {
    std::uint32_t chunkLength = 0;
    if (bytes.size() >= 20) std::memcpy(&chunkLength, bytes.data() + 12, 4);
    json = json.substr(std::min<std::size_t>(20, json.size()), chunkLength);
  }
  if (findExcessNesting(json, kMaxJsonDepth) != std::string_view::npos)
    throw std::runtime_error(name + ": not a valid glTF file: its JSON nests deeper than " +
                             std::to_string(kMaxJsonDepth) + " levels");
  bool ok = false;
  try {
    const auto length = static_cast<unsigned int>(bytes.size());
    const std::string base = baseDir.string();
    ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), length, base)
                : loader.LoadASCIIFromString(&model, &err, &warn, reinterpret_cast<const char*>(bytes.data()), length,
                                             base);
  } catch (const std::exception& e) {
    throw std::runtime_error(name + ": not a valid glTF file: " + e.what());
  }
  if (!ok)
    throw std::runtime_error(name + ": not a valid glTF" + std::string(binary ? " binary (.glb)" : "") +
                             " file: " + (err.empty() ? "the parser gave no reason" : trimmed(err)));
  try {
    Mesh mesh = toMesh(model);
    mesh.validate();
    return mesh;
  } catch (const std::exception& e) {
    throw std::runtime_error(name + ": " + e.what());
  }
}

Mesh readGltf(const fs::path& path) {
  // A regular file of at most 4 GiB, checked before a byte is read.
  const std::string text = readRegularFile(path, "glTF file", kMaxGltfFileBytes);
  const std::span<const std::uint8_t> bytes(reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  if (bytes.empty()) throw std::runtime_error(path.string() + ": the file is empty");
  fs::path base = path.parent_path();
  if (base.empty()) base = ".";
  return readGltfFromMemory(bytes, path.string(), base);
}

}  // namespace voxflow
