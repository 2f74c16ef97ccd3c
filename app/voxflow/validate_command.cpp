// voxflow validate: does a workspace load cleanly?
#include <iostream>

#include "cli.h"
#include "common/app_setup.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow validate WORKSPACE [--plugin F]... [--python F.py]...

Loads the workspace and checks every processor type, property value, connection
and link. Prints 'ok' and exits 0 when it loads cleanly; otherwise prints every
problem with where it is and exits 1.
)";

}  // namespace

void printProblems(std::ostream& out, const std::vector<Problem>& problems) {
  constexpr std::size_t kShown = 100;
  for (std::size_t i = 0; i < problems.size() && i < kShown; ++i) out << "  " << problems[i].toString() << "\n";
  if (problems.size() > kShown) out << "  ... and " << problems.size() - kShown << " more\n";
}

int validateCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one WORKSPACE file");
  AppSetup setup;
  setUpApplication(setup, options.plugins);
  loadPythonFiles(setup, options.python);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";
  const std::filesystem::path file = options.positional.front();
  auto loaded = loadWorkspace(file, setup.registry);
  if (!loaded.ok()) {
    std::cerr << file.string() << ": " << loaded.problems.size()
              << (loaded.problems.size() == 1 ? " problem" : " problems") << ":\n";
    printProblems(std::cerr, loaded.problems);
    return kFailed;
  }
  std::cout << "ok: " << file.string() << " (" << loaded.network->processors().size() << " processors, "
            << loaded.network->connections().size() << " connections, " << loaded.network->links().size()
            << " links)\n";
  return kOk;
}

}  // namespace voxflow::cli
