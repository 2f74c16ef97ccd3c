// voxflow new-processor NAME [--dir DIR] [--kind image|volume|render]:
// writes a plugin project that builds against an installed Voxflow
// (find_package(voxflow)): one processor with an inport, an outport and two
// properties, a shader for `render`, a GoogleTest test that runs it on a
// phantom through a real network, and a README.
//
// The templates (app/voxflow/templates/processor/, embedded at build time:
// scaffold.h) use only the basic processor API (ports, properties,
// process(), initializeResources()), which the ABI-number policy in
// docs/plugins.md keeps stable.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.h"
#include "scaffold.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow new-processor NAME [--dir DIR] [--kind image|volume|render]

Writes a plugin project for one processor class NAME (CamelCase, e.g. DepthGlow) into DIR
(default: ./<name in snake_case>), which must not exist or be empty:
  CMakeLists.txt            find_package(voxflow) and voxflow_add_plugin(...)
  src/<name>.h, .cpp        the processor: an inport, an outport, two properties
  src/<name>.frag           its fragment shader (--kind render)
  src/plugin.cpp            the plugin's entry point (VOXFLOW_MODULE)
  tests/test_<name>.cpp     a GoogleTest test running it on a phantom through a network
  README.md                 how to build, test and use it
Kinds: image (Image -> Image, CPU), volume (Volume -> Volume, CPU, default),
       render (Volume -> Image, OpenGL fragment shader).
Build it with:  cmake -S DIR -B DIR/build -DCMAKE_PREFIX_PATH=<voxflow prefix> &&
                cmake --build DIR/build && ctest --test-dir DIR/build
)";

}  // namespace

int newProcessorCommand(const std::vector<std::string>& args) {
  const ScaffoldArgs parsed = parseScaffoldArgs(args, {"--kind"});
  if (parsed.help) {
    std::cout << kHelp;
    return kOk;
  }
  const std::string& name = parsed.name;
  const std::string kind = parsed.option("--kind", "volume");
  if (kind != "image" && kind != "volume" && kind != "render")
    throw UsageError("--kind must be image, volume or render, got '" + kind + "'");
  std::filesystem::path dir = parsed.option("--dir");
  const std::string snake = snakeCase(name);
  if (dir.empty()) dir = snake;
  const bool render = kind == "render";
  const TemplateValues values{{"NAME", name},
                              {"SNAKE", snake},
                              {"TITLE", titleCase(name)},
                              {"KIND", kind},
                              {"VERSION_MM", sdkVersion()},
                              {"SHADERS", render ? "\n  SHADERS src/" + snake + ".frag" : ""},
                              {"SHADER_NOTE", render ? " and its shader embedded" : ""}};
  // The kind's header, source and test: templates/processor/<kind>.h.tpl, ...
  std::vector<ScaffoldFile> files{{"CMakeLists.txt", "processor/CMakeLists.txt.tpl"},
                                  {"README.md", "processor/README.md.tpl"},
                                  {"src/plugin.cpp", "processor/plugin.cpp.tpl"},
                                  {"src/" + snake + ".h", "processor/" + kind + ".h.tpl"},
                                  {"src/" + snake + ".cpp", "processor/" + kind + ".cpp.tpl"},
                                  {"tests/test_" + snake + ".cpp", "processor/" + kind + "_test.cpp.tpl"}};
  if (render) files.push_back({"src/" + snake + ".frag", "processor/render.frag.tpl"});
  return writeScaffold("new-processor", dir, files, values) ? kOk : kFailed;
}

}  // namespace voxflow::cli
