#pragma once
// `--ui-map FILE`: the editor writes, whenever it changes, where it drew its
// named widgets (UiTargets: "menu:File", "processor:RayCaster",
// "field:source.file", "splitter:properties", "canvas:canvas"), the network
// view's nodes and ports, each processor's status and whether the
// workspace has unsaved changes. A tool that drives the editor with real X
// input (tests/editor/real_input.sh with xdotool) reads it to know where to
// point, as a user looks before clicking. Written to FILE.tmp, then renamed,
// so a reader never sees half a file.
//
//   {"targets": {"menu:File": [x0, y0, x1, y1], ...},
//    "nodes": {"source": [x, y]}, "outports": {"source.volume": [x, y]},
//    "inports": {...}, "status": {"source": "ready", ...},
//    "dirty": false, "path": "/abs/ws.json", "selected": "source"}
#include <filesystem>
#include <string>

namespace voxflow::editor {

class EditorApp;

class UiMap {
 public:
  explicit UiMap(std::filesystem::path file) : file_(std::move(file)) {}
  // After a frame is drawn: writes the file when anything in it changed.
  void update(EditorApp& app);

 private:
  std::filesystem::path file_;
  std::string last_;
};

}  // namespace voxflow::editor
