#pragma once
// Work on a thread of its own, for a processor that must not hold up an
// evaluation with a deadline (a VolumeSource reading a file while the editor
// stays live; Processor::continueLater). The processor starts the task,
// polls done() on each run, and take()s the result; meanwhile fraction()
// and what() say how far the work is, for the node's progress bar.
//
// The work reports its progress through a BackgroundProgress, whose report()
// throws BackgroundProgress::Cancelled once the task is cancelled: the work
// stops at its next report (readers report once per slice or step) and
// unwinds like any failure, so it must be exception safe. Destroying a task
// cancels it and waits for its thread; nothing outlives its owner.
#include <atomic>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <thread>
#include <utility>

namespace voxflow {

class BackgroundProgress {
 public:
  struct Cancelled : std::runtime_error {
    Cancelled() : std::runtime_error("cancelled") {}
  };

  // Called by the work (on its thread). Throws Cancelled after cancel().
  void report(float fraction, std::string_view what) {
    if (cancelled_.load()) throw Cancelled();
    fraction_.store(fraction);
    std::lock_guard lock(mutex_);
    what_.assign(what);
  }
  // The form VolumeReadOptions::progress takes.
  std::function<void(float, std::string_view)> callback() {
    return [this](float f, std::string_view what) { report(f, what); };
  }

  float fraction() const { return fraction_.load(); }
  std::string what() const {
    std::lock_guard lock(mutex_);
    return what_;
  }
  void cancel() { cancelled_.store(true); }
  bool isCancelled() const { return cancelled_.load(); }

 private:
  std::atomic<float> fraction_{0.0f};
  std::atomic<bool> cancelled_{false};
  mutable std::mutex mutex_;
  std::string what_;
};

template <class Result>
class BackgroundTask {
 public:
  // Starts `work` on a new thread at once.
  explicit BackgroundTask(std::function<Result(BackgroundProgress&)> work)
      : thread_([this, work = std::move(work)] {
          try {
            result_ = work(progress_);
          } catch (...) {
            error_ = std::current_exception();
          }
          done_.store(true);
        }) {}
  ~BackgroundTask() {
    progress_.cancel();
    if (thread_.joinable()) thread_.join();
  }
  BackgroundTask(const BackgroundTask&) = delete;
  BackgroundTask& operator=(const BackgroundTask&) = delete;

  bool done() const { return done_.load(); }
  // Blocks until the work is done (an evaluation without a deadline: an
  // export, the CLI, that finds a task under way).
  void wait() {
    if (thread_.joinable()) thread_.join();
  }
  float fraction() const { return progress_.fraction(); }
  std::string what() const { return progress_.what(); }
  void cancel() { progress_.cancel(); }

  // After done(): the result, or the work's exception rethrown. Once.
  Result take() {
    if (!done()) throw std::logic_error("BackgroundTask::take before the work is done");
    if (thread_.joinable()) thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    Result r = std::move(*result_);
    result_.reset();
    return r;
  }

 private:
  BackgroundProgress progress_;
  std::atomic<bool> done_{false};
  std::optional<Result> result_;
  std::exception_ptr error_;
  std::thread thread_;  // last: starts once everything it uses exists
};

}  // namespace voxflow
