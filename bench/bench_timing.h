#pragma once
// What every benchmark in bench/ times with: wall time and the process's CPU
// time (llvmpipe's rendering threads included), best of rounds.
#include <sys/resource.h>

#include <chrono>
#include <functional>

namespace voxflow::bench {

inline double cpuSeconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wallMs = 1e30;
  double cpuMs = 1e30;
};

// Measures `frame` once and keeps it in `best` when its wall time is the lowest so far.
inline void measure(Timing& best, const std::function<void()>& frame) {
  const double c0 = cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  frame();
  const double wall = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = (cpuSeconds() - c0) * 1e3;
  if (wall < best.wallMs) best = {wall, cpu};
}

}  // namespace voxflow::bench
