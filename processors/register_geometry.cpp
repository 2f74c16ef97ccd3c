// Registration of the geometry processors: meshes in and out, isosurfaces,
// their rendering, silhouettes and the shared clipping plane.
#include "clipping_plane/clipping_plane.h"
#include "geometry_renderer/geometry_renderer.h"
#include "iso_surface_extractor/iso_surface_extractor.h"
#include "mesh_source/mesh_source.h"
#include "mesh_writer/mesh_writer.h"
#include "processor_groups.h"
#include "silhouette/silhouette.h"

namespace voxflow {

void registerGeometryProcessors(ProcessorRegistry& registry) {
  registry.add<MeshSource>();
  registry.add<MeshWriter>();
  registry.add<IsoSurfaceExtractor>();
  registry.add<GeometryRenderer>();
  registry.add<ClippingPlane>();
  registry.add<Silhouette>();
}

}  // namespace voxflow
