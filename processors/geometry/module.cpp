// The geometry module: meshes in and out (glTF through tinygltf, which only
// this module links), isosurfaces extracted from volumes, and the mesh
// renderer that composes with the RayCaster by depth.
#include "geometry/geometry_renderer/geometry_renderer.h"
#include "geometry/iso_surface_extractor/iso_surface_extractor.h"
#include "geometry/mesh_source/mesh_source.h"
#include "geometry/mesh_writer/mesh_writer.h"
#include "standard_modules.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/ports/mesh_port.h"

namespace voxflow {
namespace {

void registerGeometry(ModuleRegistry& m) {
  m.addPortKind<Mesh>("triangles with normals and colours, in world mm");
  m.addProcessor<MeshSource>();
  m.addProcessor<MeshWriter>();
  m.addProcessor<IsoSurfaceExtractor>();
  m.addProcessor<GeometryRenderer>();
}

const char* const kRequires[] = {"base", "volume", nullptr};

}  // namespace

const ModuleEntry& geometryModule() {
  static const ModuleEntry entry{kPluginAbiVersion, kCxxAbiTag, "geometry",
                                 "meshes (glTF), isosurfaces and their rendering", 1, kRequires, &registerGeometry};
  return entry;
}

}  // namespace voxflow
