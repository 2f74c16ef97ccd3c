#pragma once
// The modules that ship with Voxflow, one folder each under processors/:
//
//   base        Canvas, Background, Compositor, ImageMosaic, the generic Composite;
//               the Image, Volume and VolumeSequence port kinds
//   phantoms    golf ball, heart, vessels: volumes of known geometry (for
//               workspaces and tests; used by VolumeSource)
//   volume      VolumeSource, TimeStepSelector, RayCaster, SliceRenderer, ClippingPlane
//   perception  the paper's processors: EdgeDetect, DifferenceCompositor, MotionEdges,
//               MotionLegend, DepthCrosshair, DepthLegend, SplitView, Silhouette
//   geometry    MeshSource, MeshWriter (glTF through tinygltf), IsoSurfaceExtractor,
//               GeometryRenderer
//   medical_io  the volume readers: NIfTI (nifticlib), DICOM (GDCM), MetaImage,
//               Voreen .dat, raw
//   labels      label maps: LabelRenderer, LabelSliceOverlay, LabelToMesh,
//               LabelStatistics, LabelLegend; the LabelStatistics port kind
//
// Applications register them with registerStandardModules(loader, modules):
// each goes through PluginLoader::registerModule, the path a plugin takes.
#include <span>

#include "voxflow/plugin/module.h"

namespace voxflow {

class ModuleRegistry;
class PluginLoader;

const ModuleEntry& baseModule();        // base/module.cpp
const ModuleEntry& phantomsModule();    // phantoms/module.cpp
const ModuleEntry& volumeModule();      // volume/module.cpp
const ModuleEntry& perceptionModule();  // perception/module.cpp
const ModuleEntry& geometryModule();    // geometry/module.cpp
const ModuleEntry& medicalIoModule();   // medical_io/module.cpp
const ModuleEntry& labelsModule();      // labels/module.cpp

// In the order they must be registered (each after the modules it needs).
std::span<const ModuleEntry* const> standardModules();
void registerStandardModules(PluginLoader& loader, ModuleRegistry& modules);

}  // namespace voxflow
