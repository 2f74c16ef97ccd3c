#pragma once
// An owned GL object name: the move-only core of every RAII wrapper here.
//
// A GL name belongs to the context it was made in, so a Handle must be
// destroyed while that context (or one sharing with it) is current. The
// owner of a context therefore owns the GL objects made in it and destroys
// them first. A Handle holding 0 owns nothing and deletes nothing.
#include <utility>

#include "voxflow/gl/gl.h"

namespace voxflow::gl {

// `Deleter` is a stateless callable taking the name, e.g.
// struct { void operator()(GLuint n) const { glDeleteTextures(1, &n); } }.
template <class Deleter>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint name) : name_(name) {}
  ~Handle() { reset(); }

  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& other) noexcept : name_(std::exchange(other.name_, 0)) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      name_ = std::exchange(other.name_, 0);
    }
    return *this;
  }

  GLuint get() const { return name_; }
  explicit operator bool() const { return name_ != 0; }

  void reset(GLuint name = 0) {
    if (name_ != 0) Deleter{}(name_);
    name_ = name;
  }

 private:
  GLuint name_ = 0;
};

}  // namespace voxflow::gl
