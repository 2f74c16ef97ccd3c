#pragma once
// The manifest of `voxflow batch`: which workspace each job renders, with
// which property overrides and at which size. Two forms, the same content:
//
//   JSON  {"format": "voxflow-batch", "version": 1,
//          "jobs": [{"name": "p001", "workspace": "ws.json",
//                    "set": {"raycaster.mode": "mip"}, "size": [256, 256]}]}
//   CSV   a header row "name,workspace[,size][,PROC.PROP]..." and one row a
//         job; a PROC.PROP column is an override (an empty cell sets
//         nothing), size is WxH or empty.
//
// A relative workspace path is relative to the manifest's folder, so a
// manifest and its workspaces move together.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow::cli {

struct BatchJob {
  std::string name;  // the job's folder under --out: letters, digits, '.', '_', '-'
  std::filesystem::path workspace;
  std::vector<std::string> sets;  // PROC.PROP=VALUE, as --set takes them
  std::optional<glm::ivec2> size;
};

struct BatchManifest {
  std::filesystem::path file;
  std::vector<BatchJob> jobs;
};

// Reads a manifest: CSV when the file name ends in .csv, JSON otherwise.
// Throws UsageError naming the file and where in it (line, or jobs[i].field)
// what is wrong.
BatchManifest readBatchManifest(const std::filesystem::path& file);

// Parses manifest text; `file` names it in messages and anchors relative paths.
BatchManifest parseJsonManifest(const std::string& text, const std::filesystem::path& file);
BatchManifest parseCsvManifest(const std::string& text, const std::filesystem::path& file);

}  // namespace voxflow::cli
