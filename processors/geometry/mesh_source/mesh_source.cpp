#include "geometry/mesh_source/mesh_source.h"

#include <stdexcept>

#include "geometry/mesh_source/gltf_reader.h"
#include "voxflow/workspace/input_policy.h"

namespace voxflow {

const ProcessorInfo MeshSource::processorInfo{
    "MeshSource", "Mesh Source", "Data Input",
    "Reads a triangle mesh from a glTF 2.0 file (.gltf with external or embedded buffers, .glb): positions, "
    "normals, indices, node transforms and base colours."};

MeshSource::MeshSource() : Processor(processorInfo) {
  addPort(meshOut_);
  addProperty(file_);
  addProperty(colorOverride_);
  addProperty(color_);
  file_.document(
      "The glTF 2.0 file to read (.gltf with external or embedded buffers, or .glb); it is read again only when this "
      "changes.");
  colorOverride_.document("Gives every part `color` instead of the file's base colours (a uniformly shaded context "
                          "organ); nothing is read again.");
  color_.document(
      "The colour of every part while color_override is on (straight RGBA; its alpha is the opacity in a "
      "GeometryRenderer).");
}

void MeshSource::process(EvaluationContext& ctx) {
  const std::filesystem::path& path = file_.get();
  if (path.empty()) throw std::runtime_error("no file chosen: set 'file' (supported: .gltf, .glb)");
  checkInputPath(ctx, path);
  if (path != loadedPath_ || !loaded_) {
    loaded_.reset();
    loadedPath_.clear();
    meshOut_.clearData();
    if (ctx.progress) ctx.progress(0.0f, "reading " + path.filename().string());
    loaded_ = std::make_shared<const Mesh>(readGltf(path));
    loadedPath_ = path;
    ++loads_;
    if (ctx.progress) ctx.progress(1.0f, "read " + path.filename().string());
  }
  if (!colorOverride_.get()) {
    meshOut_.setData(loaded_);
    return;
  }
  auto recoloured = std::make_shared<Mesh>(*loaded_);
  for (MeshPart& part : recoloured->parts()) part.baseColor = color_.get();
  meshOut_.setData(std::move(recoloured));
}

}  // namespace voxflow
