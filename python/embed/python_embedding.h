#pragma once
// Python inside the CLI and the editor (--python FILE.py): starts an
// interpreter, makes `import voxflow` find the package this program was built
// with, runs the file, and copies the processor classes it registered
// (voxflow.register) into the program's registry. The workspace then saves
// and loads those processors by type name like any other.
//
// Keep the object alive while networks with Python processors exist (destroy
// networks first): it owns the interpreter.
#include <filesystem>
#include <memory>

#include "voxflow/plugin/processor_registry.h"

namespace voxflow::python {

class Embedding {
 public:
  Embedding();  // starts the interpreter
  ~Embedding();
  Embedding(const Embedding&) = delete;
  Embedding& operator=(const Embedding&) = delete;

  // Runs `file` as __main__-like module code, then registers what it added.
  // Throws std::runtime_error naming the file and the Python error.
  void runFile(const std::filesystem::path& file, ProcessorRegistry& registry);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace voxflow::python
