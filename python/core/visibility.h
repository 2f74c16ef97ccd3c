#pragma once
// Classes holding pybind11 objects are marked hidden like pybind11's own
// types (which it compiles hidden): they never leave the module or program
// they are linked into, and GCC warns about a visible class with hidden fields.
#define VOXFLOW_PYTHON_LOCAL __attribute__((visibility("hidden")))
