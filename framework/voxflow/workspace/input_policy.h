#pragma once
// Which files a workspace may make processors read.
//
// A workspace's file properties (VolumeSource.file, MeshSource.file) name
// the user's data wherever it lies, so by default any file the user can
// read may be read: the CLI and the editor run workspaces the user chose,
// and refusing /data/scans/... would refuse their purpose. A workspace from
// somewhere else (a download, a batch of other people's cases) can be run
// confined: `voxflow render --inputs-within DIR` (repeatable) allows only
// files inside those folders, compared after resolving '..' and symbolic
// links (io/path_containment.h), so "../../home/me/.ssh/id_rsa" or a link
// that leads out is refused as the reader's error status, before a byte is
// read. Files that a header names are governed by the header's own rule
// (io/referenced_file.h), and a Python processor (--python) is code, trusted
// as such.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace voxflow {

struct EvaluationContext;

// A read outside the allowed folders; the message names the file and them.
class InputRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class InputPolicy {
 public:
  // Confines reading to files inside `folder` (and the other allowed ones).
  void allowFolder(const std::filesystem::path& folder);
  bool confined() const { return !folders_.empty(); }
  // Throws InputRefused when the policy is confined and `file` lies outside
  // every allowed folder.
  void check(const std::filesystem::path& file) const;
  // "anywhere" or "inside /data/cases, inside /tmp/x".
  std::string describe() const;

 private:
  std::vector<std::filesystem::path> folders_;
};

// ctx.inputs->check(file); with no policy in the context, any file may be read.
void checkInputPath(const EvaluationContext& ctx, const std::filesystem::path& file);

}  // namespace voxflow
