#include "embed/python_embedding.h"

#include <fstream>
#include <set>
#include <sstream>

#include <pybind11/embed.h>

#include "core/python_processor.h"

namespace py = pybind11;

namespace voxflow::python {
namespace {

// Where the voxflow package is: the build tree this program was built in,
// else the install tree next to the executable.
std::filesystem::path packageRoot() {
  std::error_code ec;
  const std::filesystem::path build = VOXFLOW_PYTHON_BUILD_DIR;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto installed = exe.parent_path().parent_path() / VOXFLOW_PYTHON_INSTALL_DIR;
    // An installed program uses its own package, a build-tree one the build's.
    if (std::filesystem::exists(installed / "voxflow", ec) && !std::filesystem::exists(exe.parent_path() / "../python", ec))
      return installed;
  }
  return build;
}

}  // namespace

struct Embedding::Impl {
  py::scoped_interpreter interpreter;
  std::set<std::string> registered;  // type names already copied into a registry
};

Embedding::Embedding() : impl_(std::make_unique<Impl>()) {
  py::module_::import("sys").attr("path").attr("insert")(0, packageRoot().string());
}

Embedding::~Embedding() = default;

void Embedding::runFile(const std::filesystem::path& file, ProcessorRegistry& registry) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(file.string() + ": cannot read the Python file");
  std::stringstream text;
  text << in.rdbuf();
  try {
    py::dict globals;
    globals["__name__"] = "__voxflow_plugin__";
    globals["__file__"] = file.string();
    globals["__builtins__"] = py::module_::import("builtins");
    py::module_::import("sys").attr("path").attr("insert")(1, file.parent_path().string());
    py::object code = py::module_::import("builtins").attr("compile")(text.str(), file.string(), "exec");
    py::module_::import("builtins").attr("exec")(code, globals);
    py::object classes = py::module_::import("voxflow._voxflow").attr("_registered_classes")();
    for (auto cls : classes) {
      auto type = PythonProcessorType::fromClass(cls);
      if (!impl_->registered.insert(type->info().type).second) continue;
      registry.setOrigin("python:" + file.filename().string(), std::filesystem::absolute(file));
      PythonProcessorType::registerInto(type, registry);
    }
  } catch (py::error_already_set& e) {
    throw std::runtime_error(file.string() + ": " + describePythonError(e));
  } catch (const py::builtin_exception& e) {
    throw std::runtime_error(file.string() + ": " + e.what());
  }
}

}  // namespace voxflow::python
