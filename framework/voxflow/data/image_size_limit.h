#pragma once
// How large an image may be. There is one limit, the GL implementation's:
// gl::ContextInfo::maxImageSide(), the smallest of GL_MAX_TEXTURE_SIZE,
// GL_MAX_RENDERBUFFER_SIZE and GL_MAX_VIEWPORT_DIMS, checked wherever a
// context exists (`voxflow render` refuses a larger canvas or --size with
// exit 2; the editor's export offers no more). Before a context exists a
// property or a command line can only be bounded by what any implementation
// could allow, which is what kMaxImageSide is: no value it admits is ever
// silently made smaller.
namespace voxflow {

// Above every implementation's limit today (desktop GPUs offer 32768).
inline constexpr int kMaxImageSide = 32768;
// What every OpenGL 4.5 implementation allows (the minimum the
// specification sets for GL_MAX_TEXTURE_SIZE and GL_MAX_RENDERBUFFER_SIZE):
// safe without asking, e.g. for a window before its context exists.
inline constexpr int kGuaranteedImageSide = 16384;

}  // namespace voxflow
