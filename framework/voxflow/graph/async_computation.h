#pragma once
// Work a processor prepares on the main thread, computes off it, and adopts
// back on the main thread: the one shape of asynchronous work in Voxflow
// (after Voreen's AsyncComputeProcessor), used by VolumeSource (reading)
// and IsoSurfaceExtractor (extracting).
//
// The processor names what the work depends on as a Key: the values of the
// properties it uses and the input data it reads (held weakly, compared by
// identity). Each process() asks get() for the result of that key:
//   - the result it holds for the same key, at once;
//   - else, without a deadline (CLI, tests, exports, Python), the work runs
//     here and its result is adopted (a task under way is waited for);
//   - else, under a deadline (the editor), the work starts on a
//     BackgroundTask and get() returns no result until it is done: the
//     processor says so with continueLater(fraction, what) and returns,
//     its outports keeping what they had (always so in the evaluation
//     that starts it). A later get() with another key
//     supersedes it: the work under way is cancelled and the new one starts.
// The work gets only what the key's preparation copied (settings, shared
// immutable input), never the processor, a property or GL. An exception of
// the work is rethrown by the get() that adopts it (the processor's error).
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "voxflow/graph/background_task.h"
#include "voxflow/graph/evaluation_context.h"

namespace voxflow {

template <class Result>
class AsyncComputation {
 public:
  struct Key {
    std::string settings;                // the values the work depends on
    std::shared_ptr<const void> input;   // the input data it reads (identity), or null
  };
  // The work; `progress` is null when it runs in place, else it reports on
  // its thread (and throws BackgroundProgress::Cancelled when cancelled).
  using Work = std::function<Result(BackgroundProgress* progress)>;

  struct Answer {
    const Result* result = nullptr;  // null: still working
    bool fresh = false;              // this call adopted a newly computed result
    float fraction = 0.0f;           // while working: how far, and what it does
    std::string what;
  };

  // `prepare` is called only when work must start: it copies what the work
  // needs (on the main thread) and returns the work.
  Answer get(const EvaluationContext& ctx, const Key& key, const std::function<Work()>& prepare,
             const std::string& defaultWhat) {
    if (running_ && !same(running_->key, key)) running_.reset();  // superseded: cancelled, its thread gone
    if (!running_ && held_ && same(heldKey_, key)) return {&*held_, false};
    bool justStarted = false;
    if (!running_) {
      Work work = prepare();
      if (!ctx.deadline) return adopt(key, work(nullptr));
      running_ = std::make_unique<Running>(key, std::move(work));
      justStarted = true;
    }
    if (!ctx.deadline) running_->task.wait();  // no deadline: this evaluation finishes it
    // The evaluation that starts the work never adopts it, however fast the
    // thread is: "working" is then always seen once, and what a frame shows
    // does not depend on a race with the thread.
    if (justStarted || !running_->task.done()) {
      const std::string what = running_->task.what();
      return {nullptr, false, running_->task.fraction(), what.empty() ? defaultWhat : what};
    }
    const auto done = std::move(running_);
    return adopt(done->key, done->task.take());  // the work's error is this call's
  }

  // Drops the work under way (Processor::dropUnfinishedWork, the editor's Cancel).
  void cancel() { running_.reset(); }
  bool running() const { return running_ != nullptr; }

 private:
  struct StoredKey {
    std::string settings;
    std::weak_ptr<const void> input;
    bool hasInput = false;
  };
  struct Running {
    Running(const Key& k, Work work)
        : key(k), task([work = std::move(work)](BackgroundProgress& p) { return work(&p); }) {}
    Key key;  // holds the input alive while the work reads it
    BackgroundTask<Result> task;
  };

  static bool same(const Key& a, const Key& b) { return a.settings == b.settings && a.input == b.input; }
  static bool same(const StoredKey& a, const Key& b) {
    return a.settings == b.settings && a.hasInput == (b.input != nullptr) &&
           (!a.hasInput || a.input.lock() == b.input);
  }
  Answer adopt(const Key& key, Result result) {
    held_ = std::move(result);
    heldKey_ = {key.settings, key.input, key.input != nullptr};
    return {&*held_, true};
  }

  std::optional<Result> held_;
  StoredKey heldKey_;
  std::unique_ptr<Running> running_;
};

}  // namespace voxflow
