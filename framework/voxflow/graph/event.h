#pragma once
// Input events. They enter the network at a sink (the canvas under the
// mouse) and travel upstream through inports until a processor or one of its
// properties handles them (see Processor::propagateEvent).
#include <unordered_set>

#include <glm/glm.hpp>

namespace voxflow {

class Processor;

class Event {
 public:
  virtual ~Event() = default;
  bool isHandled() const { return handled_; }
  void markHandled() { handled_ = true; }

 private:
  friend class Processor;
  bool handled_ = false;
  std::unordered_set<const Processor*> visited_;  // a diamond delivers once
};

enum class MouseButton { None, Left, Middle, Right };
enum Modifier : unsigned { NoModifier = 0, Shift = 1, Control = 2, Alt = 4 };

class MouseEvent : public Event {
 public:
  enum class Action { Press, Release, Move, Wheel };

  MouseEvent(Action action, glm::vec2 position, glm::ivec2 viewSize, MouseButton button = MouseButton::None,
             unsigned modifiers = NoModifier, float wheelDelta = 0.0f)
      : action_(action), position_(position), viewSize_(viewSize), button_(button),
        modifiers_(modifiers), wheel_(wheelDelta) {}

  Action action() const { return action_; }
  // In pixels of the view that receives it, (0,0) at the top-left.
  glm::vec2 position() const { return position_; }
  glm::ivec2 viewSize() const { return viewSize_; }
  // Position in [0,1]^2, (0,0) at the top-left.
  glm::vec2 normalizedPosition() const { return position_ / glm::max(glm::vec2(viewSize_), glm::vec2(1.0f)); }
  MouseButton button() const { return button_; }
  unsigned modifiers() const { return modifiers_; }
  float wheelDelta() const { return wheel_; }

  // Layout processors (split views, mosaics) rewrite the event into the
  // coordinates of the sub-view it falls into before passing it on.
  void setView(glm::vec2 position, glm::ivec2 viewSize) {
    position_ = position;
    viewSize_ = viewSize;
  }

 private:
  Action action_;
  glm::vec2 position_;
  glm::ivec2 viewSize_;
  MouseButton button_;
  unsigned modifiers_;
  float wheel_;
};

class KeyEvent : public Event {
 public:
  KeyEvent(int key, bool pressed, unsigned modifiers = NoModifier)
      : key_(key), pressed_(pressed), modifiers_(modifiers) {}
  int key() const { return key_; }  // ASCII for printable keys
  bool pressed() const { return pressed_; }
  unsigned modifiers() const { return modifiers_; }

 private:
  int key_;
  bool pressed_;
  unsigned modifiers_;
};

}  // namespace voxflow
