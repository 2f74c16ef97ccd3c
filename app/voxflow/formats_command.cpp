// voxflow formats: the volume formats the readers know.
#include <iostream>

#include "cli.h"
#include "common/app_setup.h"
#include "voxflow/io/volume_reader_registry.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow formats [--plugin F]...

Prints JSON: one entry per volume reader, in the order content sniffing
tries them: name (what `voxflow info` says as format), module (which module
adds it: medical_io for the standard ones, a plugin's name), extensions
(matched case-insensitively; the longest match wins), folders (whether a
folder is scanned), reads (what it reads). A file whose extension no reader
claims is recognised by its first bytes where the format has a signature.
)";

}  // namespace

int formatsCommand(const std::vector<std::string>& args) {
  const auto options = parseOptions(args, {"--plugin"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (!options.positional.empty()) throw UsageError("takes no arguments");
  AppSetup setup;
  setUpApplication(setup, options.plugins);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";
  const VolumeReaderRegistry& readers = setup.modules.volumeReaders();
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : readers.readers()) {
    const VolumeReaderInfo& info = r->info();
    list.push_back({{"name", info.name},
                    {"module", readers.moduleOf(*r)},
                    {"extensions", info.extensions},
                    {"folders", info.readsFolders},
                    {"reads", info.reads}});
  }
  std::cout << list.dump(2) << "\n";
  return kOk;
}

}  // namespace voxflow::cli
