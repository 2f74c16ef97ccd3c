#include "document.h"

#include "voxflow/composite.h"

#include <chrono>
#include <functional>
#include <map>

#include "snapshot.h"

namespace voxflow::editor {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool hasPosition(const Processor& p) {
  const auto& e = p.editorData();
  return e.is_object() && e.contains("x") && e.contains("y") && e["x"].is_number() && e["y"].is_number();
}

}  // namespace

void placeUnplacedProcessors(Network& net) {
  std::map<const Processor*, int> depth;
  std::function<int(const Processor&)> depthOf = [&](const Processor& p) -> int {
    if (auto it = depth.find(&p); it != depth.end()) return it->second;
    depth[&p] = 0;  // guards against cycles (the network refuses them anyway)
    int d = 0;
    for (auto* pred : net.predecessors(p)) d = std::max(d, depthOf(*pred) + 1);
    return depth[&p] = d;
  };
  std::map<int, int> perLayer;
  float maxY = -1e9f;
  for (const auto& p : net.processors())
    if (hasPosition(*p)) maxY = std::max(maxY, p->editorData()["y"].get<float>());
  const float top = maxY > -1e9f ? maxY + 120.0f : 40.0f;
  for (const auto& p : net.processors()) {
    if (hasPosition(*p)) continue;
    const int d = depthOf(*p);
    const int column = perLayer[d]++;
    if (!p->editorData().is_object()) p->editorData() = nlohmann::json::object();
    p->editorData()["x"] = 40 + column * 210;
    p->editorData()["y"] = top + d * 110;
  }
}

Document::Document(const ProcessorRegistry& registry, Log& log)
    : registry_(registry), log_(log), network_(std::make_unique<Network>()) {
  undo_.reset(snapshot());
  savedId_ = undo_.currentId();
}

Document::~Document() = default;

void Document::adopt(std::unique_ptr<Network> network) {
  network_ = std::move(network);
  placeUnplacedProcessors(*network_);
  ++generation_;
  pending_ = false;
  undo_.reset(snapshot());
  savedId_ = undo_.currentId();
}

bool Document::isDirty() const { return pending_ || undo_.currentId() != savedId_; }

std::string Document::title() const {
  std::string name = path_.empty() ? "untitled" : path_.filename().string();
  return name + (isDirty() ? "*" : "") + " - Voxflow editor";
}

void Document::reset() {
  path_.clear();
  adopt(std::make_unique<Network>());
}

Network& Document::edited() {
  Network* net = network_.get();
  for (std::size_t i = 0; i < editedPath_.size(); ++i) {
    auto* c = dynamic_cast<Composite*>(net->find(editedPath_[i]));
    if (!c) {  // gone (undo, ungroup): back to the level that still exists
      editedPath_.resize(i);
      break;
    }
    net = &c->inner();
  }
  return *net;
}

void Document::enter(const std::string& id) {
  Processor* p = edited().find(id);
  if (!dynamic_cast<Composite*>(p))
    throw std::runtime_error(p ? id + " is a " + p->info().type +
                                     ": only a Composite is edited from inside (a C++ composite's inside is its code's)"
                               : "no processor '" + id + "' to open");
  editedPath_.push_back(id);
  ++generation_;
}

bool Document::leave() {
  if (editedPath_.empty()) return false;
  editedPath_.pop_back();
  ++generation_;
  return true;
}

std::vector<Problem> Document::open(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec))
    return {{file.string(), "cannot open the workspace file (does it exist?)"}};
  auto loaded = loadWorkspace(file, registry_);
  path_ = std::filesystem::absolute(file).lexically_normal();
  adopt(std::move(loaded.network));
  return loaded.problems;
}

std::vector<Problem> Document::restore(const std::string& text, const std::filesystem::path& origin) {
  auto loaded = workspaceFromText(text, registry_);
  path_ = origin;
  adopt(std::move(loaded.network));
  savedId_ = static_cast<std::size_t>(-1);  // restored work is unsaved
  return loaded.problems;
}

void Document::save(const std::filesystem::path& file) {
  commit();
  saveWorkspace(*network_, registry_, file);
  path_ = std::filesystem::absolute(file).lexically_normal();
  savedId_ = undo_.currentId();
}

void Document::markChanged() {
  pending_ = true;
  lastChange_ = now();
}

double Document::secondsSinceChange() const { return now() - lastChange_; }

std::string Document::snapshot() const { return workspaceToText(*network_, registry_, SerializeContext{}); }

bool Document::commit() {
  if (!pending_) return false;
  pending_ = false;
  return undo_.push(snapshot());
}

void Document::restoreState(const std::string& state) {
  const auto problems = applySnapshot(*network_, nlohmann::json::parse(state), registry_, SerializeContext{});
  for (const auto& p : problems) log_.warning("restoring: " + p);
}

bool Document::undo() {
  commit();
  auto state = undo_.undo();
  if (!state) return false;
  restoreState(*state);
  return true;
}

bool Document::redo() {
  commit();
  auto state = undo_.redo();
  if (!state) return false;
  restoreState(*state);
  return true;
}

}  // namespace voxflow::editor
