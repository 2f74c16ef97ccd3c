#pragma once
// A float written to JSON (or handed to Python) as the shortest decimal that
// reads back as the same float. nlohmann widens a float to double as it is:
// 0.2f becomes 0.20000000298023224, so saved workspaces fill with such
// numbers and a Python user comparing with 0.2 sees a difference that is
// not there. The double returned here prints as "0.2" and converts back to
// exactly the same float, so nothing is lost either way.
#include <charconv>
#include <cmath>
#include <type_traits>

namespace voxflow {

inline double shortestDouble(float f) {
  if (!std::isfinite(f)) return static_cast<double>(f);
  char text[32];
  const auto end = std::to_chars(text, text + sizeof text, f).ptr;  // shortest round-trip form
  double out = static_cast<double>(f);
  std::from_chars(text, end, out);
  return out;
}

// The JSON value of a number: floats through shortestDouble, the rest as they are.
template <class T>
auto jsonNumber(T v) {
  if constexpr (std::is_same_v<T, float>) return shortestDouble(v);
  else return v;
}

}  // namespace voxflow
