#include "module/handle_help.h"

#include <nlohmann/json.hpp>
#include <pybind11/pybind11.h>

#include "core/json_python.h"
#include "core/property_values.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// A property value as Python shows it (shortest floats: 0.2, not 0.20000000298023224).
std::string valueText(const nlohmann::json& j, bool float32) {
  return py::repr(fromJson(j, float32)).cast<std::string>();
}

template <class Ports>
void portLines(std::string& out, const char* title, const Ports& ports) {
  out += std::string(title) + ":";
  if (ports.empty()) {
    out += " none\n";
    return;
  }
  out += "\n";
  for (const auto* p : ports) {
    out += "    " + p->name() + " (" + std::string(p->dataType()) + ")";
    if (!p->description().empty()) out += ": " + p->description();
    out += "\n";
  }
}

}  // namespace

std::string handleHelp(const Processor& p) {
  const auto& info = p.info();
  std::string out = info.displayName + " '" + p.id() + "' (type " + info.type + ", category " + info.category + ")\n";
  if (!info.description.empty()) out += "\n" + info.description + "\n";
  out += "\nStatus: " + p.status().toString() + "\n\n";
  portLines(out, "Inports", p.inports());
  portLines(out, "Outports", p.outports());
  out += "\nProperties (handle.NAME or handle['NAME'] reads and sets them):\n";
  if (p.properties().empty()) out += "    none\n";
  for (const Property* q : p.properties()) {
    const nlohmann::json d = q->describe();
    const bool f32 = holdsFloat32(*q);
    out += "    " + q->id() + " (" + std::string(q->typeName()) + ") = " + py::repr(propertyValue(*q)).cast<std::string>();
    if (!q->isDefault()) out += ", default " + valueText(d["default"], f32);
    out += "\n        " + q->displayName();
    if (d.contains("unit") && d["unit"].is_string() && !d["unit"].get<std::string>().empty())
      out += ", in " + d["unit"].get<std::string>();
    if (d.contains("min") && d.contains("max"))
      out += "; range " + valueText(d["min"], f32) + " .. " + valueText(d["max"], f32);
    if (d.contains("options")) {
      out += "; one of:";
      for (const auto& o : d["options"]) {
        out += " '" + o.value("id", "") + "'";
        const std::string label = o.value("label", "");
        if (!label.empty() && label != o.value("id", "")) out += " (" + label + ")";
      }
    }
    if (!q->description().empty()) out += "\n        " + q->description();
    if (d.contains("shown_when") && d["shown_when"].is_string())
      out += "\n        (applies when " + d["shown_when"].get<std::string>() + ")";
    out += "\n";
  }
  out +=
      "\nHandle: output(port) (evaluates what it needs), reset(property), describe(), status, error, run_count,\n"
      "inports, outports, properties; set_volume(...) for a VolumeInput. help(voxflow.ProcessorHandle) for all.\n";
  return out;
}

}  // namespace voxflow::python
