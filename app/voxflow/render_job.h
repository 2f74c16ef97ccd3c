#pragma once
// One headless render of a workspace into a folder: what `voxflow render`
// does, what each job of `voxflow batch` does, and (through RenderSession,
// which keeps the network between frames) what every frame of `voxflow
// animate` does, in one place: the same loading, --set, size, GL size
// limit, texture budget, file policies and evaluator, so a frame of an
// animation is exactly the picture `voxflow render --frame N` gives.
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "voxflow/animation/animation.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/evaluation_context.h"
#include "voxflow/workspace/input_policy.h"
#include "voxflow/workspace/output_policy.h"
#include "voxflow/workspace/workspace.h"

namespace voxflow {
class Canvas;
class Evaluator;
class Network;
class ProcessorRegistry;
namespace gl {
class Context;
}
}  // namespace voxflow

namespace voxflow::cli {

struct RenderJob {
  std::filesystem::path workspace;
  std::vector<std::string> sets;   // PROC.PROP=VALUE, applied in order
  std::optional<glm::ivec2> size;  // every canvas at this size instead of its own
  std::filesystem::path outDir;    // created if needed; DIR/<canvas id>.png
  // Folders the workspace may read from (input_policy.h); empty: anywhere.
  std::vector<std::filesystem::path> inputsWithin;
  std::optional<int> frame;        // a frame of the workspace's animation (render --frame N)
  bool showProgress = false;       // redraw a percentage on stderr
  bool writeOutputs = true;        // false: evaluate only (the other ranks of --distributed)
  // Changes the network after the sets, before the evaluation (--distributed);
  // a message refuses the job (exit 2).
  std::function<std::optional<std::string>(Network&)> rewire;
};

struct RenderResult {
  int code = 0;                                // kOk, kFailed, kUsage (cli.h)
  std::vector<std::filesystem::path> outputs;  // the PNGs written, in canvas order
};

// Sets PROC.PROP=VALUE the way --set does (through composites' exposed
// properties and links); throws UsageError naming what is wrong.
void applySet(Network& net, const std::string& assignment);

// A workspace loaded for rendering, evaluated once (render, batch) or once
// per frame (animate). `context` is current on the calling thread and
// outlives the session.
class RenderSession {
 public:
  RenderSession(const ProcessorRegistry& registry, gl::Context& context, std::ostream& log);
  ~RenderSession();
  RenderSession(const RenderSession&) = delete;
  RenderSession& operator=(const RenderSession&) = delete;

  // Loads the job's workspace, applies its sets, rewiring and size, checks
  // the size against the GL, makes the output folder and the policies.
  // Prints what is wrong to the log and returns the exit code (kOk when
  // ready). A bad --set throws UsageError; the caller decides what that means.
  int open(const RenderJob& job);
  // Evaluates (after animation::applyAnimationFrame for a frame). kOk when
  // every canvas has an image and no writer failed; the log says why not.
  int evaluate();

  Network& network() { return *loaded_.network; }
  const std::optional<animation::Animation>& animation() const { return loaded_.animation; }
  const std::vector<Canvas*>& canvases() const { return canvases_; }

 private:
  const ProcessorRegistry& registry_;
  gl::Context& context_;
  std::ostream& log_;
  LoadedWorkspace loaded_;
  std::vector<Canvas*> canvases_;
  gl::VolumeTextures textures_;
  OutputPolicy outputs_;
  InputPolicy inputs_;
  EvaluationContext ctx_;
  std::unique_ptr<Evaluator> evaluator_;
  bool showProgress_ = false;
};

// open, the animation frame if asked, evaluate, and one PNG per canvas
// written atomically when the job writes outputs.
RenderResult renderJob(const RenderJob& job, const ProcessorRegistry& registry, gl::Context& context,
                       std::ostream& log);

}  // namespace voxflow::cli
