#pragma once
// The common shape of a property holding one value of type T: get/set, a
// default, and equality-checked change notification. `check` (range,
// option list) and the JSON conversion are what the concrete types add.
#include <utility>

#include "voxflow/properties/property.h"

namespace voxflow {

template <class T>
class ValueProperty : public Property {
 public:
  ValueProperty(std::string id, std::string displayName, T defaultValue,
                InvalidationLevel level = InvalidationLevel::InvalidOutput)
      : Property(std::move(id), std::move(displayName), level),
        value_(defaultValue),
        default_(std::move(defaultValue)) {}

  const T& get() const { return value_; }
  const T& defaultValue() const { return default_; }
  // Constrains the value (clamping into a range, say) and notifies only when
  // it actually changed, so links and invalidation stop at equal values.
  void set(T value) {
    value = constrain(std::move(value));
    if (value == value_) return;
    value_ = std::move(value);
    notifyChanged();
  }

  // For a processor that uses a property of another with a default of its
  // own (a composite's inner renderer): sets the default and the value.
  void setDefaultValue(T value) {
    default_ = constrain(std::move(value));
    set(default_);
  }

  bool isDefault() const override { return value_ == default_; }
  void resetToDefault() override { set(default_); }

  nlohmann::json toJson(const SerializeContext& ctx = {}) const override { return valueToJson(value_, ctx); }
  nlohmann::json defaultJson(const SerializeContext& ctx = {}) const override {
    return valueToJson(default_, ctx);
  }
  std::optional<std::string> fromJson(const nlohmann::json& j, const SerializeContext& ctx = {}) override {
    T parsed{};
    if (auto err = valueFromJson(j, ctx, parsed)) return err;
    if (auto err = check(parsed)) return err;
    set(std::move(parsed));
    return std::nullopt;
  }

 protected:
  virtual nlohmann::json valueToJson(const T& v, const SerializeContext& ctx) const = 0;
  virtual std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext& ctx,
                                                   T& out) const = 0;
  // A value that can be represented but is not allowed: what is wrong.
  virtual std::optional<std::string> check(const T&) const { return std::nullopt; }
  virtual T constrain(T v) const { return v; }

 private:
  T value_;
  T default_;
};

}  // namespace voxflow
