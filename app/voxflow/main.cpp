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
  render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--plugin F]...
                       evaluate a workspace headlessly and write DIR/<canvas id>.png per canvas
  validate WORKSPACE [--plugin F]...
                       check a workspace; list every problem and exit 1 if there are any
  processors [--plugin F]...
                       print every registered processor type as JSON
  info FILE            print JSON describing a volume file (dimensions, timesteps, spacing, ...)

Plugins are also loaded from the folders and files in VOXFLOW_PLUGIN_PATH (':'-separated).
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
    if (command == "info") return infoCommand(args);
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
