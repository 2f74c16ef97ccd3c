#pragma once
// The graph: processors (owned, by unique id), connections between their
// ports, and property links. Every change to a graph goes through here, from
// the CLI, the workspace loader and the editor alike, and each is checked:
// a connection must join equal data types and must not close a cycle.
#include <deque>
#include <memory>
#include <optional>
#include <stdexcept>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "voxflow/graph/processor.h"
#include "voxflow/properties/property_link.h"

namespace voxflow {

// A refused change, with a message that names what was involved.
class NetworkError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Connection {
  Outport* from;
  Inport* to;
};

class Network {
 public:
  Network() = default;
  ~Network();
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  // Adds a processor under `id` (letters, digits, '_' and '-'); an empty id
  // picks one from the type ("raycaster", "raycaster2"). Throws NetworkError
  // for a taken or malformed id.
  Processor& add(std::unique_ptr<Processor> processor, std::string id = {});
  // Disconnects and unlinks it first; returns it (the caller may drop it).
  std::unique_ptr<Processor> remove(std::string_view id);
  Processor* find(std::string_view id) const;
  // Puts `replacement` where processor `id` is (same id, same place in the
  // order), moves its connections to the replacement's ports of the same
  // names and keeps its links. Returns what could not be moved, one message
  // per connection or link. Throws NetworkError for an unknown id.
  std::vector<std::string> replace(std::string_view id, std::unique_ptr<Processor> replacement);
  const std::vector<std::unique_ptr<Processor>>& processors() const { return processors_; }
  std::string uniqueId(std::string_view base) const;

  // Why `from` may not be connected to `to`, or nullopt. The message names
  // both ports and both types ("cannot connect source.volume (Volume) to
  // canvas.image (Image): the data types differ").
  std::optional<std::string> whyNotConnectable(const Outport& from, const Inport& to) const;
  // Throws NetworkError with that message. Replaces an existing connection
  // of a single inport.
  void connect(Outport& from, Inport& to);
  // By "processor.port" paths; throws NetworkError for unknown ends too.
  void connect(std::string_view fromPath, std::string_view toPath);
  // Makes many connections as connect() would one after another, but checks
  // for cycles once for all of them (O(V+E)) instead of once each, so that a
  // workspace of 50,000 processors loads in any order. Returns, per request,
  // why it was refused (nullopt: made); a request that would close a cycle
  // given the ones before it is refused with connect()'s message. Unlike
  // connect(), a single inport that is taken refuses instead of being
  // replaced (taken counts before cycles are checked).
  std::vector<std::optional<std::string>> connectAll(std::span<const Connection> requests);
  void disconnect(Outport& from, Inport& to);
  bool isConnected(const Outport& from, const Inport& to) const;
  // In processor order, then port order, then connection order.
  std::vector<Connection> connections() const;

  // Throws NetworkError for unknown properties, a link to itself, or types
  // that cannot be linked. Copies from -> to at once.
  void addLink(const PropertyLink& link);
  void removeLink(const PropertyLink& link);
  const std::vector<PropertyLink>& links() const { return links_; }

  Outport* findOutport(std::string_view path) const;  // "processor.port"
  Inport* findInport(std::string_view path) const;
  Property* findProperty(std::string_view path) const;  // "processor.property"
  Property* findProperty(const PropertyPath& path) const;

  // What drives the network's time step. A workspace may name properties
  // ("time": "select_0.current"); without that, the properties that offer
  // themselves as time (Property::timeOffer: TimeStepSelector.current,
  // MotionEdges.current; VolumeSource.timestep where neither exists) drive
  // it. Setting the time sets them all.
  void setTimeTargets(std::vector<PropertyPath> targets) { timeTargets_ = std::move(targets); }
  const std::vector<PropertyPath>& timeTargets() const { return timeTargets_; }
  std::vector<Property*> timeProperties() const;
  // Throws NetworkError when nothing drives time, or a target is not an int property.
  void setTime(int step);

  // Opaque state of the editor for the whole workspace (its layout of
  // panels), saved as the workspace's "editor" section; a processor's own
  // is Processor::editorData.
  nlohmann::json& editorData() { return editorData_; }
  const nlohmann::json& editorData() const { return editorData_; }

  // The composite processor this network is the inside of (null at the top).
  Processor* owner() const { return owner_; }
  void setOwner(Processor* owner) { owner_ = owner; }

  // The processors feeding `p` directly (through its inports).
  std::vector<Processor*> predecessors(const Processor& p) const;
  // Whether `to` can be reached from `from` by following connections downstream.
  bool isDownstream(const Processor& from, const Processor& to) const;

 private:
  friend class Processor;
  // Follows the links of a property that just changed.
  void propagateLinks(Property& changed);

  // whyNotConnectable without the cycle test.
  std::optional<std::string> whyNotConnectableIgnoringCycles(const Outport& from, const Inport& to) const;
  void attach(Outport& from, Inport& to);  // connect() after its checks

  struct IdHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  std::vector<std::unique_ptr<Processor>> processors_;
  // id -> processor, so that find() is O(1): a workspace's connections are
  // resolved by id, and a linear find made loading quadratic.
  std::unordered_map<std::string, Processor*, IdHash, std::equal_to<>> byId_;
  std::vector<PropertyLink> links_;
  // Property id -> indices into links_ of the links naming it at either
  // end, rebuilt after links_ changes: a change looks at its own links, not
  // at all of them.
  const std::unordered_multimap<std::string, std::size_t>& linkIndex();
  std::unordered_multimap<std::string, std::size_t> linkIndex_;
  bool linkIndexStale_ = true;
  // One wave of link propagation: every property a change reaches, and the
  // ones still to follow. See propagateLinks.
  struct LinkWave {
    std::unordered_set<const Property*> reached;
    std::deque<Property*> pending;
    bool draining = false;
  };
  LinkWave wave_;
  std::vector<PropertyPath> timeTargets_;
  nlohmann::json editorData_ = nlohmann::json::object();
  Processor* owner_ = nullptr;
};

// Splits "processor.port" at its first dot; nullopt without one.
std::optional<std::pair<std::string, std::string>> splitPath(std::string_view path);

}  // namespace voxflow
