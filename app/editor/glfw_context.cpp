#include "glfw_context.h"

#include <GLFW/glfw3.h>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/gl.h"

namespace voxflow::editor {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

}  // namespace

GlfwContext::GlfwContext(glm::ivec2 size, const std::string& title) : title_(title) {
  if (!glfwInit())
    throw gl::Unavailable("cannot initialise GLFW (" + lastGlfwError() +
                          "); is there a display? Run under xvfb-run without one");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  window_ = glfwCreateWindow(size.x, size.y, title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string why = lastGlfwError();
    glfwTerminate();
    throw gl::Unavailable("cannot open a window with an OpenGL 4.5 core context: " + why);
  }
  glfwMakeContextCurrent(window_);
  queryInfo();
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::makeCurrent() { glfwMakeContextCurrent(window_); }
void GlfwContext::doneCurrent() { glfwMakeContextCurrent(nullptr); }

void GlfwContext::setTitle(const std::string& title) {
  if (title == title_) return;
  title_ = title;
  glfwSetWindowTitle(window_, title.c_str());
}

glm::ivec2 GlfwContext::framebufferSize() const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  return {w, h};
}

}  // namespace voxflow::editor
