#pragma once
// Canvas panels: one ImGui window per Canvas processor showing its image
// (uploaded to a GL texture when it changes), at the canvas size or scaled
// down to fit. Mouse input over the image becomes voxflow::MouseEvent in
// canvas pixels ((0,0) top-left, viewSize = the canvas size) and enters the
// network at the canvas (Processor::propagateEvent), so the trackball, the
// cross-hair and split views react; the next frame's evaluation re-runs only
// what the event invalidated.
#include <array>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "document.h"
#include "log.h"
#include "voxflow/data/image.h"
#include "voxflow/graph/event.h"
#include "voxflow/gl/texture.h"

namespace voxflow {
class Canvas;
}

namespace voxflow::editor {

class CanvasView {
 public:
  CanvasView(Document& document, Log& log) : doc_(document), log_(log) {}

  // One window per shown canvas, stacked in the region (the layout's canvas
  // column), each image scaled down to fit. `exportCanvas` is called when
  // the user asks to export one.
  void draw(glm::vec2 regionMin, glm::vec2 regionSize, const std::function<void(const std::string&)>& exportCanvas);
  // Whether any canvas is to be shown (the layout gives them a region then).
  bool anyShown() const;

  // The path shared by the UI and scripts: builds the event and delivers it.
  // Throws std::runtime_error for an unknown canvas id.
  void mouse(const std::string& canvasId, MouseEvent::Action action, glm::vec2 position,
             MouseButton button = MouseButton::None, unsigned modifiers = NoModifier, float wheel = 0.0f);
  void deliver(Canvas& canvas, MouseEvent& event);

  // Where canvas pixel `pixel` was shown in the last frame (screen
  // coordinates); nullopt when the canvas is not shown.
  std::optional<glm::vec2> screenPosition(const std::string& canvasId, glm::vec2 pixel) const;

  // Whether a mouse button pressed in a canvas is still held (a drag there).
  bool interacting() const {
    for (const auto& [id, v] : views_)
      if (v.captured[0] || v.captured[1] || v.captured[2]) return true;
    return false;
  }

  void setVisible(const std::string& canvasId, bool visible) { views_[canvasId].open = visible; }
  bool isVisible(const std::string& canvasId) { return views_[canvasId].open; }
  // GL objects die while the context is current: call before it goes.
  void releaseTextures() { views_.clear(); }

 private:
  struct View {
    gl::Texture texture;
    const Image* shown = nullptr;
    std::weak_ptr<const Image> image;
    bool open = true;
    std::array<bool, 3> captured{};
    glm::vec2 shownAt{0.0f};
    float scale = 0.0f;
  };
  void upload(View& view, const std::shared_ptr<const Image>& image);

  Document& doc_;
  Log& log_;
  std::map<std::string, View> views_;
};

}  // namespace voxflow::editor
