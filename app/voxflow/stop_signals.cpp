#include "stop_signals.h"

#include <stdexcept>

namespace voxflow::cli {
namespace {

volatile std::sig_atomic_t stopSignal = 0;  // see stop_signals.h: a handler can reach nothing else
volatile std::sig_atomic_t installed = 0;

void onStop(int sig) { stopSignal = sig; }

}  // namespace

StopSignals::StopSignals() {
  if (installed) throw std::logic_error("StopSignals: only one may be installed at a time");
  installed = 1;
  stopSignal = 0;
  struct sigaction stop {};
  stop.sa_handler = onStop;
  stop.sa_flags = SA_RESTART;  // reads and writes go on; the loop looks at the flag between frames
  sigemptyset(&stop.sa_mask);
  sigaction(SIGINT, &stop, &oldInt_);
  sigaction(SIGTERM, &stop, &oldTerm_);
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  sigaction(SIGPIPE, &ignore, &oldPipe_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &oldInt_, nullptr);
  sigaction(SIGTERM, &oldTerm_, nullptr);
  sigaction(SIGPIPE, &oldPipe_, nullptr);
  installed = 0;
}

bool StopSignals::requested() const { return stopSignal != 0; }
int StopSignals::signal() const { return stopSignal; }

}  // namespace voxflow::cli
