#pragma once
// Reading glTF 2.0 files (.gltf with external or embedded buffers, .glb)
// into a Mesh, through tinygltf.
//
// What is read: the triangle primitives of every mesh reachable from the
// default scene (or the first scene; or, with no scenes, every root node),
// with their node transforms applied (matrix or TRS, composed down the
// hierarchy); POSITION (float VEC3), NORMAL (float VEC3; computed when
// absent), the indices (unsigned byte, short or int; 0..n-1 when absent)
// and the material's baseColorFactor (default opaque light grey).
//
// Everything else is refused or ignored, never guessed: a file that is
// missing, not glTF, truncated or malformed, an accessor or buffer view out
// of its buffer's bounds, an index out of range, a buffer that is absent, an
// extension the file requires (Draco, mesh quantisation, ...), a sparse
// accessor or a non-triangle primitive throws std::runtime_error whose
// message names the file and the problem. Textures and images are not
// decoded. External buffers are read only from the file's own folder or
// below it (a uri with an absolute path or one that climbs out with ".." is
// refused), so that a file cannot make the reader open arbitrary files.
#include <cstdint>
#include <filesystem>
#include <span>

#include "voxflow/data/mesh.h"

namespace voxflow {

Mesh readGltf(const std::filesystem::path& path);

// The same for bytes in memory (what the fuzz target feeds): `name` names
// them in messages; external buffers are looked up under `baseDir` (empty:
// external buffers are refused).
Mesh readGltfFromMemory(std::span<const std::uint8_t> bytes, const std::string& name,
                        const std::filesystem::path& baseDir = {});

}  // namespace voxflow
