#pragma once
// The editor's log: what the user did, what failed and why, what the
// workspace loader and the processors reported. Shown in the log panel and
// echoed to stderr (so scripted sessions under xvfb-run leave a trace).
#include <chrono>
#include <string>
#include <vector>

namespace voxflow::editor {

class Log {
 public:
  enum class Level { Info, Warning, Error };
  struct Entry {
    Level level;
    std::string text;
    double time;  // seconds since the editor started
  };

  void info(std::string text) { add(Level::Info, std::move(text)); }
  void warning(std::string text) { add(Level::Warning, std::move(text)); }
  void error(std::string text) { add(Level::Error, std::move(text)); }
  void add(Level level, std::string text);

  const std::vector<Entry>& entries() const { return entries_; }
  void clear() { entries_.clear(); }
  // How many errors were logged since the start (scripts check it).
  int errorCount() const { return errors_; }
  void setEcho(bool echo) { echo_ = echo; }

 private:
  std::vector<Entry> entries_;
  int errors_ = 0;
  bool echo_ = true;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

}  // namespace voxflow::editor
