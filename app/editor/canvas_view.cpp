#include "canvas_view.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "base/canvas/canvas.h"
#include "imgui_glm.h"
#include "ui_targets.h"

namespace voxflow::editor {

void CanvasView::upload(View& view, const std::shared_ptr<const Image>& image) {
  if (!image || image->empty()) {
    view.texture = {};
    view.shown = nullptr;
    view.image.reset();
    return;
  }
  if (view.shown == image.get() && !view.image.expired()) return;
  std::vector<unsigned char> pixels = image->rgba8();
  // Colour is premultiplied: shown opaque it is the image over black.
  for (std::size_t i = 3; i < pixels.size(); i += 4) pixels[i] = 255;
  const glm::ivec3 size(image->width(), image->height(), 1);
  if (!view.texture || view.texture.size() != size)
    view.texture = gl::Texture::create2D(GL_RGBA8, {image->width(), image->height()});
  view.texture.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const unsigned char>(pixels));
  view.shown = image.get();
  view.image = image;
}

void CanvasView::deliver(Canvas& canvas, MouseEvent& event) {
  canvas.propagateEvent(event);
  // Any event may change a saved value (a press starts a trackball drag, a
  // hover moves the cross-hair): the document then compares itself with
  // its file at the next quiet moment, and a hover that changed nothing
  // records no undo step and leaves it clean.
  doc_.markChanged();
}

void CanvasView::mouse(const std::string& canvasId, MouseEvent::Action action, glm::vec2 position, MouseButton button,
                       unsigned modifiers, float wheel) {
  auto* canvas = dynamic_cast<Canvas*>(doc_.network().find(canvasId));
  if (!canvas) throw std::runtime_error("no canvas '" + canvasId + "'");
  MouseEvent event(action, position, canvas->size(), button, modifiers, wheel);
  deliver(*canvas, event);
}

std::optional<glm::vec2> CanvasView::screenPosition(const std::string& canvasId, glm::vec2 pixel) const {
  auto it = views_.find(canvasId);
  if (it == views_.end() || !it->second.open || it->second.scale <= 0.0f) return std::nullopt;
  return it->second.shownAt + pixel * it->second.scale;
}

bool CanvasView::anyShown() const {
  for (const auto& proc : doc_.network().processors())
    if (dynamic_cast<const Canvas*>(proc.get())) {
      auto it = views_.find(proc->id());
      if (it == views_.end() || it->second.open) return true;
    }
  return false;
}

