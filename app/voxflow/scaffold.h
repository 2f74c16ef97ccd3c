#pragma once
// Writing a project from templates: what `voxflow new-processor` and
// `voxflow new-reader` share. The templates are files under
// app/voxflow/templates/ (processor/, reader/), embedded into the program at
// build time the way shaders are, and filled by replacing @KEY@ tags.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace voxflow::cli {

using TemplateValues = std::map<std::string, std::string>;

struct ScaffoldFile {
  std::filesystem::path path;  // relative to the project folder
  std::string templateName;    // e.g. "processor/plugin.cpp.tpl"
};

// A scaffold command's arguments: NAME, then options that each take a value
// (`--dir DIR`, and those in `valueOptions`), or -h/--help. Throws
// UsageError for an unknown option, a missing value or not exactly one NAME
// (unless help is asked for).
struct ScaffoldArgs {
  std::string name;
  std::map<std::string, std::string> options;  // "--dir" -> "x"
  bool help = false;
  std::string option(const std::string& key, std::string fallback = {}) const {
    auto it = options.find(key);
    return it == options.end() ? fallback : it->second;
  }
};
ScaffoldArgs parseScaffoldArgs(const std::vector<std::string>& args, const std::vector<std::string>& valueOptions);

// "DepthGlow" -> "depth_glow", "Depth Glow".
std::string snakeCase(const std::string& camel);
std::string titleCase(const std::string& camel);
// Throws UsageError unless `name` is a CamelCase C++ class name.
void requireClassName(const std::string& name);
// The Voxflow version that writes the project, as "0.3" (find_package).
std::string sdkVersion();

// Writes each file (atomically) into `dir`, printing its path. `dir` must
// not exist or be empty; otherwise, or when a folder cannot be made, says so
// on stderr (naming `command`) and returns false.
bool writeScaffold(const std::string& command, const std::filesystem::path& dir,
                   const std::vector<ScaffoldFile>& files, const TemplateValues& values);

}  // namespace voxflow::cli
