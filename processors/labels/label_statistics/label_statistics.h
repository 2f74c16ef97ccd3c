#pragma once
// LabelStatistics: voxel count, volume (mm^3) and bounding box of every
// label of a label map (label_statistics_table.h), as a table on its port
// and, where `file` is set, as a CSV or JSON file written through the
// output policy (only where the user allowed writing: the CLI's --out
// folder, a file chosen in the editor).
//
// Inports:
//   volume (Volume)      a label map; anything else is the error status
// Outports:
//   statistics (LabelStatistics)  one row per label of the table and per
//                        value present (LabelStyles::presentLabels), by value
// Properties:
//   file                 .csv or .json, or empty (nothing is written). The
//                        file is written atomically whenever the volume or
//                        the file changes.
//
// A sink (like MeshWriter): the evaluator runs it, and with it everything
// upstream, so `voxflow render` writes the file.
#include "voxflow/graph/processor.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/properties/file_path_property.h"
#include "labels/label_statistics/label_statistics_table.h"

namespace voxflow {

class LabelStatistics : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  LabelStatistics();

  int writeCount() const { return writes_; }

 protected:
  void process(EvaluationContext& ctx) override;

 private:
  VolumeInport volumeIn_{"volume", "The label map to measure"};
  LabelStatisticsOutport statisticsOut_{"statistics", "Voxels, mm^3 and bounding box per label"};
  FilePathProperty file_{"file", "File (.csv or .json; empty: none)", {}, ".csv .json"};
  int writes_ = 0;
};

}  // namespace voxflow
