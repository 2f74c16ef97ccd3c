#pragma once
// A framebuffer object: the set of textures and renderbuffers that draws go
// to instead of a window. gl::RenderTarget is the ready-made one that
// renderers use; this is the building block for other layouts.
#include <initializer_list>

#include "voxflow/gl/gl.h"
#include "voxflow/gl/handle.h"

namespace voxflow::gl {

class Renderbuffer;
class Texture;

class Framebuffer {
 public:
  Framebuffer() = default;  // owns nothing
  static Framebuffer create();

  GLuint id() const { return handle_.get(); }
  explicit operator bool() const { return static_cast<bool>(handle_); }

  // `attachment`: GL_COLOR_ATTACHMENTi, GL_DEPTH_ATTACHMENT, ... The
  // attached object must outlive its use here (the framebuffer does not own it).
  void attach(GLenum attachment, const Texture& texture, int level = 0);
  void attach(GLenum attachment, const Renderbuffer& renderbuffer);
  // Which colour attachments the fragment shader's outputs 0, 1, ... go to.
  void setDrawBuffers(std::initializer_list<GLenum> buffers);

  // Throws gl::Error naming the status (e.g.
  // GL_FRAMEBUFFER_INCOMPLETE_ATTACHMENT) unless the framebuffer is complete.
  void checkComplete() const;

  // Makes draws (and reads) go here. 0, the default framebuffer, is bound by
  // glBindFramebuffer(GL_FRAMEBUFFER, 0).
  void bind(GLenum target = GL_FRAMEBUFFER) const { glBindFramebuffer(target, id()); }

 private:
  struct Deleter {
    void operator()(GLuint n) const { glDeleteFramebuffers(1, &n); }
  };
  Handle<Deleter> handle_;
};

}  // namespace voxflow::gl
