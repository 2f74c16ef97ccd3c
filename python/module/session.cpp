#include "module/session.h"

#include "core/volume_input.h"
#include "standard_modules.h"
#include "voxflow/gl/egl_context.h"

namespace voxflow::python {

Session::Session() {
  registerStandardModules(plugins, modules);
  registry.setOrigin("python");
  registry.add<VolumeInput>();
}

Session::~Session() {
  if (context_) {
    context_->makeCurrent();
    textures_.reset();
    context_.reset();
  }
  // At interpreter exit the classes may outlive Python; never touch them then.
  if (!Py_IsInitialized())
    for (auto& c : pythonClasses) c.release();
}

void Session::ensureContext() {
  if (context_) return;
  context_ = gl::createHeadlessContext();  // throws gl::Unavailable with the reasons
  textures_ = std::make_unique<gl::VolumeTextures>();
  textures_->setBudget(gl::VolumeTextures::configuredBudget());  // throws for a malformed setting
  context_->doneCurrent();
}

}  // namespace voxflow::python
