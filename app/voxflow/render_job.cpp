#include "render_job.h"

#include <iostream>

#include "base/canvas/canvas.h"
#include "cli.h"
#include "voxflow/animation/property_target.h"
#include "voxflow/gl/context.h"
#include "voxflow/graph/evaluator.h"

namespace voxflow::cli {
namespace {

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

void applySet(Network& net, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw UsageError("--set expects PROC.PROP=VALUE, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto target = findPropertyTarget(net, path);
  if (!target.property) throw UsageError("--set " + assignment + ": " + target.error);
  if (auto err = target.property->setFromString(value)) throw UsageError("--set " + assignment + ": " + *err);
}

RenderSession::RenderSession(const ProcessorRegistry& registry, gl::Context& context, std::ostream& log)
    : registry_(registry), context_(context), log_(log) {}

RenderSession::~RenderSession() {
  // Free GL objects while the context is current, before it goes.
  evaluator_.reset();
  loaded_.network.reset();
  textures_.clear();
}

int RenderSession::open(const RenderJob& job) {
  loaded_ = loadWorkspace(job.workspace, registry_);
  if (!loaded_.ok()) {
    log_ << job.workspace.string() << " does not load:\n";
    printProblems(log_, loaded_.problems);
    return kFailed;
  }
  Network& net = *loaded_.network;
  for (const auto& s : job.sets) applySet(net, s);
  if (job.rewire)
    if (auto why = job.rewire(net)) {
      log_ << *why << "\n";
      return kUsage;
    }
  for (auto& p : net.processors())
    if (auto* c = dynamic_cast<Canvas*>(p.get())) canvases_.push_back(c);
  if (canvases_.empty()) {
    log_ << job.workspace.string() << " has no Canvas processor, so there is nothing to render\n";
    return kFailed;
  }
  if (job.size)
    for (auto* c : canvases_) c->setSize(*job.size);

  // One size limit, the GL's: a canvas (from the workspace or --size) the GL
  // cannot render is a usage error, never a silently smaller PNG.
  const int maxSide = context_.info().maxImageSide();
  for (auto* c : canvases_)
    if (c->size().x > maxSide || c->size().y > maxSide) {
      log_ << "canvas '" << c->id() << "' is " << c->size().x << "x" << c->size().y << " pixels; this OpenGL ("
           << context_.description() << ") renders at most " << maxSide << " pixels per side\n";
      return kUsage;
    }
  try {
    textures_.setBudget(gl::VolumeTextures::configuredBudget());
  } catch (const std::invalid_argument& e) {
    log_ << e.what() << "\n";
    return kUsage;
  }
  ctx_.gl = &context_;
  ctx_.volumeTextures = &textures_;
  showProgress_ = job.showProgress;
  if (showProgress_) {
    ctx_.progress = [](float fraction, std::string_view what) {
      std::cerr << "\r\033[K  " << static_cast<int>(fraction * 100.0f + 0.5f) << "% " << what << std::flush;
    };
  }
  // Processors that write files may write only inside the output folder
  // (output_policy.h): a workspace does not choose where files go.
  // The folder exists before the evaluation: writers (MeshWriter) write there too.
  std::error_code ec;
  std::filesystem::create_directories(job.outDir, ec);
  if (ec) {
    log_ << "cannot create output folder '" << job.outDir.string() << "': " << ec.message() << "\n";
    return kFailed;
  }
  outputs_.allowFolder(job.outDir);
  ctx_.outputs = &outputs_;
  for (const auto& folder : job.inputsWithin) inputs_.allowFolder(folder);
  ctx_.inputs = &inputs_;
  evaluator_ = std::make_unique<Evaluator>(net);
  return kOk;
}

int RenderSession::evaluate() {
  evaluator_->evaluate(ctx_);
  if (showProgress_) std::cerr << "\r\033[K" << std::flush;
  int result = kOk;
  // A sink that is not a canvas (a writer) failing fails the render too.
  for (const auto& p : loaded_.network->processors())
    if (p->isSink() && !dynamic_cast<Canvas*>(p.get()) && p->status().isError()) {
      log_ << p->id() << " (" << p->info().type << "): " << p->status().toString() << "\n";
      result = kFailed;
    }
  for (auto* canvas : canvases_)
    if (!canvas->image()) {
      explainFailure(*evaluator_, *canvas, log_);
      result = kFailed;
    }
  return result;
}

RenderResult renderJob(const RenderJob& job, const ProcessorRegistry& registry, gl::Context& context,
                       std::ostream& log) {
  RenderResult result;
  RenderSession session(registry, context, log);
  if ((result.code = session.open(job)) != kOk) return result;
  if (job.frame) {
    if (!session.animation()) {
      log << job.workspace.string() << " has no \"animation\" section, so there is no frame " << *job.frame << "\n";
      result.code = kUsage;
      return result;
    }
    animation::applyAnimationFrame(*session.animation(), session.network(), *job.frame);
  }
  result.code = session.evaluate();
  if (!job.writeOutputs) return result;
  for (auto* canvas : session.canvases())
    if (auto image = canvas->image()) {
      const auto path = job.outDir / (canvas->id() + ".png");
      writePng(*image, path);  // atomic (atomic_file.h)
      result.outputs.push_back(path);
    }
  return result;
}

}  // namespace voxflow::cli
