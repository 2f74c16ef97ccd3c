#pragma once
// The network view: processors as nodes (inports on the top edge, outports
// on the bottom, coloured by Port::dataColor()), connections as bezier
// curves, property links as dashed orange curves between node sides.
//
// Mouse: left-click selects (Ctrl/Shift adds), drag moves the selection,
// drag on empty space selects by rectangle; middle-drag or right-drag on
// empty space pans, the wheel zooms. Drag from an outport to an inport
// connects (an inport that refuses shows why, from
// Network::whyNotConnectable); drag a connection off its inport to
// disconnect or onto another to move it. Right-click: context menus (add
// processor, delete, link properties, remove a link or connection). Delete
// removes the selection. Processors dropped from the processor list are added
// where they are dropped.
//
// It keeps only view state (pan, zoom, the drag in progress); positions are
// the processors' editorData(), changed through EditorActions.
#include <optional>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "document.h"
#include "editor_actions.h"
#include "log.h"
#include "selection.h"

struct ImDrawList;

namespace voxflow::editor {

// The drag-and-drop payload of the processor list: a type name.
inline constexpr const char* kProcessorPayload = "VOXFLOW_PROCESSOR_TYPE";

class NetworkView {
 public:
  NetworkView(Document& document, EditorActions& actions, const ProcessorRegistry& registry, Selection& selection,
              Log& log);
  // The composite whose "Save as a processor type..." was chosen (once).
  std::string takeSaveCompositeRequest() { return std::exchange(saveCompositeRequest_, {}); }

  // Draws into the current ImGui window, filling its content region.
  void draw();
  // Where a processor added without a drop position goes: the middle of the
  // visible area, staggered so that several do not overlap.
  glm::vec2 suggestPosition();
  // Pans and zooms so that every node is visible (on open, F, Frame all),
  // but never so far out that node text is smaller than kMinFitTextPx: a
  // network too large for that is framed from its top left corner and the
  // rest is a pan away (the wheel still zooms out further on request).
  void frameAll();
  static constexpr float kMinFitTextPx = 11.0f;
  // The pixel size of the node text drawn in the last frame (0: none drawn).
  float nodeTextPixels() const { return nodeTextPx_; }

  // Where a port is drawn ("proc.port"), in screen coordinates, as of the
  // last frame; nullopt for an unknown port. For scripts driving the mouse.
  std::optional<glm::vec2> portPosition(const std::string& path, bool outport) const;
  // The centre of a node's title bar, in screen coordinates.
  std::optional<glm::vec2> nodePosition(const std::string& id) const;
  // A point of the view near `p` over nothing (no node, port, curve).
  glm::vec2 emptyPointNear(glm::vec2 p) const;

  // Where, relative to a node's position, the mouse drops a processor.
  static glm::vec2 dropOffset();
  // A node's size in graph units.
  static glm::vec2 nodeExtent();
  // The middle of the wire from -> to on the screen (nullopt: no such wire).
  std::optional<glm::vec2> wireMidpoint(const std::string& fromPath, const std::string& toPath) const;

  // Graph <-> screen (ImGui) coordinates of the last drawn frame.
  glm::vec2 toScreen(glm::vec2 graph) const { return origin_ + (graph + pan_) * zoom_; }
  glm::vec2 toGraph(glm::vec2 screen) const { return (screen - origin_) / zoom_ - pan_; }

 private:
  enum class Drag { None, Nodes, Select, Pan, Connect, Reconnect };
  struct Hover {
    Processor* node = nullptr;
    Outport* outport = nullptr;
    Inport* inport = nullptr;
    std::optional<Connection> connection;
    std::optional<PropertyLink> link;
  };

  glm::vec2 nodeSize() const;
  glm::vec2 inportPosition(const Processor& p, std::size_t i) const;
  glm::vec2 outportPosition(const Processor& p, std::size_t i) const;
  Hover hitTest(glm::vec2 mouse) const;
  void wireCurve(const Connection& c, glm::vec2 (&curve)[4]) const;
  // The wire under the mouse, leaving out those of `except`.
  std::optional<Connection> connectionAt(glm::vec2 mouse, const Processor* except = nullptr) const;
  // After a drop of the unconnected node `id` at `mouse`: into the wire there, if any.
  void insertOnWire(const std::string& id, glm::vec2 mouse);
  // The screen-space bezier of a property link; false if an end is gone.
  bool linkCurve(const PropertyLink& link, glm::vec2 (&curve)[4]) const;
  void drawGrid(ImDrawList* dl) const;
  void drawConnections(ImDrawList* dl, const Hover& hover) const;
  void drawLinks(ImDrawList* dl, const Hover& hover) const;
  void drawNode(ImDrawList* dl, Processor& p, bool hovered) const;
  void drawPorts(ImDrawList* dl, const Hover& hover) const;
  void handleMouse(const Hover& hover, bool hovered);
  void finishDrag(const Hover& hover);
  void portTooltip(const Port& port) const;
  void contextMenus();
  void linkMenu(Processor& p);
  void tryAction(const std::function<void()>& action);

  Document& doc_;
  EditorActions& actions_;
  const ProcessorRegistry& registry_;
  Selection& selection_;
  Log& log_;

  glm::vec2 origin_{0.0f};
  glm::vec2 size_{0.0f};
  glm::vec2 pan_{0.0f};
  float zoom_ = 1.0f;
  mutable float nodeTextPx_ = 0.0f;
  unsigned generation_ = ~0u;
  int staggered_ = 0;

  Drag drag_ = Drag::None;
  glm::vec2 dragStart_{0.0f};  // screen
  glm::vec2 grabGraph_{0.0f};
  std::vector<std::pair<std::string, glm::vec2>> dragStartPositions_;
  std::string dragOutport_;       // path of the outport a connection is dragged from
  std::string dragOriginInport_;  // Reconnect: the inport it was picked off
  bool moved_ = false;

  // What a context menu was opened on.
  std::string menuNode_;
  std::string saveCompositeRequest_;  // "Save as a processor type..." chosen on this composite
  std::optional<Connection> menuConnection_;
  std::optional<PropertyLink> menuLink_;
  glm::vec2 menuGraphPos_{0.0f};
  std::string lastRefusal_;
};

}  // namespace voxflow::editor
