#include "mesh_writer/mesh_writer.h"

#include <stdexcept>

#include "mesh_writer/gltf_writer.h"

namespace voxflow {

const ProcessorInfo MeshWriter::processorInfo{
    "MeshWriter", "Mesh Writer", "Output",
    "Writes a mesh as glTF 2.0 (.glb, or .gltf with its buffer embedded), atomically, to the file you name.", true};

MeshWriter::MeshWriter() : Processor(processorInfo) {
  addPort(meshIn_);
  addProperty(file_);
}

void MeshWriter::process(EvaluationContext&) {
  const std::filesystem::path& path = file_.get();
  if (path.empty()) throw std::runtime_error("no file chosen: set 'file' (.glb or .gltf)");
  const auto ext = path.extension();
  if (ext != ".glb" && ext != ".gltf")
    throw std::runtime_error(path.string() + ": the file name must end in .glb or .gltf");
  writeGltf(*meshIn_.data(), path);
  ++writes_;
}

}  // namespace voxflow
