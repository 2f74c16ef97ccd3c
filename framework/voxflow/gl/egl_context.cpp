#include "voxflow/gl/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "voxflow/gl/errors.h"
#include "voxflow/gl/gl.h"

namespace voxflow::gl {
namespace {

std::string eglErrorName(EGLint e) {
  switch (e) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_CURRENT_SURFACE: return "EGL_BAD_CURRENT_SURFACE";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_NATIVE_PIXMAP: return "EGL_BAD_NATIVE_PIXMAP";
    case EGL_BAD_NATIVE_WINDOW: return "EGL_BAD_NATIVE_WINDOW";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    case EGL_CONTEXT_LOST: return "EGL_CONTEXT_LOST";
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "EGL error 0x%04X", static_cast<unsigned>(e));
  return buf;
}

// "eglInitialize failed (EGL_NOT_INITIALIZED)"
std::string failed(const char* call) {
  return std::string(call) + " failed (" + eglErrorName(eglGetError()) + ")";
}

bool hasExtension(const char* list, const char* name) {
  if (list == nullptr) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)) != nullptr; p += n) {
    const bool startOk = p == list || p[-1] == ' ';
    const bool endOk = p[n] == ' ' || p[n] == '\0';
    if (startOk && endOk) return true;
  }
  return false;
}

bool debugRequested() {
  const char* v = std::getenv("VOXFLOW_GL_DEBUG");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

void APIENTRY printDebugMessage(GLenum /*source*/, GLenum type, GLuint /*id*/, GLenum severity,
                                  GLsizei /*length*/, const GLchar* message,
                                  const void* /*user*/) {
  if (severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  const char* kind = type == GL_DEBUG_TYPE_ERROR ? "error" : "message";
  std::fprintf(stderr, "voxflow: GL %s: %s\n", kind, message);
}

class EglContext final : public Context {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}

  // The display is not terminated: EGL displays are process-wide (the same
  // platform and device always give the same EGLDisplay), so eglTerminate
  // would also destroy every other context made on it. Keeping it
  // initialised costs nothing; EGL releases it at exit.
  ~EglContext() override {
    if (eglGetCurrentContext() == context_) doneCurrent();
    eglDestroyContext(display_, context_);
  }

  void makeCurrent() override {
    // The bound API is per thread, and this may be a new thread.
    eglBindAPI(EGL_OPENGL_API);
    if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
      throw Unavailable("making the OpenGL context current: " + failed("eglMakeCurrent"));
  }

  void doneCurrent() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }

  void init() {
    makeCurrent();
    queryInfo();
    GLint major = 0, minor = 0;
    glGetIntegerv(GL_MAJOR_VERSION, &major);
    glGetIntegerv(GL_MINOR_VERSION, &minor);
    if (major * 10 + minor < 45)
      throw Unavailable("no OpenGL 4.5 context: the driver made OpenGL " + info().version);
    if (debugRequested()) {
      glEnable(GL_DEBUG_OUTPUT);
      glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
      glDebugMessageCallback(printDebugMessage, nullptr);
    }
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

// Makes a 4.5 core context on `display`, or returns nullptr and says why in
// `why`.
std::unique_ptr<EglContext> tryDisplay(EGLDisplay display, std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why = failed("eglGetPlatformDisplayEXT");
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why = failed("eglInitialize");
    return nullptr;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  // Rendering with no surface at all, only into framebuffer objects.
  if (!hasExtension(extensions, "EGL_KHR_surfaceless_context")) {
    why = "the display lacks EGL_KHR_surfaceless_context";
    return nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why = failed("eglBindAPI(EGL_OPENGL_API)") + ": the EGL driver has no desktop OpenGL";
    return nullptr;
  }
  EGLConfig config = EGL_NO_CONFIG_KHR;
  if (!hasExtension(extensions, "EGL_KHR_no_config_context")) {
    // With no surface any config does; EGL_SURFACE_TYPE 0 matches all of them
    // (the default, EGL_WINDOW_BIT, would match none on a surfaceless display).
    const EGLint attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLint count = 0;
    if (!eglChooseConfig(display, attribs, &config, 1, &count) || count == 0) {
      why = "no EGL config renders OpenGL";
      return nullptr;
    }
  }
  const bool debug = debugRequested();
  const EGLint attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 4,
                            EGL_CONTEXT_MINOR_VERSION, 5,
                            EGL_CONTEXT_OPENGL_PROFILE_MASK, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                            EGL_CONTEXT_OPENGL_DEBUG, debug ? EGL_TRUE : EGL_FALSE,
                            EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, attribs);
  if (context == EGL_NO_CONTEXT) {
    const EGLint error = eglGetError();
    why = "eglCreateContext(OpenGL 4.5 core) failed (" + eglErrorName(error) + ")";
    if (error == EGL_BAD_MATCH) why += ": the driver offers no OpenGL 4.5 core profile";
    return nullptr;
  }
  auto result = std::make_unique<EglContext>(display, context);
  try {
    result->init();
  } catch (const Unavailable& e) {
    why = e.what();
    return nullptr;
  }
  return result;
}

}  // namespace

std::unique_ptr<Context> createHeadlessContext() {
  std::vector<std::string> attempts;  // "platform: why it failed"
  // Platform extensions are client extensions, queried without a display.
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  auto getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (client == nullptr || getPlatformDisplay == nullptr) {
    attempts.push_back("EGL has no platform extensions (" + eglErrorName(eglGetError()) +
                       "), so no EGL driver was found");
  } else {
    std::string why;
    if (hasExtension(client, "EGL_MESA_platform_surfaceless")) {
      EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (auto c = tryDisplay(d, why)) return c;
      attempts.push_back("surfaceless platform: " + why);
    } else {
      attempts.push_back("surfaceless platform: EGL_MESA_platform_surfaceless not offered");
    }
    auto queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (hasExtension(client, "EGL_EXT_platform_device") && queryDevices != nullptr) {
      EGLDeviceEXT devices[16];
      EGLint count = 0;
      if (!queryDevices(16, devices, &count)) {
        attempts.push_back("device platform: " + failed("eglQueryDevicesEXT"));
      } else if (count == 0) {
        attempts.push_back("device platform: no EGL devices");
      }
      for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (auto c = tryDisplay(d, why)) return c;
        attempts.push_back("device " + std::to_string(i) + ": " + why);
      }
    } else {
      attempts.push_back("device platform: EGL_EXT_platform_device not offered");
    }
  }
  std::string message = "no OpenGL 4.5 context: ";
  for (std::size_t i = 0; i < attempts.size(); ++i) message += (i ? "; " : "") + attempts[i];
  message +=
      ". Install Mesa's EGL and GL drivers (Debian/Ubuntu: libegl-mesa0 libgl1-mesa-dri; they "
      "render on the CPU with llvmpipe when there is no GPU), or a GPU driver that provides EGL";
  throw Unavailable(message);
}

}  // namespace voxflow::gl
