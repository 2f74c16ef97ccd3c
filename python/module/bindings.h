#pragma once
// The pieces of the module, one per concept; module.cpp calls them in order.
#include <filesystem>
#include <memory>
#include <optional>
#include <mutex>
#include <string>

#include <pybind11/pybind11.h>

#include "module/session.h"
#include "voxflow/animation/animation.h"
#include "voxflow/graph/network.h"

namespace voxflow::python {

// A network as Python holds it: with the session it evaluates in and the
// file it came from (empty for one built in Python).
struct VOXFLOW_PYTHON_LOCAL PyNetwork {
  std::shared_ptr<Session> session;
  std::unique_ptr<Network> network;
  std::filesystem::path path;
  // The workspace's "animation" section (ws.animation), saved with it.
  std::optional<animation::Animation> animation;
  // One render at a time: render(size=...) sets the canvas's size, evaluates
  // (without the GIL) and takes the image; two threads interleaving those
  // steps got each other's sizes.
  std::mutex renderMutex;
  PyNetwork(std::shared_ptr<Session> s) : session(std::move(s)), network(std::make_unique<Network>()) {}
  ~PyNetwork();
};

// One processor of a network, by id (looked up on each use, so a handle to
// a removed processor says so instead of dangling).
struct VOXFLOW_PYTHON_LOCAL ProcessorHandle {
  std::shared_ptr<PyNetwork> net;
  std::string id;
  Processor& get() const;
};

// The Python exception classes (voxflow.VoxflowError and its subclasses).
struct VOXFLOW_PYTHON_LOCAL Errors {
  pybind11::object voxflow, network, workspace, property, render, read;
  pybind11::object warning;  // voxflow.VoxflowWarning
};
const Errors& errors();

void bindErrors(pybind11::module_& m);
void bindData(pybind11::module_& m);
void bindReading(pybind11::module_& m, const std::shared_ptr<Session>& session);
void bindNetwork(pybind11::module_& m, const std::shared_ptr<Session>& session);
void bindProcessors(pybind11::module_& m, const std::shared_ptr<Session>& session);

// voxflow.register(cls): a new type, or a type registered again (replaced,
// its processors in open networks re-created, with a VoxflowWarning).
void registerPythonClass(Session& session, pybind11::handle cls);

[[noreturn]] void raise(const pybind11::object& type, const std::string& message);

}  // namespace voxflow::python
