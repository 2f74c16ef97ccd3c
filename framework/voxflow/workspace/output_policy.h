#pragma once
// Where processors may write files. A workspace can come from anyone (a
// colleague, a download, a bug report), and what it names as an output file
// must not land anywhere but where the user asked: the application fills an
// OutputPolicy from what the user said (the CLI's --out folder, a file chosen
// in the editor's dialog) and hands it to processors through
// EvaluationContext::outputs. A processor that writes a file (an exporter, a
// mesh writer) calls checkedOutputPath() with the path its property names and
// writes to what it returns; when that throws it writes nothing, and the
// message becomes its error status.
//
// Paths are compared after resolving '..' and symbolic links as far as they
// exist, so "out/../../.bashrc" or a link inside the output folder that
// points elsewhere is refused too.
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace voxflow {

struct EvaluationContext;

// A write outside what the user allowed; the message names the path and
// where writing is allowed.
class OutputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class OutputPolicy {
 public:
  // Everything inside `folder` (at any depth) may be written. The first
  // folder allowed is where relative output paths go.
  void allowFolder(const std::filesystem::path& folder);
  // Exactly this file may be written (a path the user chose in a dialog).
  void allowFile(const std::filesystem::path& file);

  // The path `requested` is written to: absolute and resolved, a relative
  // one taken inside the first allowed folder. Throws OutputRefused when it
  // lies outside every allowed folder and is no allowed file.
  std::filesystem::path resolve(const std::filesystem::path& requested) const;

  // "inside /home/me/renders" or "nowhere (no output folder was given)".
  std::string describe() const;

 private:
  std::vector<std::filesystem::path> folders_;
  std::vector<std::filesystem::path> files_;
};

// ctx.outputs->resolve(requested); with no policy in the context (a test, a
// caller that never thought about writing) every write is refused.
std::filesystem::path checkedOutputPath(const EvaluationContext& ctx, const std::filesystem::path& requested);

}  // namespace voxflow
