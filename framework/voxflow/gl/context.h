#pragma once
// An OpenGL 4.5 core context, independent of who made it: a headless EGL
// context for the CLI and tests (createHeadlessContext, egl_context.h) or a
// window's context in the editor.
//
// GL state is per thread: a context is current on at most one thread at a
// time, and every GL call, including the destruction of GL objects, acts on
// the context current on the calling thread. Whoever owns a Context also owns
// the GL objects made in it (textures, the VolumeTextures cache) and destroys
// them before the context, with the context current.
#include <string>

namespace voxflow::gl {

// What the driver reports, queried once when the context is made.
struct ContextInfo {
  std::string vendor;       // GL_VENDOR, e.g. "Mesa"
  std::string renderer;     // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"
  std::string version;      // GL_VERSION, e.g. "4.5 (Core Profile) Mesa 22.3.6"
  std::string glslVersion;  // GL_SHADING_LANGUAGE_VERSION
  int maxTextureSize = 0;   // GL_MAX_TEXTURE_SIZE: largest 2D texture side
  int max3DTextureSize = 0; // GL_MAX_3D_TEXTURE_SIZE: largest volume side
  int maxRenderbufferSize = 0;  // GL_MAX_RENDERBUFFER_SIZE
  int maxViewportSide = 0;      // the smaller of GL_MAX_VIEWPORT_DIMS
  // The largest image side that can be rendered: the smallest of the three
  // 2D limits above (image_size_limit.h).
  int maxImageSide() const;
};

class Context {
 public:
  virtual ~Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // Makes this context current on the calling thread (it must not be current
  // on another one). Throws gl::Unavailable when the platform refuses.
  virtual void makeCurrent() = 0;
  // Makes no context current on the calling thread, so that another thread
  // may make this one current.
  virtual void doneCurrent() = 0;

  const ContextInfo& info() const { return info_; }
  // "llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Core Profile) Mesa 22.3.6":
  // for logs, --version output and bug reports.
  std::string description() const;
  int maxTexture3DSize() const { return info_.max3DTextureSize; }

 protected:
  Context() = default;
  // Fills info() from the GL; the derived class calls it once, while current.
  void queryInfo();

 private:
  ContextInfo info_;
};

}  // namespace voxflow::gl
