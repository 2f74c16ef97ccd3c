#include "voxflow/gl/program.h"

#include <glm/gtc/type_ptr.hpp>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/shader.h"

namespace voxflow::gl {
namespace {

std::string linkLog(GLuint program) {
  GLint length = 0;
  glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetProgramInfoLog(program, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

Program Program::link(std::span<const Shader* const> shaders, std::string label) {
  Program p;
  p.label_ = std::move(label);
  const GLuint name = glCreateProgram();
  if (name == 0) throw Error("glCreateProgram failed: " + errorName(glGetError()));
  p.handle_.reset(name);
  for (const Shader* s : shaders) glAttachShader(name, s->id());
  glLinkProgram(name);
  // Detached, the shaders are freed when their owners delete them.
  for (const Shader* s : shaders) glDetachShader(name, s->id());
  GLint ok = GL_FALSE;
  glGetProgramiv(name, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE)
    throw ShaderError("linking " + (p.label_.empty() ? std::string("program") : p.label_) +
                      " failed:\n" + linkLog(name));
  return p;
}

GLint Program::uniformLocation(std::string_view name) const {
  if (auto it = locations_.find(name); it != locations_.end()) return it->second;
  const std::string key(name);
  const GLint location = glGetUniformLocation(id(), key.c_str());
  locations_.emplace(key, location);
  return location;
}

void Program::setUniform(std::string_view name, int v) const {
  glProgramUniform1i(id(), uniformLocation(name), v);
}
void Program::setUniform(std::string_view name, unsigned v) const {
  glProgramUniform1ui(id(), uniformLocation(name), v);
}
void Program::setUniform(std::string_view name, float v) const {
  glProgramUniform1f(id(), uniformLocation(name), v);
}
void Program::setUniform(std::string_view name, glm::vec2 v) const {
  glProgramUniform2fv(id(), uniformLocation(name), 1, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, glm::vec3 v) const {
  glProgramUniform3fv(id(), uniformLocation(name), 1, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, glm::vec4 v) const {
  glProgramUniform4fv(id(), uniformLocation(name), 1, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, glm::ivec2 v) const {
  glProgramUniform2iv(id(), uniformLocation(name), 1, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, glm::ivec3 v) const {
  glProgramUniform3iv(id(), uniformLocation(name), 1, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, const glm::mat3& v) const {
  glProgramUniformMatrix3fv(id(), uniformLocation(name), 1, GL_FALSE, glm::value_ptr(v));
}
void Program::setUniform(std::string_view name, const glm::mat4& v) const {
  glProgramUniformMatrix4fv(id(), uniformLocation(name), 1, GL_FALSE, glm::value_ptr(v));
}

}  // namespace voxflow::gl
