#include "batch_summary.h"

#include <cstdint>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "voxflow/io/atomic_file.h"
#include "voxflow/io/json_parse.h"

namespace voxflow::cli {
namespace {

constexpr const char* kRecordFile = "job.json";

// FNV-1a, 64 bits: no cryptography needed, only "did the inputs change".
struct Fnv {
  std::uint64_t h = 1469598103934665603ull;
  void add(std::string_view bytes) {
    for (unsigned char c : bytes) {
      h ^= c;
      h *= 1099511628211ull;
    }
    // A separator, so ("ab","c") and ("a","bc") differ.
    h ^= 0xff;
    h *= 1099511628211ull;
  }
};

nlohmann::json toJson(const JobRecord& r) {
  nlohmann::json j{{"name", r.name}, {"status", r.status}};
  if (!r.message.empty()) j["message"] = r.message;
  if (!r.inputs.empty()) j["inputs"] = r.inputs;
  j["seconds"] = r.seconds;
  j["outputs"] = r.outputs;
  return j;
}

// The advisory lock on the summary, released when the descriptor closes.
class SummaryLock {
 public:
  explicit SummaryLock(const std::filesystem::path& outDir) {
    fd_ = ::open((outDir / ".summary.lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    // Without a lock (a file system that has none) the summary is still
    // written atomically; only a concurrent writer's job may be missing.
    if (fd_ >= 0) ::flock(fd_, LOCK_EX);
  }
  ~SummaryLock() {
    if (fd_ >= 0) ::close(fd_);
  }
  SummaryLock(const SummaryLock&) = delete;
  SummaryLock& operator=(const SummaryLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace

std::string jobFingerprint(const BatchJob& job) {
  Fnv f;
  f.add("voxflow-batch-inputs-1");
  std::ifstream in(job.workspace, std::ios::binary);
  std::ostringstream bytes;
  if (in.is_open()) bytes << in.rdbuf();
  f.add(in.is_open() ? bytes.str() : std::string("(unreadable)"));
  for (const auto& s : job.sets) f.add(s);
  f.add(job.size ? std::to_string(job.size->x) + "x" + std::to_string(job.size->y) : std::string("own size"));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(f.h));
  return hex;
}

std::optional<JobRecord> readJobRecord(const std::filesystem::path& outDir, const std::string& name) {
  std::ifstream in(outDir / name / kRecordFile, std::ios::binary);
  if (!in.is_open()) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  // A record that is not what we write (edited by hand, another program's)
  // counts as no record: the job is rendered again.
  const auto j = parseJsonOrDiscarded(text.str());
  if (!j.is_object() || !j.contains("status") || !j["status"].is_string()) return std::nullopt;
  JobRecord r;
  r.name = name;
  r.status = j["status"].get<std::string>();
  if (j.contains("message") && j["message"].is_string()) r.message = j["message"].get<std::string>();
  if (j.contains("inputs") && j["inputs"].is_string()) r.inputs = j["inputs"].get<std::string>();
  if (j.contains("seconds") && j["seconds"].is_number()) r.seconds = j["seconds"].get<double>();
  if (j.contains("outputs") && j["outputs"].is_array())
    for (const auto& o : j["outputs"])
      if (o.is_string()) r.outputs.push_back(o.get<std::string>());
  return r;
}

void writeJobRecord(const std::filesystem::path& outDir, const JobRecord& record) {
  std::filesystem::create_directories(outDir / record.name);
  writeFileAtomically(outDir / record.name / kRecordFile, toJson(record).dump(2) + "\n");
}

bool alreadyRendered(const std::filesystem::path& outDir, const BatchJob& job, const std::string& fingerprint) {
  const auto r = readJobRecord(outDir, job.name);
  if (!r || r->status != "done" || r->inputs != fingerprint || r->outputs.empty()) return false;
  std::error_code ec;
  for (const auto& o : r->outputs)
    if (!std::filesystem::is_regular_file(outDir / o, ec)) return false;
  return true;
}

void writeSummary(const std::filesystem::path& outDir, const BatchManifest& manifest,
                  const std::map<std::string, JobRecord>& thisRun) {
  SummaryLock lock(outDir);
  nlohmann::json jobs = nlohmann::json::array();
  std::map<std::string, int> counts{{"done", 0}, {"failed", 0}, {"skipped", 0}, {"pending", 0}};
  for (const auto& job : manifest.jobs) {
    JobRecord r;
    if (auto it = thisRun.find(job.name); it != thisRun.end()) {
      r = it->second;
    } else if (auto onDisk = readJobRecord(outDir, job.name)) {
      r = *onDisk;
    } else {
      r.name = job.name;
      r.status = "pending";
    }
    ++counts[r.status];
    jobs.push_back(toJson(r));
  }
  nlohmann::json summary{{"format", "voxflow-batch-summary"},
                         {"version", 1},
                         {"manifest", manifest.file.string()},
                         {"counts", counts},
                         {"jobs", std::move(jobs)}};
  writeFileAtomically(outDir / "summary.json", summary.dump(2) + "\n");
}

}  // namespace voxflow::cli
