#include "voxflow/gl/shader.h"

#include <regex>
#include <vector>

#include "voxflow/gl/errors.h"

namespace voxflow::gl {
namespace {

std::string fileName(const std::string& number, std::span<const std::string> names) {
  if (number.size() > 6) return number;  // not one of ours (and stoul could overflow)
  const unsigned long i = std::stoul(number);
  return i < names.size() ? names[i] : number;
}

std::string lowercase(std::string s) {
  for (char& c : s) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
  return s;
}

std::string mapLine(const std::string& line, std::span<const std::string> names) {
  // Mesa: "S:L(C): message"
  static const std::regex mesa(R"(^(\d+):(\d+)\((\d+)\): (.*)$)");
  // NVIDIA: "S(L) : message"
  static const std::regex nvidia(R"(^(\d+)\((\d+)\) : (.*)$)");
  // AMD, Intel on Windows, glslang: "ERROR: S:L: message"
  static const std::regex amd(R"(^(ERROR|WARNING): (\d+):(\d+): (.*)$)");
  std::smatch m;
  if (std::regex_match(line, m, mesa))
    return fileName(m[1], names) + ":" + m[2].str() + ":" + m[3].str() + ": " + m[4].str();
  if (std::regex_match(line, m, nvidia))
    return fileName(m[1], names) + ":" + m[2].str() + ": " + m[3].str();
  if (std::regex_match(line, m, amd))
    return fileName(m[2], names) + ":" + m[3].str() + ": " + lowercase(m[1]) + ": " + m[4].str();
  return line;
}

std::string infoLog(GLuint shader) {
  GLint length = 0;
  glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 0 ? length : 0), '\0');
  if (length > 0) glGetShaderInfoLog(shader, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}

}  // namespace

std::string mapShaderLog(std::string_view log, std::span<const std::string> fileNames) {
  std::string out;
  std::size_t start = 0;
  while (start < log.size()) {
    std::size_t end = log.find('\n', start);
    if (end == std::string_view::npos) end = log.size();
    std::string line(log.substr(start, end - start));
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (!out.empty()) out += '\n';
    out += mapLine(line, fileNames);
    start = end + 1;
  }
  return out;
}

std::string_view Shader::stageName(GLenum stage) {
  switch (stage) {
    case GL_VERTEX_SHADER: return "vertex";
    case GL_FRAGMENT_SHADER: return "fragment";
    case GL_GEOMETRY_SHADER: return "geometry";
    case GL_TESS_CONTROL_SHADER: return "tessellation control";
    case GL_TESS_EVALUATION_SHADER: return "tessellation evaluation";
    case GL_COMPUTE_SHADER: return "compute";
  }
  return "unknown";
}

Shader Shader::compile(GLenum stage, std::string_view source,
                       std::span<const std::string> fileNames) {
  Shader s;
  s.stage_ = stage;
  const GLuint name = glCreateShader(stage);
  if (name == 0) throw Error("glCreateShader failed: " + errorName(glGetError()));
  s.handle_.reset(name);
  const GLchar* text = source.data();
  const auto length = static_cast<GLint>(source.size());
  glShaderSource(name, 1, &text, &length);
  glCompileShader(name);
  GLint ok = GL_FALSE;
  glGetShaderiv(name, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    std::string what = "compiling " + std::string(stageName(stage)) + " shader";
    if (!fileNames.empty()) what += " " + fileNames[0];
    throw ShaderError(what + " failed:\n" + mapShaderLog(infoLog(name), fileNames));
  }
  return s;
}

}  // namespace voxflow::gl
