// voxflow batch: render every job of a manifest, N at once, resumable, one
// job or a stride of them per Slurm array task.
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <numeric>
#include <thread>

#include "batch_manifest.h"
#include "batch_runner.h"
#include "cli.h"
#include "common/app_setup.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow batch MANIFEST --out DIR [--jobs N] [--index I|I:STRIDE] [--plugin F]...

Renders every job of MANIFEST into DIR/<job name>/<canvas id>.png (written
atomically) and keeps DIR/summary.json up to date as jobs end: each job's
status (done, failed with the message, skipped, pending), seconds and outputs.
A job whose outputs exist from the same inputs (workspace file, overrides,
size) is skipped, so running the command again resumes. A failed job does not
stop the others; the exit code is 1 when any job failed.

MANIFEST, JSON:
  {"format": "voxflow-batch", "version": 1, "jobs": [
     {"name": "p001", "workspace": "ws.json", "set": {"source.file": "p001.nii.gz"}, "size": [512, 512]}]}
or CSV (a .csv file), one row a job; columns other than name, workspace and
size are PROC.PROP overrides, an empty cell overrides nothing:
  name,workspace,size,raycaster.mode
  p001,ws.json,512x512,mip
Workspace paths are relative to the manifest's folder.

  --jobs N            render N jobs at once, each with its own OpenGL context;
                      LP_NUM_THREADS (llvmpipe) is shared out among them unless set
  --index I           render only job I (0-based); default $SLURM_ARRAY_TASK_ID
  --index I:STRIDE    render jobs I, I+STRIDE, I+2*STRIDE... (an array of STRIDE tasks)
)";

int parseJobs(const std::string& text) {
  int n = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 1 || n > 256)
    throw UsageError("--jobs expects a number of jobs from 1 to 256, got '" + text + "'");
  return n;
}

}  // namespace

int batchCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--out", "--jobs", "--index"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one MANIFEST file");
  if (!options.out) throw UsageError("needs --out DIR (where the jobs' folders and summary.json go)");
  const int workers = options.value("--jobs") ? parseJobs(*options.value("--jobs")) : 1;
  const BatchManifest manifest = readBatchManifest(options.positional.front());

  BatchRun run;
  run.outDir = *options.out;
  run.workers = workers;
  std::optional<std::string> index = options.value("--index");
  if (!index)
    if (const char* task = std::getenv("SLURM_ARRAY_TASK_ID"); task && *task) index = std::string(task);
  if (index) {
    run.selected = selectJobs(*index, manifest.jobs.size());
  } else {
    run.selected.resize(manifest.jobs.size());
    std::iota(run.selected.begin(), run.selected.end(), std::size_t{0});
  }
  // llvmpipe starts its threads when the first context is made: share the
  // cores out before then, unless the user chose.
  if (workers > 1 && !std::getenv("LP_NUM_THREADS"))
    ::setenv("LP_NUM_THREADS", std::to_string(threadsPerWorker(workers, std::thread::hardware_concurrency())).c_str(),
             1);

  AppSetup setup;
  setUpApplication(setup, options.plugins);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";

  const BatchCounts counts = runBatch(manifest, run, setup.registry, std::cout);
  std::cout << counts.done << " done, " << counts.failed << " failed, " << counts.skipped << " skipped; summary in "
            << (run.outDir / "summary.json").string() << "\n";
  return counts.failed > 0 ? kFailed : kOk;
}

}  // namespace voxflow::cli
