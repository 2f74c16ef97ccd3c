#pragma once
// The static description of a processor class: what the registry lists, the
// CLI prints and the editor's processor list searches. Each processor class
// defines one as `static const ProcessorInfo processorInfo;`.
#include <string>

namespace voxflow {

struct ProcessorInfo {
  std::string type;         // stable id used in workspaces, e.g. "RayCaster"
  std::string displayName;  // e.g. "Ray Caster"
  std::string category;     // e.g. "Rendering", "Data Input", "Image Operation"
  std::string description;  // one or two sentences for the list and tooltips
  bool isSink = false;      // canvases and writers: evaluation is rooted here
};

}  // namespace voxflow
