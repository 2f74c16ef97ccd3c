#include "log.h"

#include <iostream>

namespace voxflow::editor {

void Log::add(Level level, std::string text) {
  if (level == Level::Error) ++errors_;
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (echo_) {
    const char* prefix = level == Level::Error ? "error: " : level == Level::Warning ? "warning: " : "";
    std::cerr << "voxflow-editor: " << prefix << text << "\n";
  }
  entries_.push_back({level, std::move(text), t});
  if (entries_.size() > 5000) entries_.erase(entries_.begin(), entries_.begin() + 1000);
}

}  // namespace voxflow::editor
