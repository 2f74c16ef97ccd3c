#pragma once
// A headless OpenGL 4.5 core context through EGL, for the CLI, the tests and
// anything else that renders without a window (the editor uses GLFW instead).
//
// It needs no display server: it tries EGL_MESA_platform_surfaceless first
// (Mesa: the GPU's driver, or llvmpipe on the CPU where there is no GPU),
// then each device of EGL_EXT_platform_device (also NVIDIA's driver). There
// are no surfaces; render into framebuffer objects (gl::RenderTarget).
// eglGetDisplay(EGL_DEFAULT_DISPLAY) is not used: without X or Wayland it
// gives no display.
//
// Setting VOXFLOW_GL_DEBUG=1 makes a debug context that prints the driver's
// error and performance messages to stderr.
#include <memory>

#include "voxflow/gl/context.h"

namespace voxflow::gl {

// Makes a context and leaves it current on the calling thread. Throws
// gl::Unavailable saying what each platform answered and what to install.
std::unique_ptr<Context> createHeadlessContext();

}  // namespace voxflow::gl
