#pragma once
// The generic composite: a processor whose inside is data, not C++. Made in
// the editor by grouping processors (grouping.h), or from a composite file
// that registers it as a processor type of its own (composite_file.h).
//
// A workspace saves a `Composite` with its inside:
//
//   {"id": "edges", "type": "Composite",
//    "composite": {"network": {"processors": [...], "connections": [...], "links": [...]},
//                  "inports":  [{"name": "volume", "to": ["render.volume"]}],
//                  "outports": [{"name": "image", "from": "edges.image"}],
//                  "properties": ["render.transfer_function", "edges.color"]},
//    "properties": {"transfer_function": [...]}}
//
// The exposed properties are saved once, in the outer "properties" under
// their own ids; the inner processors' entries leave them out. A type from
// a composite file is saved like any processor: by type and properties.
#include "voxflow/composite/composite_processor.h"

namespace voxflow {

class Composite : public CompositeProcessor {
 public:
  static const ProcessorInfo processorInfo;  // type "Composite"
  Composite() : CompositeProcessor(processorInfo) {}
  // A type defined by a composite file; `info` outlives the processor.
  explicit Composite(const ProcessorInfo& info) : CompositeProcessor(info) {}

  // Building the inside (the loader, grouping): as CompositeProcessor's.
  using CompositeProcessor::exposeInnerProperty;
  using CompositeProcessor::exposeInport;
  using CompositeProcessor::exposeOutport;
  // Whether the workspace saves its inside (true for plain `Composite`; a
  // type from a composite file has its inside in the file).
  bool savesInside() const { return &info() == &processorInfo; }
  // Stops listing an inner property as this processor's own.
  using CompositeProcessor::unexposeInnerProperty;
};

}  // namespace voxflow
