// voxflow --version: what a bug report and a plugin author need to know.
#include <iostream>

#include "cli.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/plugin/module.h"

#ifndef VOXFLOW_VERSION
#define VOXFLOW_VERSION "unknown"
#endif

namespace voxflow::cli {

int versionCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {});
  if (options.help || !options.positional.empty()) {
    std::cout << "usage: voxflow --version\n\nPrints the version, the plugin ABI number, the compiler ABI tag and,\n"
                 "when a headless GL context can be made, the renderer.\n";
    return options.help ? kOk : kUsage;
  }
  std::cout << "voxflow " << VOXFLOW_VERSION << "\n";
  std::cout << "plugin ABI " << kPluginAbiVersion << "\n";
  std::cout << "compiler ABI tag " << kCxxAbiTag << " (compiler " << __VERSION__ << ")\n";
  try {
    auto context = gl::createHeadlessContext();
    std::cout << "renderer " << context->description() << "\n";
  } catch (const std::exception& e) {
    std::cout << "renderer none (" << e.what() << ")\n";
  }
  return kOk;
}

}  // namespace voxflow::cli
