// libFuzzer target for the glTF reader (processors/geometry/mesh_source/gltf_reader.h):
// any bytes, as .gltf JSON or .glb, must give a Mesh or a std::runtime_error,
// never a crash, a hang or unbounded memory. External buffers are refused
// (no base folder), so the input alone decides what happens.
//
// Build and run by hand (clang, from the repository root):
//   clang++ -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined \
//     -Iframework -Iprocessors fuzz/fuzz_gltf.cpp processors/geometry/mesh_source/gltf_reader.cpp \
//     framework/voxflow/data/mesh.cpp framework/voxflow/io/regular_file.cpp framework/voxflow/io/json_parse.cpp \
//     framework/voxflow/io/size_limits.cpp framework/voxflow/io/byte_count.cpp -ltinygltf -o build/fuzz_gltf
//   build/fuzz_gltf -max_total_time=60 -max_len=65536 fuzz/corpus/gltf
// The seed corpus (fuzz/corpus/gltf) holds small valid .gltf and .glb files.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "geometry/mesh_source/gltf_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const voxflow::Mesh mesh = voxflow::readGltfFromMemory(std::span<const std::uint8_t>(data, size), "fuzz input");
    mesh.validate();  // what was returned must be consistent
  } catch (const std::runtime_error&) {
    // A refused file: what the reader is for.
  }
  return 0;
}
