// A plugin whose registration registers one type and then throws: a
// std::runtime_error, or (built with VOXFLOW_THROW_NON_STD) an int, which is
// no std::exception. The loader must catch both at the plugin boundary,
// drop the type it registered and go on.
#include <stdexcept>

#include "voxflow/plugin/module.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/graph/processor.h"
#include "voxflow/plugin/module_registry.h"

namespace {

class HalfRegistered : public voxflow::Processor {
 public:
  static inline const voxflow::ProcessorInfo processorInfo{
#ifdef VOXFLOW_THROW_NON_STD
      "HalfRegisteredNonStd",
#else
      "HalfRegistered",
#endif
      "Half Registered", "Test", "Registered just before the plugin's registration throws."};
  HalfRegistered() : Processor(processorInfo) { addPort(in_); }

 protected:
  void process(voxflow::EvaluationContext&) override {}

 private:
  voxflow::ImageInport in_{"image"};
};

void registerThenThrow(voxflow::ModuleRegistry& registry) {
  registry.addProcessor<HalfRegistered>();
#ifdef VOXFLOW_THROW_NON_STD
  throw 42;
#else
  throw std::runtime_error("the throwing plugin's registration failed on purpose");
#endif
}

}  // namespace

#ifdef VOXFLOW_THROW_NON_STD
VOXFLOW_MODULE("throwing-non-std", 1, "registration throws an int", &registerThenThrow)
#else
VOXFLOW_MODULE("throwing", 1, "registration throws a std::runtime_error", &registerThenThrow)
#endif
