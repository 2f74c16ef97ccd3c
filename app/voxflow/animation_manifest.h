#pragma once
// DIR/animation.json: what an export was asked (the workspace's and the
// animation's hash, the options that change pictures) and which frames are
// done. Written atomically after every frame, so after a kill it names only
// frames whose PNGs are complete; `--resume` renders the others, and refuses
// a folder exported from a different workspace, animation or options.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <map>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace voxflow::cli {

// FNV-1a, 64 bits, as 16 hex digits: stable across runs and machines.
std::string contentHash(std::string_view bytes);

struct AnimationManifest {
  std::string workspaceHash;  // the workspace file's bytes
  std::string animationHash;  // the animation section as loaded (after migration)
  nlohmann::json request;     // size, fps, frames, --set, format: what changes the output
  std::set<int> done;
  // Seconds each frame took to evaluate and write (frames rendered by this
  // run or a run it resumed): what bench/animate_export.sh adds up.
  std::map<int, double> renderSeconds;

  static std::filesystem::path pathIn(const std::filesystem::path& dir) { return dir / "animation.json"; }
  // nullopt when the folder has no manifest; throws std::runtime_error for a malformed one.
  static std::optional<AnimationManifest> read(const std::filesystem::path& dir);
  void write(const std::filesystem::path& dir) const;
  // Why `other` (what is asked now) is not the export this manifest records; "" when it is.
  std::string differenceFrom(const AnimationManifest& other) const;
};

}  // namespace voxflow::cli
