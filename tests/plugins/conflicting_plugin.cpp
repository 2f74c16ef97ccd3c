// A plugin that registers a type the example plugin also registers
// (ImageInvert) and one of its own (ConflictProbe): loaded after the example
// plugin, its ImageInvert loses (first wins, a conflict naming both files)
// and ConflictProbe is still registered.
#include "voxflow/plugin/module.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/plugin/module_registry.h"

namespace {

class PassImage : public voxflow::Processor {
 public:
  explicit PassImage(const voxflow::ProcessorInfo& info) : Processor(info) {
    addPort(in_);
    addPort(out_);
  }

 protected:
  void process(voxflow::EvaluationContext&) override { out_.setData(in_.data()); }

 private:
  voxflow::ImageInport in_{"image"};
  voxflow::ImageOutport out_{"image"};
};

const voxflow::ProcessorInfo kClashing{"ImageInvert", "Image Invert (other)", "Test",
                                       "Clashes with the example plugin's ImageInvert."};
const voxflow::ProcessorInfo kProbe{"ConflictProbe", "Conflict Probe", "Test",
                                    "Registered after the clash, to show the plugin's other types survive it."};

void registerProcessors(voxflow::ModuleRegistry& registry) {
  registry.processors().add(kClashing, [] { return std::make_unique<PassImage>(kClashing); });
  registry.processors().add(kProbe, [] { return std::make_unique<PassImage>(kProbe); });
}

}  // namespace

VOXFLOW_MODULE("conflicting", 1, "registers a type the example plugin has too", &registerProcessors)
