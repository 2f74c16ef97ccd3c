#pragma once
// Ports for one data type T. Data travels as std::shared_ptr<const T>: an
// outport shares its result with every consumer, nobody copies it, and a
// result stays cached on its outport while its processor is valid.
//
// Each data type names itself through DataTraits<T> (see ports/): the name
// checks connections, the colour marks the port in the editor.
#include <memory>

#include <glm/glm.hpp>

#include "voxflow/port.h"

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
  bool hasData() const override { return data_ != nullptr; }
  void clearData() override { data_.reset(); }

  void setData(std::shared_ptr<const T> data) { data_ = std::move(data); }
  const std::shared_ptr<const T>& data() const { return data_; }

 private:
  std::shared_ptr<const T> data_;
};

template <class T>
class DataInport : public Inport {
 public:
  explicit DataInport(std::string name, std::string description = {}, bool optional = false,
                      Kind kind = Kind::Single)
      : Inport(std::move(name), std::move(description), optional, kind) {}
  std::string_view dataType() const override { return DataTraits<T>::name(); }
  glm::vec3 dataColor() const override { return DataTraits<T>::color(); }

  // The data of the first connection, or null.
  std::shared_ptr<const T> data() const {
    if (connections().empty()) return nullptr;
    return static_cast<const DataOutport<T>*>(connections().front())->data();
  }
  // The data of every connection, in connection order (null entries skipped).
  std::vector<std::shared_ptr<const T>> allData() const {
    std::vector<std::shared_ptr<const T>> out;
    for (auto* o : connections())
      if (auto d = static_cast<const DataOutport<T>*>(o)->data()) out.push_back(d);
    return out;
  }
};

}  // namespace voxflow
