// voxflow info: what a volume file or folder holds.
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli.h"
#include "common/app_setup.h"
#include "voxflow/io/label_tables/label_table_file.h"
#include "voxflow/io/volume_file.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow info FILE_OR_FOLDER [--series INDEX|UID] [--label-table FILE] [--header-only] [--quiet]
                    [--plugin F]...

Prints JSON describing a volume file, or the DICOM series in a folder:
file, format, dimensions, timesteps, spacing (mm), world_extent (mm),
voxel_type, stored_type, min, max, times (s), model_to_world (4x4 rows:
Volume's unit cube to patient coordinates, LPS mm) and each format's own
keys (DICOM: series [{index, uid, description, modality, number, size}],
series_index, series_uid). `voxflow formats` lists what can be read.

  --series S      the DICOM series to describe (index or UID; default: the first)
  --label-table F read the volume as a label map with this table (Slicer .ctbl/.csv,
                  ITK-SNAP, FreeSurfer LUT), as VolumeSource's label_table: `labels`
                  then lists its names and colours (needs the voxels: not with --header-only)
  --header-only   read headers only: no min/max (no voxel data is read)
  --quiet         no progress bar (it is only drawn when stderr is a terminal)
)";

// A one-line bar on a terminal, redrawn in place; nothing anywhere else.
class ProgressBar {
 public:
  explicit ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO)) {}
  ~ProgressBar() {
    if (drawn_) std::fprintf(stderr, "\r\033[K");
  }
  void update(float f, std::string_view what) {
    if (!enabled_) return;
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(std::clamp(f, 0.0f, 1.0f) * kWidth);
    std::fprintf(stderr, "\r\033[K[%s%s] %3d%% %.*s", std::string(filled, '#').c_str(),
                 std::string(kWidth - filled, ' ').c_str(), static_cast<int>(f * 100.0f),
                 static_cast<int>(std::min<std::size_t>(what.size(), 60)), what.data());
    std::fflush(stderr);
    drawn_ = true;
  }

 private:
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace

int infoCommand(const std::vector<std::string>& args) {
  bool quiet = false, headerOnly = false;
  VolumeReadOptions options;
  std::filesystem::path labelTable;
  std::vector<std::string> rest;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == "--quiet" || args[i] == "-q") quiet = true;
    else if (args[i] == "--header-only") headerOnly = true;
    else if (args[i] == "--series") {
      if (i + 1 >= args.size()) throw UsageError("option --series needs a value (an index or a series UID)");
      options.series = args[++i];
    } else if (args[i].rfind("--series=", 0) == 0) {
      options.series = args[i].substr(9);
    } else if (args[i] == "--label-table") {
      if (i + 1 >= args.size()) throw UsageError("option --label-table needs a label-table file");
      labelTable = args[++i];
    } else {
      rest.push_back(args[i]);
    }
  }
  auto parsed = parseOptions(rest, {"--plugin"});
  if (parsed.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (parsed.positional.size() != 1) throw UsageError("expects exactly one FILE or FOLDER");
  if (!labelTable.empty() && headerOnly)
    throw UsageError("--label-table needs the voxels (the values present): drop --header-only");
  if (!labelTable.empty()) options.labelTable = std::make_shared<const LabelTable>(readLabelTableFile(labelTable));
  // The readers come from the modules, so a plugin's format is described too.
  AppSetup setup;
  setUpApplication(setup, parsed.plugins);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";
  nlohmann::json j;
  {
    ProgressBar bar(!quiet);
    options.progress = [&](float f, std::string_view what) { bar.update(f, what); };
    j = describeVolumeFile(setup.modules.volumeReaders(), parsed.positional.front(), options, !headerOnly);
  }
  // Bytes from a header (descriptions, file names) need not be UTF-8:
  // replace what is not, so the output stays valid JSON.
  std::cout << j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
  return kOk;
}

}  // namespace voxflow::cli
