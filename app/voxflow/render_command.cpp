// voxflow render: evaluate a workspace headlessly, one PNG per canvas.
#include <iostream>

#include <unistd.h>

#include "cli.h"
#include "common/app_setup.h"
#include "render_job.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--plugin F]... [--python F.py]...

Evaluates the workspace with a headless OpenGL context (EGL; Mesa llvmpipe works
without a GPU or display) and writes DIR/<canvas id>.png for every canvas,
printing each path. DIR defaults to the current folder and is created if needed.

  --size WxH             render every canvas at this size instead of its own
  --set PROC.PROP=VALUE  set a property before rendering (repeatable); VALUE is
                         JSON or plain text: --set raycaster.mode=mip
                         --set crosshair.position=0.57,0.08 (normalised, (0,0) top-left)
                         --set canvas.size=[800,600]
  --python F.py          run a Python file first (repeatable): the processors it
                         registers with voxflow.register can be in the workspace
                         (only in a voxflow built with Python)
)";

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python", "--out", "--size", "--set"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one WORKSPACE file");
  const std::filesystem::path file = options.positional.front();

  // Declared first so it is destroyed last: GL objects die with it current.
  std::unique_ptr<gl::Context> context;
  AppSetup setup;
  setUpApplication(setup, options.plugins);
  loadPythonFiles(setup, options.python);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";

  try {
    context = gl::createHeadlessContext();
  } catch (const gl::Unavailable& e) {
    std::cerr << "voxflow render: " << e.what() << "\n";
    return kFailed;
  }
  RenderJob job;
  job.workspace = file;
  job.sets = options.sets;
  job.size = options.size;
  job.outDir = options.out.value_or(".");
  // Progress on a terminal only, redrawn in place; nothing in a pipe or a log.
  job.showProgress = isatty(STDERR_FILENO);
  const RenderResult result = renderJob(job, setup.registry, *context, std::cerr);
  for (const auto& path : result.outputs) std::cout << path.string() << "\n";
  return result.code;
}

}  // namespace voxflow::cli
