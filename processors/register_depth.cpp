// Registration of the depth-perception processors (paper section 4).
#include "processor_groups.h"

namespace voxflow {

void registerDepthProcessors(ProcessorRegistry& registry) { (void)registry; }

}  // namespace voxflow
