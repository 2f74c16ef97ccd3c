#pragma once
// MeshSource: where meshes enter a network. Reads a glTF 2.0 file (.gltf
// with external or embedded buffers, or .glb) into one Mesh in world
// coordinates: node transforms applied, normals computed where the file has
// none, each primitive a part with its material's base colour (what is read
// and what is refused: gltf_reader.h).
//
// Outports:
//   mesh (Mesh)   the file's triangles
// Properties:
//   file          the .gltf / .glb file
//   color_override  bool, default false: give every part `color` instead of
//                 the file's base colours (a tone-shaded context organ)
//   color         colour (straight RGBA; alpha is the opacity), default
//                 light grey
//
// The file is read once per change of `file`; the colour properties re-run
// the source but read nothing. A missing, broken or unsupported file is the
// error status, naming the file and the reason; the outport is then empty.
#include <memory>

#include "voxflow/properties/bool_property.h"
#include "voxflow/properties/color_property.h"
#include "voxflow/properties/file_path_property.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class MeshSource : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  MeshSource();

  // How many files were read (for tests of laziness).
  int loadCount() const { return loads_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  MeshOutport meshOut_{"mesh", "The file's triangles, in world coordinates"};
  FilePathProperty file_{"file", "File", {}, ".gltf .glb"};
  BoolProperty colorOverride_{"color_override", "Override colour", false};
  ColorProperty color_{"color", "Colour", glm::vec4(0.8f, 0.8f, 0.8f, 1.0f)};

  std::filesystem::path loadedPath_;
  std::shared_ptr<const Mesh> loaded_;
  int loads_ = 0;
};

}  // namespace voxflow
