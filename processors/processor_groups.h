#pragma once
// The standard processors come in groups, one registration file each, so
// that each group's registrations live beside nothing else.
#include "voxflow/processor_registry.h"

namespace voxflow {

void registerRenderingProcessors(ProcessorRegistry& registry);  // register_rendering.cpp
void registerMotionProcessors(ProcessorRegistry& registry);     // register_motion.cpp
void registerDepthProcessors(ProcessorRegistry& registry);      // register_depth.cpp
void registerGeometryProcessors(ProcessorRegistry& registry);   // register_geometry.cpp

}  // namespace voxflow
