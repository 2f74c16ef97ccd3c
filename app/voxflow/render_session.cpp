#include "render_session.h"

#include <iostream>

#include <unistd.h>

#include "voxflow/animation/property_target.h"
#include "voxflow/gl/errors.h"

namespace voxflow::cli {
namespace {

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

void applySet(Network& net, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos) throw UsageError("--set expects PROC.PROP=VALUE, got '" + assignment + "'");
  const std::string path = assignment.substr(0, eq), value = assignment.substr(eq + 1);
  auto target = findPropertyTarget(net, path);
  if (!target.property) throw UsageError("--set " + assignment + ": " + target.error);
  if (auto err = target.property->setFromString(value)) throw UsageError("--set " + assignment + ": " + *err);
}

RenderSession::~RenderSession() {
  // Free GL objects while the context is current, before it goes.
  evaluator_.reset();
  loaded_.network.reset();
  textures_.clear();
}

int RenderSession::open(const std::filesystem::path& file, const Options& options, const std::filesystem::path& outDir,
                        bool showProgress) {
  setUpApplication(setup_, options.plugins);
  loadPythonFiles(setup_, options.python);
  for (const auto& w : setup_.warnings) std::cerr << "warning: " << w << "\n";

  loaded_ = loadWorkspace(file, setup_.registry);
  if (!loaded_.ok()) {
    std::cerr << file.string() << " does not load:\n";
    printProblems(std::cerr, loaded_.problems);
    return kFailed;
  }
  Network& net = *loaded_.network;
  for (const auto& s : options.sets) applySet(net, s);
  for (auto& p : net.processors())
    if (auto* c = dynamic_cast<Canvas*>(p.get())) canvases_.push_back(c);
  if (canvases_.empty()) {
    std::cerr << file.string() << " has no Canvas processor, so there is nothing to render\n";
    return kFailed;
  }
  if (options.size)
    for (auto* c : canvases_) c->setSize(*options.size);

  try {
    context_ = gl::createHeadlessContext();
  } catch (const gl::Unavailable& e) {
    std::cerr << command_ << ": " << e.what() << "\n";
    return kFailed;
  }
  // One size limit, the GL's: a canvas (from the workspace or --size) the GL
  // cannot render is a usage error, never a silently smaller PNG.
  const int maxSide = context_->info().maxImageSide();
  for (auto* c : canvases_)
    if (c->size().x > maxSide || c->size().y > maxSide) {
      std::cerr << command_ << ": canvas '" << c->id() << "' is " << c->size().x << "x" << c->size().y
                << " pixels; this OpenGL (" << context_->description() << ") renders at most " << maxSide
                << " pixels per side\n";
      return kUsage;
    }
  try {
    textures_.setBudget(gl::VolumeTextures::configuredBudget());
  } catch (const std::invalid_argument& e) {
    std::cerr << command_ << ": " << e.what() << "\n";
    return kUsage;
  }
  ctx_.gl = context_.get();
  ctx_.volumeTextures = &textures_;
  // Progress on a terminal only, redrawn in place; nothing in a pipe or a log.
  terminal_ = showProgress && isatty(STDERR_FILENO);
  if (terminal_) {
    ctx_.progress = [](float fraction, std::string_view what) {
      std::cerr << "\r\033[K  " << static_cast<int>(fraction * 100.0f + 0.5f) << "% " << what << std::flush;
    };
  }
  // Processors that write files may write only inside the output folder
  // (output_policy.h): a workspace does not choose where files go.
  // The folder exists before the evaluation: writers (MeshWriter) write there too.
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) {
    std::cerr << command_ << ": cannot create output folder '" << outDir.string() << "': " << ec.message() << "\n";
    return kFailed;
  }
  outputs_.allowFolder(outDir);
  ctx_.outputs = &outputs_;
  evaluator_ = std::make_unique<Evaluator>(net);
  return kOk;
}

int RenderSession::evaluate() {
  Network& net = *loaded_.network;
  evaluator_->evaluate(ctx_);
  if (terminal_) std::cerr << "\r\033[K" << std::flush;
  int result = kOk;
  // A sink that is not a canvas (a writer) failing fails the render too.
  for (const auto& p : net.processors())
    if (p->isSink() && !dynamic_cast<Canvas*>(p.get()) && p->status().isError()) {
      std::cerr << p->id() << " (" << p->info().type << "): " << p->status().toString() << "\n";
      result = kFailed;
    }
  for (auto* canvas : canvases_)
    if (!canvas->image()) {
      explainFailure(*evaluator_, *canvas);
      result = kFailed;
    }
  return result;
}

}  // namespace voxflow::cli
