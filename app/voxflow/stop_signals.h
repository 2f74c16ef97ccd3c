#pragma once
// SIGINT and SIGTERM as a request to stop, not a kill: while a StopSignals
// lives, the signals only set a flag that the frame loop reads between
// frames, so the current frame is finished, the encoder closed properly and
// the manifest saved. The flag is a process-wide sig_atomic_t because a
// signal handler can reach nothing else; only one StopSignals may live at a
// time. SIGPIPE is ignored meanwhile, so an encoder that dies is a write
// error to report, not the death of voxflow.
#include <csignal>

namespace voxflow::cli {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  bool requested() const;
  int signal() const;  // the signal that asked, 0 when none

 private:
  struct sigaction oldInt_ {}, oldTerm_ {}, oldPipe_ {};
};

}  // namespace voxflow::cli
