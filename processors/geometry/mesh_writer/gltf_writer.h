#pragma once
// Writing a Mesh as glTF 2.0 through tinygltf: ".glb" gives a binary file,
// anything else a ".gltf" JSON file with its one buffer embedded (a data
// uri), so that a single file always holds the whole mesh.
//
// Each part becomes a mesh with one triangle primitive (POSITION, NORMAL,
// uint32 indices; POSITION carries the min/max the spec asks for), a
// material whose baseColorFactor is the part's colour (alphaMode BLEND when
// it is not opaque) and a node with no transform; the nodes form one scene.
// The file is written atomically (atomic_file.h). Throws std::runtime_error
// naming the path when the mesh is invalid or the file cannot be written.
#include <filesystem>

#include "voxflow/data/mesh.h"

namespace voxflow {

void writeGltf(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace voxflow
