#pragma once
// JSON forms of GLM vectors and matrices: plain arrays ([x, y, z]), so
// workspaces stay readable and hand-editable. Reading is strict
// (json_number.h): a component that does not fit the vector's type is an
// error, not a wrapped, truncated or infinite value.
#include <nlohmann/json.hpp>
#include <glm/glm.hpp>

#include "voxflow/properties/json_number.h"
#include "voxflow/properties/shortest_float.h"

namespace glm {

template <length_t L, typename T, qualifier Q>
void to_json(nlohmann::json& j, const vec<L, T, Q>& v) {
  j = nlohmann::json::array();
  for (length_t i = 0; i < L; ++i) j.push_back(voxflow::jsonNumber(v[i]));
}

template <length_t L, typename T, qualifier Q>
void from_json(const nlohmann::json& j, vec<L, T, Q>& v) {
  if (!j.is_array() || j.size() != static_cast<std::size_t>(L))
    throw nlohmann::json::type_error::create(302, "expected an array of " + std::to_string(L) + " numbers", &j);
  vec<L, T, Q> read;
  for (length_t i = 0; i < L; ++i) {
    if (auto err = voxflow::numberFromJson<T>(j[i], read[i]))
      throw nlohmann::json::type_error::create(302, "element " + std::to_string(i) + ": " + *err, &j);
  }
  v = read;
}

}  // namespace glm
