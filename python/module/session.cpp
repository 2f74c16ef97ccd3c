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

void Session::track(const std::shared_ptr<PyNetwork>& network) {
  std::erase_if(networks_, [](const auto& w) { return w.expired(); });
  networks_.push_back(network);
}

std::vector<std::shared_ptr<PyNetwork>> Session::openNetworks() {
  std::vector<std::shared_ptr<PyNetwork>> out;
  for (const auto& w : networks_)
    if (auto n = w.lock()) out.push_back(std::move(n));
  return out;
}

void Session::ensureContext() {
  if (context_) return;
  context_ = gl::createHeadlessContext();  // throws gl::Unavailable with the reasons
  textures_ = std::make_unique<gl::VolumeTextures>();
  textures_->setBudget(gl::VolumeTextures::configuredBudget());  // throws for a malformed setting
  context_->doneCurrent();
}

}  // namespace voxflow::python
