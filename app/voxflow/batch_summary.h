#pragma once
// What `voxflow batch` knows about each job, on disk:
//
//   DIR/<name>/job.json   the job's own record, written when it ends: the
//                         status, the fingerprint of its inputs, seconds,
//                         outputs. A later run skips a job whose record says
//                         done for the same fingerprint with every output there.
//   DIR/summary.json      every job of the manifest, rewritten as jobs end:
//                         this run's records, else those other processes left
//                         (Slurm array tasks, GNU parallel), else "pending".
//
// Both are written atomically; the summary is rewritten under an advisory
// lock (DIR/.summary.lock) so that array tasks finishing at once do not drop
// each other's jobs.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "batch_manifest.h"

namespace voxflow::cli {

struct JobRecord {
  std::string name;
  std::string status;   // "done", "failed", "skipped", "pending"
  std::string message;  // why it failed
  std::string inputs;   // jobFingerprint()
  double seconds = 0;
  std::vector<std::string> outputs;  // relative to DIR
};

// A hash of what decides a job's pictures: the workspace file's bytes, the
// overrides in order and the size. Data files the workspace names are not
// part of it (a volume rewritten in place under the same name is not seen).
std::string jobFingerprint(const BatchJob& job);

std::optional<JobRecord> readJobRecord(const std::filesystem::path& outDir, const std::string& name);
void writeJobRecord(const std::filesystem::path& outDir, const JobRecord& record);

// Whether `job` needs no rendering: its record is done with these inputs and
// every output exists.
bool alreadyRendered(const std::filesystem::path& outDir, const BatchJob& job, const std::string& fingerprint);

// Rewrites DIR/summary.json for every job of the manifest (see above).
void writeSummary(const std::filesystem::path& outDir, const BatchManifest& manifest,
                  const std::map<std::string, JobRecord>& thisRun);

}  // namespace voxflow::cli
