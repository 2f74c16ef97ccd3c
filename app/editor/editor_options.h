#pragma once
// The editor's command line:
//   voxflow-editor [WORKSPACE] [--script FILE] [--plugin FILE]... [--size WxH] [--ui-map FILE] [--help-script]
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
  // --ui-map FILE: where each frame's named widgets, ports and statuses are
  // written (ui_map.h), for tools that drive the editor with real X input.
  std::optional<std::filesystem::path> uiMap;
  glm::ivec2 windowSize{1600, 1000};
  bool help = false;
  bool helpScript = false;  // --help-script: the script steps' usage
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
