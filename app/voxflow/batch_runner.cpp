#include "batch_runner.h"

#include <atomic>
#include <charconv>
#include <chrono>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "batch_summary.h"
#include "cli.h"
#include "render_job.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/egl_context.h"

namespace voxflow::cli {
namespace {

// What the workers share: the next job to take and this run's records.
struct Shared {
  Shared(const BatchManifest& m, const BatchRun& r, const ProcessorRegistry& reg, std::ostream& out)
      : manifest(m), run(r), registry(reg), report(out) {}
  const BatchManifest& manifest;
  const BatchRun& run;
  const ProcessorRegistry& registry;
  std::ostream& report;
  std::atomic<std::size_t> next{0};
  std::mutex mutex;  // records, counts, report, summary
  std::map<std::string, JobRecord> records;
  BatchCounts counts;
};

std::string trimmed(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  return text;
}

JobRecord renderOne(const BatchJob& job, const std::string& fingerprint, Shared& shared,
                    std::unique_ptr<gl::Context>& context) {
  JobRecord record;
  record.name = job.name;
  record.inputs = fingerprint;
  const auto start = std::chrono::steady_clock::now();
  std::ostringstream log;
  try {
    // Made on the worker's first job that renders, kept for its next ones.
    if (!context) context = gl::createHeadlessContext();
    RenderJob render;
    render.workspace = job.workspace;
    render.sets = job.sets;
    render.size = job.size;
    render.outDir = shared.run.outDir / job.name;
    const RenderResult result = renderJob(render, shared.registry, *context, log);
    for (const auto& p : result.outputs)
      record.outputs.push_back(std::filesystem::relative(p, shared.run.outDir).generic_string());
    record.status = result.code == kOk ? "done" : "failed";
  } catch (const std::exception& e) {
    log << e.what() << "\n";
    record.status = "failed";
  } catch (...) {
    log << "an unknown exception (not a std::exception) was thrown\n";
    record.status = "failed";
  }
  record.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (record.status == "failed") record.message = trimmed(log.str());
  if (record.status == "failed" && record.message.empty()) record.message = "the render failed";
  return record;
}

void worker(Shared& shared) {
  // Declared first: destroyed after everything rendered with it.
  std::unique_ptr<gl::Context> context;
  for (;;) {
    const std::size_t k = shared.next.fetch_add(1);
    if (k >= shared.run.selected.size()) break;
    const BatchJob& job = shared.manifest.jobs[shared.run.selected[k]];
    const std::string fingerprint = jobFingerprint(job);
    JobRecord record;
    if (alreadyRendered(shared.run.outDir, job, fingerprint)) {
      record = *readJobRecord(shared.run.outDir, job.name);
      record.status = "skipped";
      record.seconds = 0;
    } else {
      record = renderOne(job, fingerprint, shared, context);
    }
    std::lock_guard lock(shared.mutex);
    try {
      if (record.status != "skipped") writeJobRecord(shared.run.outDir, record);
      shared.records[job.name] = record;
      writeSummary(shared.run.outDir, shared.manifest, shared.records);
    } catch (const std::exception& e) {
      // The pictures may be fine, but a run whose records cannot be kept failed.
      record.status = "failed";
      record.message = std::string("cannot write the job's record or the summary: ") + e.what();
      shared.records[job.name] = record;
    }
    if (record.status == "done") {
      ++shared.counts.done;
      shared.report << "done " << job.name << " " << record.seconds << " s\n";
    } else if (record.status == "skipped") {
      ++shared.counts.skipped;
      shared.report << "skipped " << job.name << " (rendered before from the same inputs)\n";
    } else {
      ++shared.counts.failed;
      shared.report << "failed " << job.name << ": " << record.message << "\n";
    }
    shared.report.flush();
  }
}

std::optional<std::size_t> parseCount(std::string_view text) {
  std::size_t v = 0;
  auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

}  // namespace

std::vector<std::size_t> selectJobs(const std::string& index, std::size_t count) {
  const auto colon = index.find(':');
  const auto first = parseCount(std::string_view(index).substr(0, colon));
  if (!first) throw UsageError("--index expects I or I:STRIDE (non-negative integers), got '" + index + "'");
  if (colon == std::string::npos) {
    if (*first >= count)
      throw UsageError("--index " + index + ": the manifest has " + std::to_string(count) + " jobs (0 to " +
                       std::to_string(count - 1) + ")");
    return {*first};
  }
  const auto stride = parseCount(std::string_view(index).substr(colon + 1));
  if (!stride || *stride == 0)
    throw UsageError("--index " + index + ": STRIDE must be a positive integer");
  std::vector<std::size_t> jobs;
  // A task past the end runs nothing: an array may have more tasks than jobs.
  for (std::size_t i = *first; i < count; i += *stride) jobs.push_back(i);
  return jobs;
}

int threadsPerWorker(int workers, unsigned cores) {
  return std::max(1, static_cast<int>(std::max(1u, cores)) / std::max(1, workers));
}

BatchCounts runBatch(const BatchManifest& manifest, const BatchRun& run, const ProcessorRegistry& registry,
                     std::ostream& report) {
  Shared shared{manifest, run, registry, report};
  std::filesystem::create_directories(run.outDir);
  // The summary lists every job from the start (pending, or what earlier runs left).
  writeSummary(run.outDir, manifest, shared.records);
  const int n = std::max(1, std::min<int>(run.workers, static_cast<int>(run.selected.size())));
  if (n == 1) {
    worker(shared);
  } else {
    std::vector<std::jthread> threads;
    for (int i = 0; i < n; ++i) threads.emplace_back([&shared] { worker(shared); });
  }
  return shared.counts;
}

}  // namespace voxflow::cli
