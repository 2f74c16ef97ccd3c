#pragma once
// MeshWriter: saves the mesh on its inport as glTF 2.0 (.glb binary, or
// .gltf with the buffer embedded), so that the meshes made here (an organ's
// isosurface) can be used in other tools. A sink: the evaluator runs it,
// and with it everything upstream, whenever its mesh or file changes.
//
// Inports:
//   mesh (Mesh)   what to write
// Properties:
//   file          the file to write (.glb or .gltf); nothing else is ever
//                 written, and nothing is written while it is empty
//
// The file is written atomically (a temporary file next to it, renamed when
// complete). An empty `file`, an unwritable folder or an invalid mesh is the
// error status. Note for untrusted workspaces: the path comes from the
// workspace; a policy that confines writers to user-approved folders belongs
// to the application (see docs/architecture.md), not here.
#include "voxflow/properties/file_path_property.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/graph/processor.h"

namespace voxflow {

class MeshWriter : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  MeshWriter();

  int writeCount() const { return writes_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  MeshInport meshIn_{"mesh", "The mesh to write"};
  FilePathProperty file_{"file", "File", {}, ".glb .gltf"};
  int writes_ = 0;
};

}  // namespace voxflow
