#pragma once
// Numbers and vectors of numbers with an inclusive range: int, float, ivec2,
// vec2, vec3, vec4. The range drives validation (an out-of-range value in a
// workspace is a problem), clamping of programmatic sets, and the slider.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <type_traits>

#include <glm/glm.hpp>

#include "voxflow/properties/json_glm.h"
#include "voxflow/properties/json_number.h"
#include "voxflow/properties/value_property.h"

namespace voxflow {

namespace detail {
template <class T> struct NumericTraits;
template <> struct NumericTraits<int> { static constexpr const char* name = "int"; static constexpr int components = 1; };
template <> struct NumericTraits<float> { static constexpr const char* name = "float"; static constexpr int components = 1; };
template <> struct NumericTraits<glm::ivec2> { static constexpr const char* name = "ivec2"; static constexpr int components = 2; };
template <> struct NumericTraits<glm::ivec3> { static constexpr const char* name = "ivec3"; static constexpr int components = 3; };
template <> struct NumericTraits<glm::vec2> { static constexpr const char* name = "vec2"; static constexpr int components = 2; };
template <> struct NumericTraits<glm::vec3> { static constexpr const char* name = "vec3"; static constexpr int components = 3; };
template <> struct NumericTraits<glm::vec4> { static constexpr const char* name = "vec4"; static constexpr int components = 4; };

template <class T> auto component(const T& v, int i) {
  if constexpr (std::is_arithmetic_v<T>) { (void)i; return v; } else { return v[i]; }
}
template <class T> std::string formatValue(const T& v) {
  std::ostringstream s;
  if constexpr (std::is_arithmetic_v<T>) {
    s << v;
  } else {
    s << "[";
    for (int i = 0; i < T::length(); ++i) s << (i ? ", " : "") << v[i];
    s << "]";
  }
  return s.str();
}
}  // namespace detail

template <class T>
class NumericProperty : public ValueProperty<T> {
  using Traits = detail::NumericTraits<T>;

 public:
  NumericProperty(std::string id, std::string displayName, T defaultValue, T minValue, T maxValue,
                  InvalidationLevel level = InvalidationLevel::InvalidOutput)
      : ValueProperty<T>(std::move(id), std::move(displayName), defaultValue, level),
        min_(minValue), max_(maxValue) {}

  T minValue() const { return min_; }
  T maxValue() const { return max_; }

  // The part of the range the data allows now (a time step: the steps its
  // sequence has), set by the processor when it sees its data; the editor's
  // slider spans it. Validation and clamping keep the declared range, so a
  // saved value stays valid before the data is read, and nothing changes
  // the value: setting it invalidates nothing.
  void setDataRange(T lo, T hi) {
    if constexpr (std::is_arithmetic_v<T>) {
      dataMin_ = std::clamp(lo, min_, max_);
      dataMax_ = std::clamp(hi, dataMin_, max_);
    } else {
      dataMin_ = glm::clamp(lo, min_, max_);
      dataMax_ = glm::clamp(hi, dataMin_, max_);
    }
    hasDataRange_ = true;
  }
  void clearDataRange() { hasDataRange_ = false; }
  bool hasDataRange() const { return hasDataRange_; }
  T sliderMin() const { return hasDataRange_ ? dataMin_ : min_; }
  T sliderMax() const { return hasDataRange_ ? dataMax_ : max_; }
  std::string_view typeName() const override { return Traits::name; }
  void accept(PropertyVisitor& v) override;

  nlohmann::json describe() const override {
    auto j = ValueProperty<T>::describe();
    j["min"] = valueToJson(min_, {});
    j["max"] = valueToJson(max_, {});
    return j;
  }

 protected:
  // Floats as the shortest decimal that reads back as the same value.
  nlohmann::json valueToJson(const T& v, const SerializeContext&) const override {
    if constexpr (std::is_arithmetic_v<T>) return jsonNumber(v);
    else return v;
  }
  // Strict (json_number.h): 4294967312 for an int, 2.5 for an int or 1e39 for
  // a float is refused, never wrapped, truncated or made infinite. Numbers are
  // checked against the range here, before narrowing, so the message names
  // the value as written.
  std::optional<std::string> valueFromJson(const nlohmann::json& j, const SerializeContext&, T& out) const override {
    if constexpr (std::is_arithmetic_v<T>) {
      return numberFromJson<T>(j, out, min_, max_);
    } else {
      using C = typename T::value_type;
      if (!j.is_array() || j.size() != static_cast<std::size_t>(Traits::components))
        return "expected an array of " + std::to_string(Traits::components) + " numbers, got " + jsonTypeName(j);
      for (int i = 0; i < Traits::components; ++i) {
        if (auto err = numberFromJson<C>(j[i], out[i], min_[i], max_[i]))
          return "element " + std::to_string(i) + " of " + jsonText(j) + ": " + *err;
      }
    }
    return std::nullopt;
  }
  std::optional<std::string> check(const T& v) const override {
    for (int i = 0; i < Traits::components; ++i) {
      auto c = detail::component(v, i);
      // Written so that NaN fails too (every comparison with NaN is false).
      if (!(c >= detail::component(min_, i) && c <= detail::component(max_, i)))
        return detail::formatValue(v) + " is outside the range " + detail::formatValue(min_) + " to " +
               detail::formatValue(max_);
    }
    return std::nullopt;
  }
  // Clamps into the range; a NaN component (a programmatic set) keeps the
  // current value's component, so a property never holds NaN.
  T constrain(T v) const override {
    if constexpr (std::is_arithmetic_v<T>) {
      if constexpr (std::is_floating_point_v<T>)
        if (std::isnan(v)) return this->get();
      return std::clamp(v, min_, max_);
    } else {
      if constexpr (std::is_floating_point_v<typename T::value_type>)
        for (int i = 0; i < Traits::components; ++i)
          if (std::isnan(v[i])) v[i] = this->get()[i];
      return glm::clamp(v, min_, max_);
    }
  }

 private:
  T min_;
  T max_;
  T dataMin_{};
  T dataMax_{};
  bool hasDataRange_ = false;
};

using IntProperty = NumericProperty<int>;
using FloatProperty = NumericProperty<float>;
using IVec2Property = NumericProperty<glm::ivec2>;
using IVec3Property = NumericProperty<glm::ivec3>;
using Vec2Property = NumericProperty<glm::vec2>;
using Vec3Property = NumericProperty<glm::vec3>;
using Vec4Property = NumericProperty<glm::vec4>;

}  // namespace voxflow

#include "voxflow/properties/property_visitor.h"

namespace voxflow {
template <class T>
void NumericProperty<T>::accept(PropertyVisitor& v) { v.visit(*this); }
}  // namespace voxflow
