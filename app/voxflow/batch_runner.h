#pragma once
// Runs the jobs of a batch manifest: N at once in one process, each worker
// thread with its own headless GL context, one record and one summary
// rewrite as each job ends. A job that fails (a workspace that does not
// load, a bad override, a render error, an exception) is recorded and the
// others go on.
#include <cstddef>
#include <filesystem>
#include <ostream>
#include <vector>

#include "batch_manifest.h"

namespace voxflow {
class ProcessorRegistry;
}

namespace voxflow::cli {

struct BatchRun {
  std::filesystem::path outDir;
  int workers = 1;                    // --jobs
  std::vector<std::size_t> selected;  // indices into the manifest's jobs, in order
};

struct BatchCounts {
  int done = 0, failed = 0, skipped = 0;
};

// Prints one line per job as it ends ("done NAME 1.2 s", "failed NAME: why").
BatchCounts runBatch(const BatchManifest& manifest, const BatchRun& run, const ProcessorRegistry& registry,
                     std::ostream& report);

// Which jobs `--index I` or `--index I:STRIDE` names among `count`: job I,
// or jobs I, I+STRIDE, I+2 STRIDE... (a Slurm array of STRIDE tasks then runs
// every job once). Throws UsageError for text that is not such an index and
// for a single index past the end.
std::vector<std::size_t> selectJobs(const std::string& index, std::size_t count);

// How many llvmpipe threads each of `workers` contexts gets on `cores` cores.
int threadsPerWorker(int workers, unsigned cores);

}  // namespace voxflow::cli
