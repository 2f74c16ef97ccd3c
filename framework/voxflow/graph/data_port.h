#pragma once
// Ports for one data type T. Data travels as std::shared_ptr<const T>: an
// outport shares its result with every consumer, nobody copies it, and a
// result stays cached on its outport while its processor is valid.
//
// Any outport of the same data type name feeds a DataInport<T> (a typed
// outport or a generic relay), because the data is held type-erased in
// Outport and the type name was checked when the connection was made.
//
// Each data type names itself through DataTraits<T> (see ports/): the name
// checks connections, the colour marks the port in the editor.
#include <memory>
#include <typeinfo>

#include <glm/glm.hpp>

#include "voxflow/graph/port.h"

namespace voxflow {

template <class T>
struct DataTraits;  // static std::string_view name(); static glm::vec3 color();

template <class T>
class DataOutport : public Outport {
 public:
  explicit DataOutport(std::string name, std::string description = {})
      : Outport(std::move(name), std::move(description)) {}
  std::string_view dataType() const override { return DataTraits<T>::name(); }
  glm::vec3 dataColor() const override { return DataTraits<T>::color(); }
  const std::type_info* dataTypeInfo() const override { return &typeid(T); }
  std::size_t dataTypeSize() const override { return sizeof(T); }

  void setData(std::shared_ptr<const T> data) { setAnyData(std::move(data)); }
  std::shared_ptr<const T> data() const { return std::static_pointer_cast<const T>(anyData()); }
};

template <class T>
class DataInport : public Inport {
 public:
  explicit DataInport(std::string name, std::string description = {}, bool optional = false,
                      Kind kind = Kind::Single)
      : Inport(std::move(name), std::move(description), optional, kind) {}
  std::string_view dataType() const override { return DataTraits<T>::name(); }
  glm::vec3 dataColor() const override { return DataTraits<T>::color(); }
  const std::type_info* dataTypeInfo() const override { return &typeid(T); }
  std::size_t dataTypeSize() const override { return sizeof(T); }

  // The data of the first connection, or null.
  std::shared_ptr<const T> data() const {
    if (connections().empty()) return nullptr;
    return std::static_pointer_cast<const T>(connections().front()->anyData());
  }
  // The data of every connection, in connection order (null entries skipped).
  std::vector<std::shared_ptr<const T>> allData() const {
    std::vector<std::shared_ptr<const T>> out;
    for (auto* o : connections())
      if (auto d = std::static_pointer_cast<const T>(o->anyData())) out.push_back(d);
    return out;
  }
};

}  // namespace voxflow
