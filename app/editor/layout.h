#pragma once
// The editor's regions, side by side over the time line and the log:
//
//   processors | network | canvases | properties
//   -------------- time line and log -----------
//
// Plain windows placed each frame (Debian's Dear ImGui 1.86 has no docking)
// with splitters between them: dragging a splitter resizes its neighbours.
// The sizes are the workspace's editor data ({"layout": {"processors": 250,
// "canvases": 560, "properties": 390, "bottom": 190}} in the network's
// editorData()), so a workspace reopens as it was left; a size not given
// takes its default, and every size is kept within what the window allows.
#include <string>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace voxflow::editor {

struct Region {
  glm::vec2 min{0.0f}, size{0.0f};
  glm::vec2 max() const { return min + size; }
};

class Layout {
 public:
  static constexpr float kProcessors = 250.0f, kProperties = 390.0f, kBottom = 190.0f;

  // The sizes asked for (a missing or invalid one: the default). Canvases
  // default to 45% of what the side panels leave.
  void fromJson(const nlohmann::json& editorData);
  // Writes the sizes into editorData()["layout"].
  void toJson(nlohmann::json& editorData) const;

  struct Regions {
    Region processors, network, canvases, properties, bottom;
  };
  // The regions in `area` (the main viewport's work area); no canvas
  // region (zero width) when `withCanvases` is false.
  Regions regions(glm::vec2 origin, glm::vec2 size, bool withCanvases) const;

  // Draws the splitters between `r`'s regions (call after the panels, so
  // they lie on top). Returns true when a drag ended that changed a size.
  bool drawSplitters(const Regions& r);

  // Sets one size by name (processors, canvases, properties, bottom); false for another name.
  bool set(const std::string& name, float value);
  float get(const std::string& name) const;

 private:
  float processors_ = kProcessors, canvases_ = -1.0f, properties_ = kProperties, bottom_ = kBottom;
  bool dragging_ = false, changed_ = false;
};

}  // namespace voxflow::editor
