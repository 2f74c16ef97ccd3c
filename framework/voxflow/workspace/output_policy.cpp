#include "voxflow/workspace/output_policy.h"

#include <algorithm>

#include "voxflow/graph/evaluation_context.h"
#include "voxflow/io/path_containment.h"

namespace voxflow {
using io::isInsideFolder;
using io::resolvedPath;

void OutputPolicy::allowFolder(const std::filesystem::path& folder) { folders_.push_back(resolvedPath(folder)); }

void OutputPolicy::allowFile(const std::filesystem::path& file) { files_.push_back(resolvedPath(file)); }

std::filesystem::path OutputPolicy::resolve(const std::filesystem::path& requested) const {
  if (requested.empty()) throw OutputRefused("no output file given");
  const auto wanted = requested.is_relative() && !folders_.empty() ? folders_.front() / requested : requested;
  const auto path = resolvedPath(wanted);
  if (std::find(files_.begin(), files_.end(), path) != files_.end()) return path;
  for (const auto& folder : folders_)
    if (isInsideFolder(path, folder)) return path;
  throw OutputRefused("refusing to write '" + path.string() + "': outputs may go " + describe() +
                      " (a workspace cannot choose where files are written; give the folder with --out, or choose "
                      "the file in a dialog)");
}

std::string OutputPolicy::describe() const {
  if (folders_.empty() && files_.empty()) return "nowhere (no output folder was given)";
  std::string s;
  for (const auto& f : folders_) s += (s.empty() ? "inside " : ", inside ") + f.string();
  for (const auto& f : files_) s += (s.empty() ? "to " : ", to ") + f.string();
  return s;
}

std::filesystem::path checkedOutputPath(const EvaluationContext& ctx, const std::filesystem::path& requested) {
  if (!ctx.outputs)
    throw OutputRefused("refusing to write '" + requested.string() +
                        "': this application allows no output files here");
  return ctx.outputs->resolve(requested);
}

}  // namespace voxflow
