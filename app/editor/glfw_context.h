#pragma once
// The editor's window and its OpenGL 4.5 core context, as a gl::Context so
// that processors render in it exactly as they do in the CLI's headless EGL
// context. One window, one context, current on the main thread throughout.
#include <string>

#include <glm/glm.hpp>

#include "voxflow/gl/context.h"

struct GLFWwindow;

namespace voxflow::editor {

class GlfwContext : public gl::Context {
 public:
  // Initialises GLFW and opens a window. Throws gl::Unavailable with the
  // reason (no display, no OpenGL 4.5) when that is impossible.
  GlfwContext(glm::ivec2 size, const std::string& title);
  ~GlfwContext() override;

  void makeCurrent() override;
  void doneCurrent() override;

  GLFWwindow* window() const { return window_; }
  void setTitle(const std::string& title);
  glm::ivec2 framebufferSize() const;

 private:
  GLFWwindow* window_ = nullptr;
  std::string title_;
};

}  // namespace voxflow::editor
