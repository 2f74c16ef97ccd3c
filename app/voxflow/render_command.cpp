// voxflow render: evaluate a workspace headlessly, one PNG per canvas.
#include <iostream>

#include <unistd.h>

#include "base/canvas/canvas.h"
#include "cli.h"
#include "common/app_setup.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/workspace/input_policy.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--plugin F]... [--python F.py]...
                      [--inputs-within DIR]...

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
  --inputs-within DIR    read only files inside DIR (repeatable), for a workspace
                         from elsewhere: a file property naming anything else is
                         refused (by default any file you can read may be read)
)";

std::string listIds(const Network& net) {
  std::string s;
  for (auto& p : net.processors()) s += (s.empty() ? "" : ", ") + p->id();
  return s;
}

void applySet(Network& net, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw UsageError("--set expects PROC.PROP=VALUE, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto parts = splitPath(path);
  if (!parts) throw UsageError("--set " + assignment + ": '" + path + "' is not of the form PROC.PROP");
  Processor* proc = net.find(parts->first);
  if (!proc) throw UsageError("--set " + assignment + ": no processor '" + parts->first + "' (the workspace has: " +
                              listIds(net) + ")");
  Property* prop = proc->property(parts->second);
  if (!prop) {
    std::string known;
    for (auto* q : proc->properties()) known += (known.empty() ? "" : ", ") + q->id();
    throw UsageError("--set " + assignment + ": " + proc->info().type + " '" + proc->id() + "' has no property '" +
                     parts->second + "' (it has: " + known + ")");
  }
  if (auto err = prop->setFromString(value)) throw UsageError("--set " + assignment + ": " + *err);
}

// Why a canvas got no image: the statuses of what it depends on.
void explainFailure(const Evaluator& evaluator, const Canvas& canvas) {
  std::cerr << "canvas '" << canvas.id() << "' has no image: " << canvas.status().toString() << "\n";
  for (auto* p : evaluator.order()) {
    auto status = p->status();
    if (!status.isReady() && p != &canvas) std::cerr << "  " << p->id() << " (" << p->info().type << "): "
                                                     << status.toString() << "\n";
  }
}

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python", "--out", "--size", "--set", "--inputs-within"});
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

  auto loaded = loadWorkspace(file, setup.registry);
  if (!loaded.ok()) {
    std::cerr << file.string() << " does not load:\n";
    printProblems(std::cerr, loaded.problems);
    return kFailed;
  }
  Network& net = *loaded.network;
  for (const auto& s : options.sets) applySet(net, s);
  std::vector<Canvas*> canvases;
  for (auto& p : net.processors())
    if (auto* c = dynamic_cast<Canvas*>(p.get())) canvases.push_back(c);
  if (canvases.empty()) {
    std::cerr << file.string() << " has no Canvas processor, so there is nothing to render\n";
    return kFailed;
  }
  if (options.size)
    for (auto* c : canvases) c->setSize(*options.size);

  try {
    context = gl::createHeadlessContext();
  } catch (const gl::Unavailable& e) {
    std::cerr << "voxflow render: " << e.what() << "\n";
    return kFailed;
  }
  // One size limit, the GL's: a canvas (from the workspace or --size) the GL
  // cannot render is a usage error, never a silently smaller PNG.
  const int maxSide = context->info().maxImageSide();
  for (auto* c : canvases)
    if (c->size().x > maxSide || c->size().y > maxSide) {
      std::cerr << "voxflow render: canvas '" << c->id() << "' is " << c->size().x << "x" << c->size().y
                << " pixels; this OpenGL (" << context->description() << ") renders at most " << maxSide
                << " pixels per side\n";
      return kUsage;
    }
  gl::VolumeTextures textures;
  try {
    textures.setBudget(gl::VolumeTextures::configuredBudget());
  } catch (const std::invalid_argument& e) {
    std::cerr << "voxflow render: " << e.what() << "\n";
    return kUsage;
  }
  EvaluationContext ctx;
  ctx.gl = context.get();
  ctx.volumeTextures = &textures;
  // Progress on a terminal only, redrawn in place; nothing in a pipe or a log.
  const bool terminal = isatty(STDERR_FILENO);
  if (terminal) {
    ctx.progress = [](float fraction, std::string_view what) {
      std::cerr << "\r\033[K  " << static_cast<int>(fraction * 100.0f + 0.5f) << "% " << what << std::flush;
    };
  }
  // Processors that write files may write only inside the output folder
  // (output_policy.h): a workspace does not choose where files go.
  // The folder exists before the evaluation: writers (MeshWriter) write there too.
  const std::filesystem::path outDir = options.out.value_or(".");
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) {
    std::cerr << "voxflow render: cannot create output folder '" << outDir.string() << "': " << ec.message() << "\n";
    return kFailed;
  }
  OutputPolicy outputs;
  outputs.allowFolder(outDir);
  ctx.outputs = &outputs;
  InputPolicy inputs;
  for (const auto& folder : options.inputsWithin) {
    if (!std::filesystem::is_directory(folder))
      throw UsageError("--inputs-within " + folder.string() + ": no such folder");
    inputs.allowFolder(folder);
  }
  ctx.inputs = &inputs;
  Evaluator evaluator(net);
  evaluator.evaluate(ctx);
  if (terminal) std::cerr << "\r\033[K" << std::flush;

  int result = kOk;
  // A sink that is not a canvas (a writer) failing fails the render too.
  for (const auto& p : net.processors())
    if (p->isSink() && !dynamic_cast<Canvas*>(p.get()) && p->status().isError()) {
      std::cerr << p->id() << " (" << p->info().type << "): " << p->status().toString() << "\n";
      result = kFailed;
    }
  for (auto* canvas : canvases) {
    auto image = canvas->image();
    if (!image) {
      explainFailure(evaluator, *canvas);
      result = kFailed;
      continue;
    }
    const auto path = outDir / (canvas->id() + ".png");
    writePng(*image, path);
    std::cout << path.string() << "\n";
  }
  // Free GL objects while the context is current, before it goes.
  loaded.network.reset();
  textures.clear();
  return result;
}

}  // namespace voxflow::cli
