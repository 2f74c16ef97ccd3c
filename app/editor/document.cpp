#include "document.h"

#include "voxflow/composite/composite.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <map>

#include "snapshot.h"
#include "voxflow/properties/json_number.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"

namespace voxflow::editor {
namespace {

double now() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A position is two finite floats (json_number.h): "x": 1e300 is no position.
bool hasPosition(const Processor& p) {
  const auto& e = p.editorData();
  float v = 0.0f;
  return e.is_object() && e.contains("x") && e.contains("y") && !numberFromJson<float>(e["x"], v) &&
         !numberFromJson<float>(e["y"], v);
}

}  // namespace

void placeUnplacedProcessors(Network& net) {
  // Layer = longest path from a source, computed iteratively (a recursive
  // walk overflowed the stack on a 50,000-processor chain): a processor is
  // finished once all its predecessors are. The network refuses cycles; a
  // processor left unfinished anyway gets layer 0.
  std::map<const Processor*, int> depth;
  {
    std::map<const Processor*, std::size_t> waiting;
    std::vector<const Processor*> ready;
    for (const auto& p : net.processors()) {
      std::size_t n = 0;  // incoming connections, one decrement each below
      for (auto* in : p->inports()) n += in->connections().size();
      waiting[p.get()] = n;
      depth[p.get()] = 0;
      if (n == 0) ready.push_back(p.get());
    }
    while (!ready.empty()) {
      const Processor* p = ready.back();
      ready.pop_back();
      for (auto* out : p->outports())
        for (auto* in : out->connections()) {
          const Processor* q = in->owner();
          depth[q] = std::max(depth[q], depth[p] + 1);
          if (--waiting[q] == 0) ready.push_back(q);
        }
    }
  }
  auto depthOf = [&](const Processor& p) { return depth[&p]; };
  std::map<int, int> perLayer;
  float maxY = -1e9f;
  for (const auto& p : net.processors())
    if (hasPosition(*p)) maxY = std::max(maxY, p->editorData()["y"].get<float>());  // finite: hasPosition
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
  savedState_ = comparableState();
}

Document::~Document() = default;

void Document::adopt(std::unique_ptr<Network> network) {
  network_ = std::move(network);
  placeUnplacedProcessors(*network_);
  ++generation_;
  pending_ = false;
  undo_.reset(snapshot());
  savedState_ = comparableState();
  dirty_ = false;
}

std::string Document::comparableState() const {
  // The workspace as it would be saved, less the time step: playing or
  // stepping through time views the data, it does not edit the workspace.
  nlohmann::json state = parseJson(snapshot());
  std::map<std::string, std::vector<std::string>> timeIds;  // processor -> its properties that are the time
  const auto timeProps = network_->timeProperties();
  for (const auto& p : network_->processors())
    for (const Property* prop : p->properties())
      if (std::find(timeProps.begin(), timeProps.end(), prop) != timeProps.end()) timeIds[p->id()].push_back(prop->id());
  if (!timeIds.empty() && state.contains("processors"))
    for (auto& entry : state["processors"]) {
      auto it = timeIds.find(entry.value("id", std::string()));
      if (it == timeIds.end() || !entry.contains("properties")) continue;
      for (const auto& id : it->second) entry["properties"].erase(id);
      // A processor whose only changed property was the time writes none:
      // as saved at step 0, not as an empty object.
      if (entry["properties"].empty()) entry.erase("properties");
    }
  return state.dump();
}

void Document::refreshDirty() {
  dirty_ = savedState_.empty() || comparableState() != savedState_;
  lastRefresh_ = now();
}

bool Document::isDirty() const { return dirty_; }

std::string Document::title() const {
  std::string name = path_.empty() ? "untitled" : path_.filename().string();
  return name + (isDirty() ? "*" : "") + " - Voxflow editor";
}

void Document::reset() {
  path_.clear();
  animation_.reset();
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
  // The relays (CompositeInput/Output) have no place of their own yet: laid
  // out by layer like a hand-written workspace, not all at the origin.
  placeUnplacedProcessors(edited());
  ++generation_;
  log_.info("opened composite " + id + " (edit its inside; Up goes back)");
}

bool Document::leave() {
  if (editedPath_.empty()) return false;
  const std::string id = editedPath_.back();
  editedPath_.pop_back();
  ++generation_;
  log_.info("left composite " + id + ", up to " + (editedPath_.empty() ? std::string("the workspace") : editedPath_.back()));
  return true;
}

std::vector<Problem> Document::open(const std::filesystem::path& file) {
  // Not even a readable regular file: everything stays as it was.
  if (auto why = whyNotRegularFile(file, kMaxTextFileBytes))
    return {{file.string(), "cannot open the workspace file: " + *why}};
  auto loaded = loadWorkspace(file, registry_);
  path_ = std::filesystem::absolute(file).lexically_normal();
  animation_ = std::move(loaded.animation);  // before adopt(), which records the saved state
  adopt(std::move(loaded.network));
  return loaded.problems;
}

std::vector<Problem> Document::restore(const std::string& text, const std::filesystem::path& origin) {
  auto loaded = workspaceFromText(text, registry_);
  path_ = origin;
  animation_ = std::move(loaded.animation);  // before adopt(), which records the saved state
  adopt(std::move(loaded.network));
  savedState_.clear();  // restored work is unsaved
  dirty_ = true;
  return loaded.problems;
}

void Document::save(const std::filesystem::path& file) {
  commit();
  saveWorkspace(*network_, registry_, file, animation_ ? &*animation_ : nullptr);
  path_ = std::filesystem::absolute(file).lexically_normal();
  savedState_ = comparableState();
  dirty_ = false;
}

void Document::markChanged() {
  pending_ = true;
  lastChange_ = now();
}

double Document::secondsSinceChange() const { return now() - lastChange_; }

std::string Document::snapshot() const {
  return workspaceToText(*network_, registry_, SerializeContext{}, animation_ ? &*animation_ : nullptr);
}

bool Document::commit() {
  if (!pending_) return false;
  pending_ = false;
  const bool recorded = undo_.push(snapshot());
  refreshDirty();
  return recorded;
}

void Document::refreshDirtyWhilePending() {
  // A change not yet committed (a slider held, time playing): compared now
  // and then, so the mark follows without a snapshot every frame.
  if (pending_ && now() - lastRefresh_ > 0.25) refreshDirty();
}

void Document::setAnimation(std::optional<animation::Animation> animation) {
  animation_ = std::move(animation);
  markChanged();
}

void Document::restoreState(const std::string& state) {
  const nlohmann::json json = parseJson(state);
  const auto problems = applySnapshot(*network_, json, registry_, SerializeContext{});
  for (const auto& p : problems) log_.warning("restoring: " + p);
  // The animation is part of the state: undoing a key removes it.
  animation_.reset();
  if (auto it = json.find("animation"); it != json.end()) {
    std::vector<Problem> animationProblems;
    animation_ = animation::animationFromJson(*it, animationProblems);
    for (const auto& p : animationProblems) log_.warning("restoring the animation: " + p.toString());
  }
}

bool Document::undo() {
  commit();
  auto state = undo_.undo();
  if (!state) return false;
  restoreState(*state);
  refreshDirty();
  return true;
}

bool Document::redo() {
  commit();
  auto state = undo_.redo();
  if (!state) return false;
  restoreState(*state);
  refreshDirty();
  return true;
}

}  // namespace voxflow::editor