void CanvasView::draw(glm::vec2 regionMin, glm::vec2 regionSize,
                      const std::function<void(const std::string&)>& exportCanvas) {
  // Forget views of canvases that are gone.
  for (auto it = views_.begin(); it != views_.end();) {
    if (!dynamic_cast<Canvas*>(doc_.network().find(it->first))) it = views_.erase(it);
    else ++it;
  }
  std::vector<Canvas*> shownCanvases;
  for (const auto& proc : doc_.network().processors())
    if (auto* canvas = dynamic_cast<Canvas*>(proc.get())) {
      views_[canvas->id()].scale = 0.0f;  // set again when it is drawn
      if (views_[canvas->id()].open) shownCanvases.push_back(canvas);
    }
  // The canvases share their region, one above the other, each a plain
  // window of its own: nothing floats over the network or the log.
  const float each = shownCanvases.empty() ? 0.0f : std::floor(regionSize.y / shownCanvases.size());
  int index = 0;
  for (Canvas* canvas : shownCanvases) {
    View& view = views_[canvas->id()];
    const int myIndex = index++;
    auto image = canvas->image();
    try {
      upload(view, image);
    } catch (const std::exception& e) {
      log_.error("canvas '" + canvas->id() + "': cannot show the image: " + e.what());
      view.texture = {};
    }
    ImGui::SetNextWindowPos(iv(regionMin + glm::vec2(0.0f, each * myIndex)));
    ImGui::SetNextWindowSize(iv(glm::vec2(regionSize.x, each)));
    const std::string title = "Canvas " + canvas->id() + "###canvas_" + canvas->id();
    if (!ImGui::Begin(title.c_str(), &view.open,
                      ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                          ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse |
                          ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus) ||
        !view.open) {
      ImGui::End();
      continue;
    }
    const glm::vec2 size = glm::vec2(canvas->size());
    ImGui::Text("%d x %d", canvas->size().x, canvas->size().y);
    const float textLine = ImGui::GetFrameHeightWithSpacing();
    const glm::vec2 avail = glm::max(gv(ImGui::GetContentRegionAvail()) - glm::vec2(0.0f, textLine), glm::vec2(1.0f));
    const float scale = std::min({1.0f, avail.x / size.x, avail.y / size.y});
    const glm::vec2 shown = glm::max(glm::floor(size * scale), glm::vec2(1.0f));
    if (scale < 1.0f) {
      ImGui::SameLine();
      ImGui::TextDisabled("(shown at %.0f%%)", scale * 100.0f);
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Export PNG...")) exportCanvas(canvas->id());
    uiTargets().recordLastItem("canvas-export:" + canvas->id());
    const glm::vec2 p0 = gv(ImGui::GetCursorScreenPos());
    ImGui::InvisibleButton("image", iv(shown),
                           ImGuiButtonFlags_MouseButtonLeft | ImGuiButtonFlags_MouseButtonRight |
                               ImGuiButtonFlags_MouseButtonMiddle);
    const bool hovered = ImGui::IsItemHovered();
    uiTargets().recordLastItem("canvas:" + canvas->id());
    view.shownAt = p0;
    view.scale = scale;
    ImDrawList* dl = ImGui::GetWindowDrawList();
    dl->AddRectFilled(iv(p0), iv(p0 + shown), IM_COL32(0, 0, 0, 255));
    if (view.texture && image) {
      dl->AddImage(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(view.texture.id())), iv(p0), iv(p0 + shown));
    } else {
      const std::string why = canvas->status().isReady() ? "no image yet" : canvas->status().toString();
      dl->AddText(iv(p0 + glm::vec2(8.0f)), IM_COL32(200, 200, 200, 255), why.c_str());
    }

    // Mouse input, in canvas pixels.
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 pos = (gv(io.MousePos) - p0) / scale;
    const unsigned mods = (io.KeyShift ? Shift : 0u) | (io.KeyCtrl ? Control : 0u) | (io.KeyAlt ? Alt : 0u);
    const MouseButton buttons[3] = {MouseButton::Left, MouseButton::Right, MouseButton::Middle};
    try {
      for (int b = 0; b < 3; ++b) {
        if (hovered && ImGui::IsMouseClicked(b)) {
          view.captured[b] = true;
          mouse(canvas->id(), MouseEvent::Action::Press, pos, buttons[b], mods);
        }
      }
      const bool anyCaptured = view.captured[0] || view.captured[1] || view.captured[2];
      if ((hovered || anyCaptured) && (io.MouseDelta.x != 0.0f || io.MouseDelta.y != 0.0f)) {
        MouseButton held = MouseButton::None;
        for (int b = 0; b < 3; ++b)
          if (view.captured[b]) {
            held = buttons[b];
            break;
          }
        mouse(canvas->id(), MouseEvent::Action::Move, pos, held, mods);
      }
      for (int b = 0; b < 3; ++b) {
        if (view.captured[b] && !ImGui::IsMouseDown(b)) {
          view.captured[b] = false;
          mouse(canvas->id(), MouseEvent::Action::Release, pos, buttons[b], mods);
        }
      }
      if (hovered && io.MouseWheel != 0.0f)
        mouse(canvas->id(), MouseEvent::Action::Wheel, pos, MouseButton::None, mods, io.MouseWheel);
    } catch (const std::exception& e) {
      log_.error(e.what());
    } catch (...) {  // events reach plugins' processors: foreign code
      log_.error("canvas '" + canvas->id() + "': an event handler threw an exception that is not a std::exception");
    }
    ImGui::End();
  }
}

}  // namespace voxflow::editor
