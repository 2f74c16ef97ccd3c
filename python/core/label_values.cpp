#include "core/label_values.h"

#include <stdexcept>
#include <string>
#include <vector>

#include "core/python_arguments.h"

namespace py = pybind11;

namespace voxflow::python {

py::list labelsToPython(const LabelTable& table) {
  py::list out;
  for (const Label& l : table.labels()) {
    py::dict d;
    d["value"] = l.value;
    d["name"] = l.name;
    d["color"] = py::make_tuple(l.color.r, l.color.g, l.color.b, l.color.a);
    d["visible"] = l.visible;
    d["terminology"] = l.terminology;
    d["layer"] = l.layer;
    out.append(d);
  }
  return out;
}

namespace {

std::uint32_t labelValue(py::handle v, const std::string& what) {
  const long long value = integerArgument(v, what);
  if (value < 0 || value > 0xFFFFFFFFll)
    throw py::value_error(what + " must be a voxel value in 0..4294967295, got " + std::to_string(value));
  return static_cast<std::uint32_t>(value);
}

}  // namespace

std::shared_ptr<const LabelTable> labelsFromPython(py::handle labels) {
  std::vector<Label> out;
  if (py::isinstance<py::dict>(labels)) {
    for (auto [k, v] : labels.cast<py::dict>()) {
      Label l;
      l.value = labelValue(k, "a label's value");
      if (!py::isinstance<py::str>(v))
        throw py::type_error("labels as a dict map values to names (str), got " + pythonRepr(v) + " for " +
                             std::to_string(l.value));
      l.name = v.cast<std::string>();
      l.color = LabelTable::defaultColor(l.value);
      out.push_back(std::move(l));
    }
  } else {
    if (py::isinstance<py::str>(labels) || !py::hasattr(labels, "__iter__"))
      throw py::type_error("labels must be a list of dicts {'value', 'name', 'color', ...} or a dict {value: name}, got " +
                           pythonTypeName(labels));
    std::size_t i = 0;
    for (auto entry : labels) {
      const std::string where = "labels[" + std::to_string(i++) + "]";
      if (!py::isinstance<py::dict>(entry))
        throw py::type_error(where + " must be a dict with 'value' and 'name', got " + pythonRepr(entry));
      auto d = entry.cast<py::dict>();
      for (auto [k, v] : d) {
        const std::string key = py::str(k);
        if (key != "value" && key != "name" && key != "color" && key != "visible" && key != "terminology" &&
            key != "layer")
          throw py::value_error(where + " has an unknown key '" + key +
                                "' (value, name, color, visible, terminology, layer)");
      }
      if (!d.contains("value") || !d.contains("name")) throw py::value_error(where + " needs 'value' and 'name'");
      Label l;
      l.value = labelValue(d["value"], where + "['value']");
      l.name = py::str(d["name"]);
      l.color = LabelTable::defaultColor(l.value);
      if (d.contains("color")) {
        py::object c = d["color"];
        if (py::isinstance<py::str>(c) || !py::hasattr(c, "__len__") || (py::len(c) != 3 && py::len(c) != 4))
          throw py::value_error(where + "['color'] must be (r, g, b) or (r, g, b, a) in 0..1, got " + pythonRepr(c));
        for (std::size_t a = 0; a < py::len(c); ++a)
          l.color[static_cast<int>(a)] =
              static_cast<float>(numberArgument(c[py::int_(a)], where + "['color'][" + std::to_string(a) + "]"));
        if (py::len(c) == 3) l.color.a = 1.0f;
      }
      if (d.contains("visible")) l.visible = py::bool_(d["visible"]);
      if (d.contains("terminology")) l.terminology = py::str(d["terminology"]);
      if (d.contains("layer")) l.layer = static_cast<int>(integerArgument(d["layer"], where + "['layer']"));
      out.push_back(std::move(l));
    }
  }
  try {
    return std::make_shared<const LabelTable>(std::move(out));
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("labels: ") + e.what());
  }
}

}  // namespace voxflow::python
