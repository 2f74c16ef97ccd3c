#include "voxflow/composite/composite.h"

namespace voxflow {

const ProcessorInfo Composite::processorInfo{
    "Composite", "Composite", "Composite",
    "A sub-network as one node: inner ports and properties exposed as its own (group processors in the editor, "
    "or load a composite file)."};

}  // namespace voxflow
