#pragma once
// A camera with a trackball: mouse events that reach its processor rotate
// (left drag), pan (right drag, or shift + left) and zoom (wheel, or middle
// drag). Linking two camera properties gives linked views.
#include "voxflow/properties/camera.h"
#include "voxflow/properties/value_property.h"

namespace voxflow {

class CameraProperty : public ValueProperty<Camera> {
 public:
  CameraProperty(std::string id, std::string displayName, Camera defaultValue = {},
                 InvalidationLevel level = InvalidationLevel::InvalidOutput)
      : ValueProperty(std::move(id), std::move(displayName), defaultValue, level) {}

  std::string_view typeName() const override { return "camera"; }
  void accept(PropertyVisitor& v) override;
  void handleEvent(Event& event) override;

  // Trackball steps, also used by the editor and tests.
  void rotate(glm::vec2 fromNormalized, glm::vec2 toNormalized);
  void pan(glm::vec2 deltaNormalized);
  void zoom(float factor);  // < 1 moves closer

 protected:
  nlohmann::json valueToJson(const Camera& v, const SerializeContext&) const override { return v; }
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&,
                                           Camera& out) const override;
  std::optional<std::string> check(const Camera& c) const override;

 private:
  enum class Drag { None, Rotate, Pan, Zoom };
  Drag drag_ = Drag::None;
  glm::vec2 last_{0.0f};
};

}  // namespace voxflow
