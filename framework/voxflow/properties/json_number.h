#pragma once
// Reading a JSON number into a C++ number without a silent change. nlohmann's
// get<int>() wraps 4294967312 to 16 and truncates 2.5 to 2, get<float>()
// turns 1e39 into infinity; here each of those is refused with a message, so
// a workspace, a --set value or a camera never means something other than
// what it says. Every number the framework reads from JSON goes through
// numberFromJson (properties, cameras, transfer functions, the workspace
// version, editor positions).
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>

#include <nlohmann/json.hpp>

namespace voxflow {

// "a string", "an array": declared in property.h too (same function).
std::string jsonTypeName(const nlohmann::json& value);

// A JSON value as text for a message: never throws (bytes that are not
// UTF-8 become U+FFFD) and stays short (cut after 80 characters).
inline std::string jsonText(const nlohmann::json& j) {
  std::string s = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  if (s.size() > 80) s = s.substr(0, 77) + "...";
  return s;
}

namespace detail {
template <class T> std::string numberText(T v) {
  std::ostringstream s;
  s << +v;  // + prints an int8_t/uint8_t as a number
  return s.str();
}
}  // namespace detail

// Reads `j` into `out` when it is a number that `T` holds exactly (an
// integral T: an integer, or a float with no fraction, within T's range; a
// floating-point T: finite and within T's range) and, when given, lies in
// [lo, hi]. Otherwise returns what is wrong and leaves `out` unchanged.
template <class T>
std::optional<std::string> numberFromJson(const nlohmann::json& j, T& out,
                                          T lo = std::numeric_limits<T>::lowest(),
                                          T hi = std::numeric_limits<T>::max()) {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>);
  if (!j.is_number()) return "expected a number, got " + jsonTypeName(j);
  const bool typeLimits = lo == std::numeric_limits<T>::lowest() && hi == std::numeric_limits<T>::max();
  // The value as a number (12.0 reads "12", as the range does).
  auto outside = [&](const std::string& value) -> std::string {
    if (typeLimits)
      return value + " does not fit in " + (std::is_integral_v<T> ? "an integer" : "a number") + " here (" +
             detail::numberText(lo) + " to " + detail::numberText(hi) + ")";
    return value + " is outside the range " + detail::numberText(lo) + " to " + detail::numberText(hi);
  };
  if constexpr (std::is_integral_v<T>) {
    if (j.is_number_unsigned()) {
      const std::uint64_t v = j.get<std::uint64_t>();
      if (hi < 0 || v > static_cast<std::uint64_t>(hi) || (lo > 0 && v < static_cast<std::uint64_t>(lo)))
        return outside(std::to_string(v));
      out = static_cast<T>(v);
      return std::nullopt;
    }
    if (j.is_number_integer()) {
      const std::int64_t v = j.get<std::int64_t>();
      if constexpr (std::is_unsigned_v<T>) {
        if (v < 0 || static_cast<std::uint64_t>(v) < static_cast<std::uint64_t>(lo) ||
            static_cast<std::uint64_t>(v) > static_cast<std::uint64_t>(hi))
          return outside(std::to_string(v));
      } else {
        if (v < static_cast<std::int64_t>(lo) || v > static_cast<std::int64_t>(hi)) return outside(std::to_string(v));
      }
      out = static_cast<T>(v);
      return std::nullopt;
    }
    const double d = j.get<double>();
    if (!std::isfinite(d)) return "expected a finite number, got " + jsonText(j);
    if (d != std::floor(d)) return "expected an integer, got " + jsonText(j);
    // 2^digits is one past T's largest value and exact in a double, so a
    // value below it converts without overflow even for 64-bit T.
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi) ||
        d >= std::ldexp(1.0, std::numeric_limits<T>::digits))
      return outside(detail::numberText(d));
    out = static_cast<T>(d);
    return std::nullopt;
  } else {
    const double d = j.get<double>();
    if (!std::isfinite(d)) return "expected a finite number, got " + jsonText(j);
    if (d < static_cast<double>(lo) || d > static_cast<double>(hi)) return outside(detail::numberText(d));
    out = static_cast<T>(d);
    return std::nullopt;
  }
}

}  // namespace voxflow
