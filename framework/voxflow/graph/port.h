#pragma once
// The connection points of processors. An Outport holds its processor's
// latest result; an Inport reads from the outport(s) connected to it.
// Connections are made only through Network::connect, which checks that
// both ends carry the same data type; ports keep the resulting links so the
// evaluator can walk the graph without a lookup.
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include <glm/glm.hpp>

namespace voxflow {

class Processor;
class Inport;

class Port {
 public:
  Port(std::string name, std::string description) : name_(std::move(name)), description_(std::move(description)) {}
  virtual ~Port() = default;
  Port(const Port&) = delete;
  Port& operator=(const Port&) = delete;

  const std::string& name() const { return name_; }
  const std::string& description() const { return description_; }
  Processor* owner() const { return owner_; }
  // The data type's stable name ("Volume", "Image"): equal names connect.
  // Names, not typeid, so that types match across plugin libraries.
  virtual std::string_view dataType() const = 0;
  // The colour of the data type, for the editor.
  virtual glm::vec3 dataColor() const { return glm::vec3(0.7f); }
  // The C++ type behind dataType() and its size, for typed ports (a
  // composite's relay has none): what tells two structs that two plugins
  // named alike apart (ModuleRegistry registers every port's type with its
  // module, and PortKindRegistry refuses a clash naming both modules).
  virtual const std::type_info* dataTypeInfo() const { return nullptr; }
  virtual std::size_t dataTypeSize() const { return 0; }
  // "raycaster.image"
  std::string path() const;

 private:
  friend class Processor;
  std::string name_;
  std::string description_;
  Processor* owner_ = nullptr;
};

// An outport holds its latest result type-erased, so that generic ports (a
// composite's relays, a missing processor's placeholders) carry any data
// type; DataOutport<T> gives typed access. Every change of the held data
// (a different object, or none) counts up `version()`: that is how an inport
// knows whether what it reads changed since its processor last ran.
class Outport : public Port {
 public:
  using Port::Port;
  const std::vector<Inport*>& connections() const { return connections_; }
  bool hasData() const { return data_ != nullptr; }
  void clearData() { setAnyData(nullptr); }
  const std::shared_ptr<const void>& anyData() const { return data_; }
  // Setting the object it already holds is no change: consumers stay valid.
  void setAnyData(std::shared_ptr<const void> data) {
    if (data == data_) return;
    data_ = std::move(data);
    ++version_;
  }
  std::uint64_t version() const { return version_; }

  // For image ports: the pixel size the consumers ask for (the largest
  // request of the connected inports), set by the evaluator from the sinks
  // upstream. (0,0) when nobody asks.
  glm::ivec2 requestedSize() const { return requestedSize_; }

 private:
  friend class Network;
  friend class Evaluator;
  std::vector<Inport*> connections_;
  glm::ivec2 requestedSize_{0, 0};
  std::shared_ptr<const void> data_;
  std::uint64_t version_ = 0;
};

class Inport : public Port {
 public:
  enum class Kind { Single, Multi };
  // An optional inport may stay unconnected; a Multi inport takes any number
  // of connections (a mosaic of images), in the order they were made.
  Inport(std::string name, std::string description, bool optional = false, Kind kind = Kind::Single)
      : Port(std::move(name), std::move(description)), optional_(optional), kind_(kind) {}

  bool isOptional() const { return optional_; }
  bool isMulti() const { return kind_ == Kind::Multi; }
  const std::vector<Outport*>& connections() const { return connections_; }
  bool isConnected() const { return !connections_.empty(); }
  // Connected, and every connected outport holds data.
  bool hasData() const;
  // Whether what this inport reads changed since its processor last ran:
  // another connection, or new data on one (Processor::run marks it seen).
  bool hasChanged() const;
  void markSeen();

  // For image inports: the pixel size this consumer wants (see
  // Processor::updateRequestedSizes).
  glm::ivec2 requestedSize() const { return requestedSize_; }
  void setRequestedSize(glm::ivec2 size) { requestedSize_ = size; }

 private:
  friend class Network;
  glm::ivec2 requestedSize_{0, 0};
  bool optional_;
  Kind kind_;
  std::vector<Outport*> connections_;
  struct Seen {
    const Outport* from;
    std::uint64_t version;
    bool operator==(const Seen&) const = default;
  };
  std::vector<Seen> seen_;
  bool everSeen_ = false;
};

}  // namespace voxflow
