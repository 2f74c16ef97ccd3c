#include "render_job.h"

#include <iostream>

#include "base/canvas/canvas.h"
#include "cli.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/workspace/input_policy.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::cli {
namespace {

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
void explainFailure(const Evaluator& evaluator, const Canvas& canvas, std::ostream& log) {
  log << "canvas '" << canvas.id() << "' has no image: " << canvas.status().toString() << "\n";
  for (auto* p : evaluator.order()) {
    auto status = p->status();
    if (!status.isReady() && p != &canvas) log << "  " << p->id() << " (" << p->info().type << "): "
                                               << status.toString() << "\n";
  }
}

}  // namespace

RenderResult renderJob(const RenderJob& job, const ProcessorRegistry& registry, gl::Context& context,
                       std::ostream& log) {
  RenderResult result;
  auto loaded = loadWorkspace(job.workspace, registry);
  if (!loaded.ok()) {
    log << job.workspace.string() << " does not load:\n";
    printProblems(log, loaded.problems);
    result.code = kFailed;
    return result;
  }
  Network& net = *loaded.network;
  for (const auto& s : job.sets) applySet(net, s);
  if (job.rewire)
    if (auto why = job.rewire(net)) {
      log << *why << "\n";
      result.code = kUsage;
      return result;
    }
  std::vector<Canvas*> canvases;
  for (auto& p : net.processors())
    if (auto* c = dynamic_cast<Canvas*>(p.get())) canvases.push_back(c);
  if (canvases.empty()) {
    log << job.workspace.string() << " has no Canvas processor, so there is nothing to render\n";
    result.code = kFailed;
    return result;
  }
  if (job.size)
    for (auto* c : canvases) c->setSize(*job.size);

  // One size limit, the GL's: a canvas (from the workspace or --size) the GL
  // cannot render is a usage error, never a silently smaller PNG.
  const int maxSide = context.info().maxImageSide();
  for (auto* c : canvases)
    if (c->size().x > maxSide || c->size().y > maxSide) {
      log << "canvas '" << c->id() << "' is " << c->size().x << "x" << c->size().y << " pixels; this OpenGL ("
          << context.description() << ") renders at most " << maxSide << " pixels per side\n";
      result.code = kUsage;
      return result;
    }
  gl::VolumeTextures textures;
  try {
    textures.setBudget(gl::VolumeTextures::configuredBudget());
  } catch (const std::invalid_argument& e) {
    log << e.what() << "\n";
    result.code = kUsage;
    return result;
  }
  EvaluationContext ctx;
  ctx.gl = &context;
  ctx.volumeTextures = &textures;
  if (job.showProgress) {
    ctx.progress = [](float fraction, std::string_view what) {
      std::cerr << "\r\033[K  " << static_cast<int>(fraction * 100.0f + 0.5f) << "% " << what << std::flush;
    };
  }
  // Processors that write files may write only inside the output folder
  // (output_policy.h): a workspace does not choose where files go.
  // The folder exists before the evaluation: writers (MeshWriter) write there too.
  std::error_code ec;
  std::filesystem::create_directories(job.outDir, ec);
  if (ec) {
    log << "cannot create output folder '" << job.outDir.string() << "': " << ec.message() << "\n";
    result.code = kFailed;
    return result;
  }
  OutputPolicy outputs;
  outputs.allowFolder(job.outDir);
  ctx.outputs = &outputs;
  InputPolicy inputs;
  for (const auto& folder : job.inputsWithin) inputs.allowFolder(folder);
  ctx.inputs = &inputs;
  Evaluator evaluator(net);
  evaluator.evaluate(ctx);
  if (job.showProgress) std::cerr << "\r\033[K" << std::flush;

  // A sink that is not a canvas (a writer) failing fails the render too.
  for (const auto& p : net.processors())
    if (p->isSink() && !dynamic_cast<Canvas*>(p.get()) && p->status().isError()) {
      log << p->id() << " (" << p->info().type << "): " << p->status().toString() << "\n";
      result.code = kFailed;
    }
  for (auto* canvas : canvases) {
    auto image = canvas->image();
    if (!image) {
      explainFailure(evaluator, *canvas, log);
      result.code = kFailed;
      continue;
    }
    if (!job.writeOutputs) continue;
    const auto path = job.outDir / (canvas->id() + ".png");
    writePng(*image, path);  // atomic (atomic_file.h)
    result.outputs.push_back(path);
  }
  // Free GL objects while the context is current, before it goes.
  loaded.network.reset();
  textures.clear();
  return result;
}

}  // namespace voxflow::cli
