// The headless EGL context: it exists on this machine (Mesa llvmpipe), is
// OpenGL 4.5 core, says what it is, and behaves as a per-thread context.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <thread>

#include "voxflow/gl/context.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/gl.h"
#include "voxflow/gl/texture.h"

namespace voxflow::gl {
namespace {

TEST(GlContext, HeadlessContextIsOpenGl45CoreAndReportsItsRenderer) {
  std::unique_ptr<Context> context = createHeadlessContext();
  ASSERT_NE(context, nullptr);
  const ContextInfo& info = context->info();
  EXPECT_FALSE(info.renderer.empty());
  EXPECT_FALSE(info.vendor.empty());
  EXPECT_EQ(info.version.rfind("4.", 0), 0u) << info.version;
  EXPECT_NE(context->description().find(info.renderer), std::string::npos);
  EXPECT_NE(context->description().find(info.version), std::string::npos);
  // GL 4.5 guarantees 3D textures of at least 2048 on a side.
  EXPECT_GE(context->maxTexture3DSize(), 2048);
  EXPECT_GE(info.maxTextureSize, 16384);

  GLint major = 0, minor = 0, profile = 0;
  glGetIntegerv(GL_MAJOR_VERSION, &major);
  glGetIntegerv(GL_MINOR_VERSION, &minor);
  glGetIntegerv(GL_CONTEXT_PROFILE_MASK, &profile);
  EXPECT_GE(major * 10 + minor, 45);
  EXPECT_TRUE(profile & GL_CONTEXT_CORE_PROFILE_BIT);
  std::printf("GL context: %s\n", context->description().c_str());
}

TEST(GlContext, DoneCurrentLeavesNoContextAndMakeCurrentRestoresIt) {
  auto context = createHeadlessContext();
  EXPECT_NE(glGetString(GL_RENDERER), nullptr);
  context->doneCurrent();
  // Without a current context glvnd turns GL calls into no-ops.
  EXPECT_EQ(glGetString(GL_RENDERER), nullptr);
  context->makeCurrent();
  EXPECT_NE(glGetString(GL_RENDERER), nullptr);
}

TEST(GlContext, DestroyingOneContextLeavesAnotherWorking) {
  auto first = createHeadlessContext();
  Texture texture = Texture::create2D(GL_RGBA8, {4, 4});
  const GLuint name = texture.id();
  {
    // Same EGL display: destroying this one must not terminate it.
    auto second = createHeadlessContext();
    EXPECT_FALSE(glIsTexture(name));  // names are per context
  }
  first->makeCurrent();
  EXPECT_TRUE(glIsTexture(name));
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
}

TEST(GlContext, CanBeMadeCurrentOnAnotherThread) {
  auto context = createHeadlessContext();
  context->doneCurrent();
  std::string rendererThere;
  std::thread worker([&] {
    context->makeCurrent();
    if (const GLubyte* s = glGetString(GL_RENDERER)) rendererThere = reinterpret_cast<const char*>(s);
    context->doneCurrent();
  });
  worker.join();
  EXPECT_EQ(rendererThere, context->info().renderer);
  context->makeCurrent();
}

TEST(GlContext, ThrowOnErrorNamesTheGlError) {
  auto context = createHeadlessContext();
  ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_NO_THROW(throwOnError("nothing"));
  glEnable(0x1234);  // not a capability: GL_INVALID_ENUM
  try {
    throwOnError("enabling a bogus capability");
    FAIL() << "no gl::Error";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "enabling a bogus capability failed: GL_INVALID_ENUM");
  }
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));  // drained
}

// With no EGL driver (glvnd pointed at a vendor file that does not exist)
// creation throws gl::Unavailable saying what failed and what to install.
// Runs in a fresh child process: glvnd reads its vendors once per process.
TEST(GlContextDeathTest, NoDriverThrowsUnavailableSayingWhatToInstall) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        ::setenv("__EGL_VENDOR_LIBRARY_FILENAMES", "/nonexistent/voxflow_no_vendor.json", 1);
        try {
          createHeadlessContext();
        } catch (const Unavailable& e) {
          std::fprintf(stderr, "%s\n", e.what());
          std::exit(3);
        }
        std::exit(0);
      },
      ::testing::ExitedWithCode(3),
      "no OpenGL 4.5 context: surfaceless platform: .*; device platform: .*Install Mesa's EGL "
      "and GL drivers \\(Debian/Ubuntu: libegl-mesa0 libgl1-mesa-dri");
}

TEST(GlContext, UnavailableIsARuntimeError) {
  // Callers that can run without GL catch gl::Unavailable specifically.
  const Unavailable e("no OpenGL 4.5 context: x");
  const std::runtime_error& base = e;
  EXPECT_STREQ(base.what(), "no OpenGL 4.5 context: x");
}

}  // namespace
}  // namespace voxflow::gl
