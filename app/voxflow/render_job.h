#pragma once
// One headless render of a workspace into a folder: what `voxflow render`
// does, and what each job of `voxflow batch` does, in one place.
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {
class Network;
class ProcessorRegistry;
namespace gl {
class Context;
}
}  // namespace voxflow

namespace voxflow::cli {

struct RenderJob {
  std::filesystem::path workspace;
  std::vector<std::string> sets;  // PROC.PROP=VALUE, applied in order
  std::optional<glm::ivec2> size;  // every canvas at this size instead of its own
  std::filesystem::path outDir;    // created if needed; DIR/<canvas id>.png
  // Folders the workspace may read from (input_policy.h); empty: anywhere.
  std::vector<std::filesystem::path> inputsWithin;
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

// Loads, applies the sets, evaluates with `context` (current on the calling
// thread) and writes one PNG per canvas atomically. What went wrong goes to
// `log`, one line each. A bad --set throws UsageError; the caller decides
// what that means (exit 2 for render, a failed job for batch).
RenderResult renderJob(const RenderJob& job, const ProcessorRegistry& registry, gl::Context& context,
                       std::ostream& log);

}  // namespace voxflow::cli
