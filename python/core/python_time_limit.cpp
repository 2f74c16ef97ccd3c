#include "core/python_time_limit.h"

#include <Python.h>

namespace voxflow::python {

PythonTimeLimit::PythonTimeLimit(std::optional<std::chrono::duration<double>> limit)
    : threadId_(PyThread_get_thread_ident()) {
  if (limit) watchdog_ = std::thread([this, l = *limit] { watch(l); });
}

void PythonTimeLimit::watch(std::chrono::duration<double> limit) {
  {
    std::unique_lock lock(mutex_);
    if (finished_.wait_for(lock, limit, [this] { return !running_; })) return;
  }
  // The GIL first, then the flag: the watched thread holds the GIL from the
  // moment its call returns until it clears the flag, so a TimeoutError is
  // only ever raised into a call that is still running.
  PyGILState_STATE gil = PyGILState_Ensure();
  {
    std::lock_guard lock(mutex_);
    if (running_) {
      expired_ = true;
      PyThreadState_SetAsyncExc(threadId_, PyExc_TimeoutError);
    }
  }
  PyGILState_Release(gil);
}

PythonTimeLimit::~PythonTimeLimit() {
  bool raised;
  {
    std::lock_guard lock(mutex_);
    running_ = false;
    raised = expired_;
  }
  finished_.notify_all();
  if (raised) PyThreadState_SetAsyncExc(threadId_, nullptr);  // one not yet delivered must not hit later code
  if (watchdog_.joinable()) {
    // The watchdog may be waiting for the GIL this thread holds.
    Py_BEGIN_ALLOW_THREADS watchdog_.join();
    Py_END_ALLOW_THREADS
  }
}

bool PythonTimeLimit::expired() const {
  std::lock_guard lock(mutex_);
  return expired_;
}

}  // namespace voxflow::python
