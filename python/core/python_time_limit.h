#pragma once
// A time limit for one call into Python (a Python processor's process()).
//
// A processor that never returns would hold its network's evaluation
// forever: the CLI would hang and the editor's render never finish. While
// the call runs, a watchdog thread waits for the limit; when it passes, the
// watchdog takes the GIL (the interpreter hands it over between bytecodes)
// and raises TimeoutError in the calling thread with
// PyThreadState_SetAsyncExc. Pure-Python loops stop at their next bytecode;
// a single C call that blocks (a long numpy operation, time.sleep) stops
// when it returns to Python. A call that returns in time costs one thread
// start and nothing per bytecode (no trace function).
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "core/visibility.h"

namespace voxflow::python {

class VOXFLOW_PYTHON_LOCAL PythonTimeLimit {
 public:
  // Starts watching the calling thread, which must hold the GIL; nullopt
  // means no limit.
  explicit PythonTimeLimit(std::optional<std::chrono::duration<double>> limit);
  // Stops watching (the calling thread must hold the GIL) and withdraws a
  // TimeoutError that was raised too late to reach any Python code.
  ~PythonTimeLimit();
  PythonTimeLimit(const PythonTimeLimit&) = delete;
  PythonTimeLimit& operator=(const PythonTimeLimit&) = delete;

  // Whether the limit passed while the call ran (so a TimeoutError came from us).
  bool expired() const;

 private:
  void watch(std::chrono::duration<double> limit);
  unsigned long threadId_;
  mutable std::mutex mutex_;
  std::condition_variable finished_;
  bool running_ = true;
  bool expired_ = false;
  std::thread watchdog_;
};

}  // namespace voxflow::python
