// voxflow plugins: where plugins are looked for, and what became of each
// file found there: loaded (with its types), or refused (with the reason).
#include <iostream>

#include "cli.h"
#include "common/app_setup.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow plugins [--plugin F]...

Lists the plugin search path, in the order it is read:
  install              <prefix>/lib/voxflow/plugins (next to this program)
  user                 $XDG_DATA_HOME/voxflow/plugins (default ~/.local/share/voxflow/plugins)
  VOXFLOW_PLUGIN_PATH  its folders and files (':'-separated)
  --plugin             the files named on the command line
then every module, built in or from a plugin: "NAME VERSION (built in | FILE): N processor types,
N readers[, needs A, B]", then every plugin file found: "loaded NAME FILE: TYPES [readers: ...]"
or "refused FILE: REASON", and every processor type a later plugin also registered (the first
one wins).
Exits 0 even when a plugin is refused: a refused plugin is reported, never fatal.
)";

}  // namespace

int pluginsCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (!options.positional.empty()) throw UsageError("unexpected argument '" + options.positional.front() + "'");
  AppSetup setup;
  setUpApplication(setup, options.plugins);
  std::cout << "search path:\n";
  for (const auto& entry : pluginSearchPath()) {
    std::error_code ec;
    const char* state = std::filesystem::is_directory(entry.path, ec)  ? ""
                        : std::filesystem::exists(entry.path, ec) ? " (file)"
                                                                  : " (does not exist)";
    std::cout << "  " << entry.foundIn << "  " << entry.path.string() << state << "\n";
  }
  for (const auto& f : options.plugins) std::cout << "  --plugin  " << f.string() << "\n";
  std::cout << "modules:\n";
  for (const auto& m : setup.modules.modules()) {
    std::size_t types = 0, readers = 0;
    for (const auto* r : setup.registry.all()) types += r->origin == m.name;
    for (const auto& r : setup.modules.volumeReaders().readers())
      readers += setup.modules.volumeReaders().moduleOf(*r) == m.name;
    std::cout << "  " << m.name << "  " << m.version << "  (" << (m.file.empty() ? "built in" : m.file.string())
              << "): " << types << " processor types, " << readers << " readers";
    for (std::size_t i = 0; i < m.requiredModules.size(); ++i) std::cout << (i ? ", " : "; needs ") << m.requiredModules[i];
    std::cout << "\n";
  }
  std::cout << "plugins:\n";
  if (setup.plugins.records().empty()) std::cout << "  (none found)\n";
  for (const auto& r : setup.plugins.records()) {
    if (r.state == PluginRecord::State::Loaded) {
      std::cout << "  loaded  " << r.name << "  " << r.file.string() << "  (" << r.foundIn << "):";
      for (const auto& t : r.types) std::cout << " " << t;
      if (!r.readers.empty()) std::cout << "  readers:";
      for (const auto& t : r.readers) std::cout << " " << t;
      std::cout << "\n";
    } else {
      std::cout << "  refused  " << r.file.string() << "  (" << r.foundIn << "): " << r.reason << "\n";
    }
    for (const auto& c : r.conflicts) std::cout << "  conflict  " << c << "\n";
  }
  return kOk;
}

}  // namespace voxflow::cli
