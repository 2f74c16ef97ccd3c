// Registration of the time-varying / motion processors (paper section 3).
#include "processor_groups.h"

namespace voxflow {

void registerMotionProcessors(ProcessorRegistry& registry) { (void)registry; }

}  // namespace voxflow
