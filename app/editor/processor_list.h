#pragma once
// Every registered processor type (plugins included), grouped by category,
// with a search box over type, name, category and description. Double-click
// adds one to the network; drag one onto the network view to add it there.
#include <string>

#include "editor_actions.h"
#include "network_view.h"
#include "selection.h"

namespace voxflow::editor {

class ProcessorList {
 public:
  ProcessorList(const ProcessorRegistry& registry, EditorActions& actions, NetworkView& view, Selection& selection,
                Log& log)
      : registry_(registry), actions_(actions), view_(view), selection_(selection), log_(log) {}

  // Draws into the current window.
  void draw();
  // Whether a registered type matches a search text (case-insensitive
  // substring of type, display name, category, description or origin).
  static bool matches(const RegisteredProcessor& entry, const std::string& search);

 private:
  const ProcessorRegistry& registry_;
  EditorActions& actions_;
  NetworkView& view_;
  Selection& selection_;
  Log& log_;
  std::string search_;
};

}  // namespace voxflow::editor
