// The voxtext module: what it adds, in one registration. Version 2: the
// VolumeScale property `gain` of version 1 is called `factor` now.
#include "volume_scale.h"
#include "voxflow/plugin/module.h"
#include "voxflow/plugin/module_registry.h"
#include "voxtext_reader.h"

namespace {

// Version 1 -> 2: VolumeScale's `gain` became `factor`.
void renameGainToFactor(nlohmann::json& workspace) {
  if (!workspace.contains("processors") || !workspace["processors"].is_array()) return;
  for (auto& p : workspace["processors"]) {
    if (!p.is_object() || p.value("type", "") != "VolumeScale" || !p.contains("properties")) continue;
    auto& props = p["properties"];
    if (props.is_object() && props.contains("gain")) {
      props["factor"] = props["gain"];
      props.erase("gain");
    }
  }
}

void registerVoxtext(voxflow::ModuleRegistry& registry) {
  registry.addVolumeReader(std::make_unique<voxtext::VoxtextReader>());
  registry.addProcessor<voxtext::VolumeScale>();
  registry.addMigration(1, renameGainToFactor);
}

}  // namespace

VOXFLOW_MODULE("voxtext", 2, "a made-up text volume format and a volume scale", &registerVoxtext, "volume")
