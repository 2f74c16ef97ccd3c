// voxflow: the headless command line of the Voxflow framework.
#include <cstdio>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "cli.h"

namespace {

const char* kUsageText = R"(usage: voxflow COMMAND [ARGS...]

Commands:
  render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--plugin F]... [--distributed]
                       evaluate a workspace headlessly and write DIR/<canvas id>.png per canvas
  batch MANIFEST --out DIR [--jobs N] [--index I|I:STRIDE] [--plugin F]...
                       render every job of a manifest (JSON or CSV) into DIR/<job>/<canvas id>.png
                       with DIR/summary.json; Slurm arrays, GNU parallel: see docs/scale.md
  animate WORKSPACE --out DIR [--format png|mp4|webm|gif] [--fps F] [--frames A:B] [--resume] ...
                       render the workspace's animation: DIR/<canvas>-00000.png per frame, a video
  validate WORKSPACE [--plugin F]...
                       check a workspace; list every problem and exit 1 if there are any
  processors [--plugin F]...
                       print every registered processor type as JSON
  plugins [--plugin F]...
                       list the plugin search path and each plugin found: loaded or refused (why)
  new-processor NAME [--dir DIR] [--kind image|volume|render]
                       write a plugin project with one processor, its test and a README
  new-reader NAME --extension EXT [--dir DIR]
                       write a module project with one volume reader, its test and a README
  --version            print the version, plugin ABI, compiler ABI tag and GL renderer
  info FILE_OR_FOLDER [--series S] [--header-only] [--quiet] [--plugin F]...
                       print JSON describing a volume file or DICOM folder (dimensions, spacing, ...)
  formats [--plugin F]...
                       print JSON listing the volume formats that can be read, with their modules

Plugins are loaded from <prefix>/lib/voxflow/plugins, $XDG_DATA_HOME/voxflow/plugins
(default ~/.local/share/voxflow/plugins), the folders and files in VOXFLOW_PLUGIN_PATH
(':'-separated) and --plugin, in that order; see 'voxflow plugins'.
--python F.py (render, validate, processors) runs a Python file that registers
processors written in Python (voxflow built with Python only).
Run 'voxflow COMMAND --help' for a command's details.
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace voxflow::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    std::cerr << kUsageText;
    return kUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  try {
    if (command == "-h" || command == "--help" || command == "help") {
      std::cout << kUsageText;
      return kOk;
    }
    if (command == "processors") return processorsCommand(args);
    if (command == "validate") return validateCommand(args);
    if (command == "render") return renderCommand(args);
    if (command == "animate") return animateCommand(args);
    if (command == "info") return infoCommand(args);
    if (command == "plugins") return pluginsCommand(args);
    if (command == "new-processor") return newProcessorCommand(args);
    if (command == "new-reader") return newReaderCommand(args);
    if (command == "--version" || command == "version") return versionCommand(args);
    if (command == "formats") return formatsCommand(args);
    if (command == "batch") return batchCommand(args);
    std::cerr << "voxflow: unknown command '" << command << "'\n\n" << kUsageText;
    return kUsage;
  } catch (const UsageError& e) {
    std::cerr << "voxflow " << command << ": " << e.what() << "\n(run 'voxflow " << command
              << " --help' for usage)\n";
    return kUsage;
  } catch (const std::bad_alloc&) {
    std::cerr << "voxflow " << command << ": error: out of memory\n";
    return kFailed;
  } catch (const std::exception& e) {
    std::cerr << "voxflow " << command << ": error: " << e.what() << "\n";
    return kFailed;
  } catch (...) {
    // Plugins are foreign code: whatever they throw ends here, not in abort().
    std::cerr << "voxflow " << command << ": error: an unknown exception (not a std::exception) was thrown\n";
    return kFailed;
  }
}
