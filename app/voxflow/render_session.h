#pragma once
// One headless evaluation of a workspace, the way `voxflow render` does it,
// shared by `voxflow animate` so that every frame of an animation is the
// picture `voxflow render --frame N` gives: the same loading, `--set`, size,
// GL context, texture budget, output policy and evaluator.
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "base/canvas/canvas.h"
#include "cli.h"
#include "common/app_setup.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/evaluation_context.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow::cli {

// Sets PROC.PROP=VALUE the way --set does (UsageError naming what is wrong).
void applySet(Network& net, const std::string& assignment);

class RenderSession {
 public:
  explicit RenderSession(std::string command) : command_(std::move(command)) {}
  ~RenderSession();
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  // Loads `file` with the options' plugins, Python files, --set and --size,
  // makes the GL context and the output folder. Prints what is wrong and
  // returns the exit code (kOk when ready). Throws UsageError for bad --set.
  int open(const std::filesystem::path& file, const Options& options, const std::filesystem::path& outDir,
           bool showProgress);

  // Evaluates the network (after animation::applyAnimationFrame for a frame).
  // Returns kOk when every canvas has an image and no writer failed; prints why not.
  int evaluate();

  Network& network() { return *loaded_.network; }
  const std::optional<animation::Animation>& animation() const { return loaded_.animation; }
  const std::vector<Canvas*>& canvases() const { return canvases_; }

 private:
  std::string command_;
  // Declared first so it is destroyed last: GL objects die with it current.
  std::unique_ptr<gl::Context> context_;
  AppSetup setup_;
  LoadedWorkspace loaded_;
  std::vector<Canvas*> canvases_;
  gl::VolumeTextures textures_;
  OutputPolicy outputs_;
  EvaluationContext ctx_;
  std::unique_ptr<Evaluator> evaluator_;
  bool terminal_ = false;
};

}  // namespace voxflow::cli
