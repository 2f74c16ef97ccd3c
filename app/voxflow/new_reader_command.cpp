// voxflow new-reader NAME --extension EXT [--dir DIR]: writes a module
// project with one volume reader for EXT files that builds against an
// installed Voxflow (find_package(voxflow)), with a GoogleTest test that
// loads the module beside the standard ones and reads a file through the
// application's readers and a VolumeSource. The templates are files
// (app/voxflow/templates/reader/, embedded: scaffold.h).
#include <cctype>
#include <iostream>
#include <regex>

#include "cli.h"
#include "scaffold.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow new-reader NAME --extension EXT [--dir DIR]

Writes a module project with one volume reader class NAME (CamelCase, e.g.
AnalyzeReader) for files ending in EXT (e.g. .vol) into DIR (default:
./<name in snake_case>), which must not exist or be empty:
  CMakeLists.txt            find_package(voxflow) and voxflow_add_plugin(...)
  src/<name>.h, .cpp        the reader (a placeholder text format to replace)
  src/module.cpp            the module's entry point (VOXFLOW_MODULE)
  tests/test_<name>.cpp     a GoogleTest test reading a file through the module
  README.md                 how to build, test and use it
Build it with:  cmake -S DIR -B DIR/build -DCMAKE_PREFIX_PATH=<voxflow prefix> &&
                cmake --build DIR/build && ctest --test-dir DIR/build
)";

}  // namespace

int newReaderCommand(const std::vector<std::string>& args) {
  const ScaffoldArgs parsed = parseScaffoldArgs(args, {"--extension"});
  if (parsed.help) {
    std::cout << kHelp;
    return kOk;
  }
  const std::string& name = parsed.name;
  std::string extension = parsed.option("--extension");
  std::filesystem::path dir = parsed.option("--dir");
  if (extension.empty()) throw UsageError("--extension EXT is required (e.g. --extension .vol)");
  if (extension.front() != '.') extension = "." + extension;
  // Lower case, as the registry matches extensions; letters, digits, dots only.
  if (!std::regex_match(extension, std::regex(R"(\.[a-z0-9]+(\.[a-z0-9]+)*)")))
    throw UsageError("--extension must be like .vol or .img.gz (lower-case letters and digits), got '" + extension +
                     "'");
  const std::string snake = snakeCase(name);
  if (dir.empty()) dir = snake;
  std::string magic;  // the placeholder format's first word: the name in capitals
  for (char c : name) magic += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  const TemplateValues values{{"NAME", name},          {"SNAKE", snake}, {"TITLE", titleCase(name)},
                              {"EXT", extension},      {"MAGIC", magic}, {"VERSION_MM", sdkVersion()}};
  const std::vector<ScaffoldFile> files{{"CMakeLists.txt", "reader/CMakeLists.txt.tpl"},
                                        {"README.md", "reader/README.md.tpl"},
                                        {"src/module.cpp", "reader/module.cpp.tpl"},
                                        {"src/" + snake + ".h", "reader/reader.h.tpl"},
                                        {"src/" + snake + ".cpp", "reader/reader.cpp.tpl"},
                                        {"tests/test_" + snake + ".cpp", "reader/reader_test.cpp.tpl"}};
  return writeScaffold("new-reader", dir, files, values) ? kOk : kFailed;
}

}  // namespace voxflow::cli
