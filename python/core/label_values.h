#pragma once
// A label map's table (voxflow/data/label_table.h) as Python sees it: a list
// of dicts {"value", "name", "color" (r, g, b, a in 0..1), "visible",
// "terminology", "layer"}, sorted by layer, then value, and back.
#include <memory>

#include <pybind11/pybind11.h>

#include "voxflow/data/label_table.h"

namespace voxflow::python {

pybind11::list labelsToPython(const LabelTable& table);
// From such a list ("value" and "name" required; a missing colour is
// LabelTable::defaultColor, visible defaults to True), or a dict
// {value: name}. Throws pybind11::type_error / value_error naming the entry.
std::shared_ptr<const LabelTable> labelsFromPython(pybind11::handle labels);

}  // namespace voxflow::python
