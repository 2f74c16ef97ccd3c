// voxflow render: evaluate a workspace headlessly, one PNG per canvas.
#include <charconv>
#include <iostream>

#include <unistd.h>

#include "cli.h"
#include "common/app_setup.h"
#include "distributed_render.h"
#include "render_job.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--frame N]
                      [--plugin F]... [--python F.py]... [--inputs-within DIR]...

Evaluates the workspace with a headless OpenGL context (EGL; Mesa llvmpipe works
without a GPU or display) and writes DIR/<canvas id>.png for every canvas,
printing each path. DIR defaults to the current folder and is created if needed.

  --size WxH             render every canvas at this size instead of its own
  --set PROC.PROP=VALUE  set a property before rendering (repeatable); VALUE is
                         JSON or plain text: --set raycaster.mode=mip
                         --set crosshair.position=0.57,0.08 (normalised, (0,0) top-left)
                         --set canvas.size=[800,600]
  --frame N              render frame N of the workspace's animation (the picture
                         'voxflow animate' writes as <canvas>-0000N.png)
  --python F.py          run a Python file first (repeatable): the processors it
                         registers with voxflow.register can be in the workspace
                         (only in a voxflow built with Python)
  --inputs-within DIR    read only files inside DIR (repeatable), for a workspace
                         from elsewhere: a file property naming anything else is
                         refused (by default any file you can read may be read)
  --distributed          under mpirun: every rank renders its brick of the volume and
                         the pictures are composited; rank 0 writes the PNGs
                         (a voxflow built with MPI; docs/scale.md)
  --ghost N              with --distributed: ghost layers around each brick (default 2)
  --compositing M        with --distributed: how the ranks composite: binary-swap
                         (default), radix-k (two levels of the k-d tree a round:
                         half the rounds) or direct-send (one round, N (N - 1)
                         messages)
)";

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python", "--out", "--size", "--set", "--frame", "--ghost",
                                     "--compositing", "--inputs-within"},
                              {"--distributed"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one WORKSPACE file");
  const std::filesystem::path file = options.positional.front();

  const auto ghostText = options.value("--ghost");
  const bool distributed = options.flag("--distributed");
  if (ghostText && !distributed) throw UsageError("--ghost goes with --distributed");
  int ghost = 2;
  if (ghostText) {
    auto r = std::from_chars(ghostText->data(), ghostText->data() + ghostText->size(), ghost);
    if (r.ec != std::errc() || r.ptr != ghostText->data() + ghostText->size() || ghost < 0 || ghost > 8)
      throw UsageError("--ghost expects a number of voxel layers from 0 to 8, got '" + *ghostText + "'");
  }
  const auto compositingText = options.value("--compositing");
  if (compositingText && !distributed) throw UsageError("--compositing goes with --distributed");
  const auto compositing = compositingText ? sortlast::scheduleFromName(*compositingText) : sortlast::Schedule::BinarySwap;
  if (!compositing)
    throw UsageError("--compositing expects binary-swap, radix-k or direct-send, got '" + *compositingText + "'");
  std::optional<int> frame;
  if (auto it = options.values.find("--frame"); it != options.values.end()) {
    int n = -1;
    const auto& text = it->second;
    auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 0)
      throw UsageError("--frame expects a frame number >= 0, got '" + text + "'");
    frame = n;
  }
  // MPI before anything else and finalised last.
  std::unique_ptr<MpiSession> mpi;
  if (distributed) mpi = std::make_unique<MpiSession>();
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
  job.frame = frame;
  for (const auto& folder : options.inputsWithin) {
    if (!std::filesystem::is_directory(folder))
      throw UsageError("--inputs-within " + folder.string() + ": no such folder");
    job.inputsWithin.push_back(folder);
  }
  // Progress on a terminal only, redrawn in place; nothing in a pipe or a log.
  job.showProgress = isatty(STDERR_FILENO) && !mpi;
  if (mpi) {
    const DistributedRender setup{mpi->rank(), mpi->ranks(), ghost, *compositing};
    job.rewire = [setup](Network& net) { return rewireForSortLast(net, setup); };
    job.writeOutputs = mpi->rank() == 0;
  }
  const RenderResult result = renderJob(job, setup.registry, *context, std::cerr);
  for (const auto& path : result.outputs) std::cout << path.string() << "\n";
  return result.code;
}

}  // namespace voxflow::cli
