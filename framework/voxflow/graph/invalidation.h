#pragma once
// How much of a processor a change makes stale (Inviwo's three levels).
//
// A property that only feeds a uniform needs the processor to run again
// (InvalidOutput); one that changes a shader #define or a buffer layout also
// needs its GL resources rebuilt first (InvalidResources). Levels are ordered:
// a processor keeps the highest level it was given until it runs.
namespace voxflow {

enum class InvalidationLevel { Valid = 0, InvalidOutput = 1, InvalidResources = 2 };

}  // namespace voxflow
