#include "labels/label_statistics/label_statistics.h"

#include <stdexcept>

#include "labels/label_styles.h"
#include "voxflow/io/atomic_file.h"
#include "voxflow/workspace/output_policy.h"

namespace voxflow {

const ProcessorInfo LabelStatistics::processorInfo{
    "LabelStatistics", "Label Statistics", "Output",
    "Measures every label of a label map: voxel count, volume in mm^3 and bounding box, as a table and as a CSV "
    "or JSON file.",
    true};

LabelStatistics::LabelStatistics() : Processor(processorInfo) {
  addPort(volumeIn_);
  addPort(statisticsOut_);
  addProperty(file_);
  file_.document("Also written here, atomically and only where the output policy allows: .csv (one row per label) "
                 "or .json (the table); empty: the table goes only to the outport.");
}

void LabelStatistics::process(EvaluationContext& ctx) {
  const std::shared_ptr<const Volume> volume = volumeIn_.data();
  if (!volume) throw std::runtime_error("no volume");
  const LabelTable labels = LabelStyles::presentLabels(*volume, "LabelStatistics");
  auto table = std::make_shared<const LabelStatisticsTable>(measureLabels(*volume, labels));
  statisticsOut_.setData(table);
  const std::filesystem::path& requested = file_.get();
  if (requested.empty()) return;
  const auto ext = requested.extension();
  if (ext != ".csv" && ext != ".json")
    throw std::runtime_error(requested.string() + ": the file name must end in .csv or .json");
  // A workspace does not choose where files go: the output policy does.
  writeFileAtomically(checkedOutputPath(ctx, requested), ext == ".csv" ? table->csv() : table->json());
  ++writes_;
}

}  // namespace voxflow
