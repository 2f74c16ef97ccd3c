#pragma once
// What one Python process shares between its networks: the processor types
// (standard, plugins, VolumeInput, Python classes), the headless GL context
// (made on the first render) and the volumes' GPU copies. The module holds
// one, and every Network holds it too, so it outlives the last network and
// their GL objects are freed while the context still exists.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>

#include "core/python_processor.h"
#include "core/visibility.h"
#include "voxflow/graph/evaluation_context.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/module_registry.h"
#include "voxflow/plugin/processor_registry.h"

namespace voxflow::python {

struct PyNetwork;

// A processor type written in Python, as the registry knows it: the
// registry keeps `info` (a stable address) and makes processors of `type`,
// so registering the class again (a notebook re-running its cell) swaps
// `type` and updates `info` instead of being refused as a duplicate.
struct VOXFLOW_PYTHON_LOCAL PythonTypeSlot {
  ProcessorInfo info;
  std::shared_ptr<PythonProcessorType> type;
};

class VOXFLOW_PYTHON_LOCAL Session {
 public:
  Session();
  ~Session();

  ModuleRegistry modules;
  ProcessorRegistry& registry = modules.processors();
  PluginLoader plugins;
  // The Python classes registered so far, for programs that embed Python
  // (--python FILE) and copy them into their own registry.
  std::vector<pybind11::object> pythonClasses;
  // The Python types by name (see PythonTypeSlot).
  std::map<std::string, std::shared_ptr<PythonTypeSlot>, std::less<>> pythonTypes;

  // The networks Python holds (built or loaded), so that a Python type
  // registered again is re-created in them. Weak: a network lives as long
  // as Python holds it.
  void track(const std::shared_ptr<PyNetwork>& network);
  std::vector<std::shared_ptr<PyNetwork>> openNetworks();

  // Runs `work` with the GL context current on this thread (making it on
  // first use) and everything else locked out. Call without the GIL.
  template <class F>
  void withContext(bool needGl, F&& work) {
    std::lock_guard lock(mutex_);
    EvaluationContext ctx;
    if (needGl) ensureContext();
    if (context_) context_->makeCurrent();
    ctx.gl = context_.get();
    ctx.volumeTextures = context_ ? textures_.get() : nullptr;
    struct Done {
      gl::Context* c;
      ~Done() { if (c) c->doneCurrent(); }
    } done{context_.get()};
    work(ctx);
  }

 private:
  void ensureContext();
  std::vector<std::weak_ptr<PyNetwork>> networks_;
  std::mutex mutex_;
  // Declared before the textures: they are freed first, with it current.
  std::unique_ptr<gl::Context> context_;
  std::unique_ptr<gl::VolumeTextures> textures_;
};

}  // namespace voxflow::python
