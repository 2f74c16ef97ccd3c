#include "voxflow/workspace/output_policy.h"

#include <algorithm>

#include "voxflow/graph/evaluation_context.h"

namespace voxflow {
namespace {

// Absolute, without '.' or '..', symbolic links resolved as far as the path
// exists (weakly_canonical), so that containment is a prefix test.
std::filesystem::path resolved(const std::filesystem::path& p) {
  std::error_code ec;
  auto abs = std::filesystem::absolute(p, ec);
  if (ec) abs = p;
  auto canon = std::filesystem::weakly_canonical(abs, ec);
  return (ec ? abs : canon).lexically_normal();
}

bool isInside(const std::filesystem::path& file, const std::filesystem::path& folder) {
  auto f = file.begin();
  for (auto d = folder.begin(); d != folder.end(); ++d, ++f) {
    if (d->empty()) continue;  // a trailing separator
    if (f == file.end() || *f != *d) return false;
  }
  return f != file.end();  // the folder itself is not a file inside it
}

}  // namespace

void OutputPolicy::allowFolder(const std::filesystem::path& folder) { folders_.push_back(resolved(folder)); }

void OutputPolicy::allowFile(const std::filesystem::path& file) { files_.push_back(resolved(file)); }

std::filesystem::path OutputPolicy::resolve(const std::filesystem::path& requested) const {
  if (requested.empty()) throw OutputRefused("no output file given");
  const auto wanted = requested.is_relative() && !folders_.empty() ? folders_.front() / requested : requested;
  const auto path = resolved(wanted);
  if (std::find(files_.begin(), files_.end(), path) != files_.end()) return path;
  for (const auto& folder : folders_)
    if (isInside(path, folder)) return path;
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
