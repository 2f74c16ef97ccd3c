#include "core/json_python.h"

#include <cmath>
#include <string>

namespace py = pybind11;

namespace voxflow::python {

nlohmann::json toJson(py::handle value) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) return value.cast<long long>();
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::hasattr(value, "to_json")) return toJson(value.attr("to_json")());
  if (py::isinstance<py::dict>(value)) {
    nlohmann::json out = nlohmann::json::object();
    for (auto [k, v] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error("dictionary keys must be strings, got " + std::string(py::str(py::type::of(k).attr("__name__"))));
      out[k.cast<std::string>()] = toJson(v);
    }
    return out;
  }
  // numpy arrays and scalars: through their plain Python form (tolist/item).
  if (py::hasattr(value, "tolist") && py::hasattr(value, "dtype")) return toJson(value.attr("tolist")());
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    nlohmann::json out = nlohmann::json::array();
    for (auto v : value) out.push_back(toJson(v));
    return out;
  }
  throw py::type_error("cannot use a " + std::string(py::str(py::type::of(value).attr("__name__"))) +
                       " as a property value (use numbers, strings, lists, dicts or voxflow types)");
}

py::object fromJson(const nlohmann::json& value, bool float32) {
  switch (value.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(value.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(value.get<long long>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(value.get<unsigned long long>());
    case nlohmann::json::value_t::number_float: {
      const double d = value.get<double>();
      const float f = static_cast<float>(d);
      // Only a value the property could hold: a double that is no float32 stays as it is.
      if (float32 && std::isfinite(d) && static_cast<double>(f) == d) return py::float_(shortestDouble(f));
      return py::float_(d);
    }
    case nlohmann::json::value_t::string: return py::str(value.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const auto& v : value) out.append(fromJson(v, float32));
      return out;
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (const auto& [k, v] : value.items()) out[py::str(k)] = fromJson(v, float32);
      return out;
    }
    default: return py::none();
  }
}

}  // namespace voxflow::python
