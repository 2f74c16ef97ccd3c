#include "voxflow/workspace/input_policy.h"

#include "voxflow/graph/evaluation_context.h"
#include "voxflow/io/path_containment.h"

namespace voxflow {

void InputPolicy::allowFolder(const std::filesystem::path& folder) { folders_.push_back(io::resolvedPath(folder)); }

void InputPolicy::check(const std::filesystem::path& file) const {
  if (!confined()) return;
  const auto path = io::resolvedPath(file);
  for (const auto& folder : folders_)
    if (io::isInsideFolder(path, folder)) return;
  throw InputRefused("refusing to read '" + file.string() + "'" +
                     (path != file ? " (" + path.string() + ")" : std::string()) + ": inputs may be read only " +
                     describe() + " (add its folder with --inputs-within)");
}

std::string InputPolicy::describe() const {
  if (folders_.empty()) return "anywhere";
  std::string s;
  for (const auto& f : folders_) s += (s.empty() ? "inside " : ", inside ") + f.string();
  return s;
}

void checkInputPath(const EvaluationContext& ctx, const std::filesystem::path& file) {
  if (ctx.inputs) ctx.inputs->check(file);
}

}  // namespace voxflow
