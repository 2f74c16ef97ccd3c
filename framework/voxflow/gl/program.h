#pragma once
// A linked shader program, with uniform setters by name.
//
// Setters use glProgramUniform*, so the program need not be in use. A name
// the program does not have (misspelt, or removed by the compiler because it
// is unused) is ignored, as GL does; hasUniform() tells the two cases apart
// from a correct one. Locations are looked up once per name and cached.
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

#include <glm/glm.hpp>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Shader;

class Program {
 public:
  Program() = default;  // owns nothing

  // Links `shaders` (which may be destroyed afterwards). `label` names the
  // program in errors, e.g. "edges/edges.vert + edges/edges.frag". Throws
  // gl::ShaderError "linking <label> failed:\n<driver's log>".
  static Program link(std::span<const Shader* const> shaders, std::string label = {});
  static Program link(std::initializer_list<const Shader*> shaders, std::string label = {}) {
    return link(std::span<const Shader* const>(shaders.begin(), shaders.size()), std::move(label));
  }

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }
  const std::string& label() const { return label_; }

  void use() const { glUseProgram(id()); }

  // -1 when the program has no active uniform `name`.
  GLint uniformLocation(std::string_view name) const;
  bool hasUniform(std::string_view name) const { return uniformLocation(name) >= 0; }

  void setUniform(std::string_view name, int v) const;
  void setUniform(std::string_view name, unsigned v) const;
  void setUniform(std::string_view name, float v) const;
  // So that setUniform("x", 0.5) works; GLSL float is single precision.
  void setUniform(std::string_view name, double v) const {
    setUniform(name, static_cast<float>(v));
  }
  void setUniform(std::string_view name, glm::vec2 v) const;
  void setUniform(std::string_view name, glm::vec3 v) const;
  void setUniform(std::string_view name, glm::vec4 v) const;
  void setUniform(std::string_view name, glm::ivec2 v) const;
  void setUniform(std::string_view name, glm::ivec3 v) const;
  void setUniform(std::string_view name, const glm::mat3& v) const;
  void setUniform(std::string_view name, const glm::mat4& v) const;
  // A sampler uniform reads the texture bound to `unit` (Texture::bind(unit)).
  void setSampler(std::string_view name, int unit) const { setUniform(name, unit); }

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteProgram(n); }
  };
  // Heterogeneous lookup, so that a string_view finds a std::string key.
  struct StringHash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  Handle<Deleter> handle_;
  std::string label_;
  mutable std::unordered_map<std::string, GLint, StringHash, std::equal_to<>> locations_;
};

}  // namespace voxflow::gl
