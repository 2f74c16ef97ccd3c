// voxflow info: what a volume file holds.
#include <iostream>

#include "cli.h"
#include "voxflow/io/volume_file.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow info FILE

Prints JSON describing a volume file: file, format, dimensions, timesteps,
spacing (mm), voxel_type, min, max. Reads NIfTI-1 (.nii, .nii.gz).
)";

}  // namespace

int infoCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one FILE");
  std::cout << describeVolumeFile(options.positional.front()).dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return kOk;
}

}  // namespace voxflow::cli
