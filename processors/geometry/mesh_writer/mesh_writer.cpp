#include "geometry/mesh_writer/mesh_writer.h"

#include <stdexcept>

#include "geometry/mesh_writer/gltf_writer.h"
#include "voxflow/workspace/output_policy.h"

namespace voxflow {

const ProcessorInfo MeshWriter::processorInfo{
    "MeshWriter", "Mesh Writer", "Output",
    "Writes a mesh as glTF 2.0 (.glb, or .gltf with its buffer embedded), atomically, to the file you name.", true};

MeshWriter::MeshWriter() : Processor(processorInfo) {
  addPort(meshIn_);
  addProperty(file_);
  file_.document(
      "Where to write the mesh: .glb (binary) or .gltf (its buffer embedded), replaced atomically on every change of "
      "the mesh or the file; nothing is written while it is empty, and only where writing is allowed (the CLI's "
      "--out folder, a file chosen in the editor).");
}

void MeshWriter::process(EvaluationContext& ctx) {
  const std::filesystem::path& requested = file_.get();
  if (requested.empty()) throw std::runtime_error("no file chosen: set 'file' (.glb or .gltf)");
  const auto ext = requested.extension();
  if (ext != ".glb" && ext != ".gltf")
    throw std::runtime_error(requested.string() + ": the file name must end in .glb or .gltf");
  // Only where the user allowed writing (the CLI's --out folder, a file
  // chosen in the editor): a workspace does not choose where files go.
  writeGltf(*meshIn_.data(), checkedOutputPath(ctx, requested));
  ++writes_;
}

}  // namespace voxflow
