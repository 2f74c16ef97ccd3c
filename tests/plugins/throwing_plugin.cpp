// A plugin whose registration registers one type and then throws: a
// std::runtime_error, or (built with VOXFLOW_THROW_NON_STD) an int, which is
// no std::exception. The loader must catch both at the plugin boundary,
// drop the type it registered and go on.
#include <stdexcept>

#include "voxflow/plugin.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/processor.h"
#include "voxflow/processor_registry.h"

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

void registerThenThrow(voxflow::ProcessorRegistry& registry) {
  registry.add<HalfRegistered>();
#ifdef VOXFLOW_THROW_NON_STD
  throw 42;
#else
  throw std::runtime_error("the throwing plugin's registration failed on purpose");
#endif
}

}  // namespace

#ifdef VOXFLOW_THROW_NON_STD
VOXFLOW_PLUGIN("throwing-non-std", "registration throws an int", &registerThenThrow)
#else
VOXFLOW_PLUGIN("throwing", "registration throws a std::runtime_error", &registerThenThrow)
#endif
