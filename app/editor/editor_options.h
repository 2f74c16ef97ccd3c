#pragma once
// The editor's command line:
//   voxflow-editor [WORKSPACE] [--script FILE] [--plugin FILE]... [--size WxH]
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow::editor {

struct EditorOptions {
  std::optional<std::filesystem::path> workspace;
  std::optional<std::filesystem::path> script;
  std::vector<std::filesystem::path> plugins;
  std::vector<std::filesystem::path> python;  // --python FILE.py (repeatable)
  glm::ivec2 windowSize{1600, 1000};
  bool help = false;
};

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws UsageError saying what is wrong.
EditorOptions parseEditorOptions(const std::vector<std::string>& args);
// "1600x1000" to a size; throws UsageError for anything else or out of bounds.
glm::ivec2 parseWindowSize(const std::string& text);
extern const char* kEditorHelp;

}  // namespace voxflow::editor
