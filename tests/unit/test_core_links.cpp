// The core library has no GL, not even transitively: its shared objects
// (and the test plugin built against it alone) need no GL library at run
// time, and no core source includes a GL header. The check reads what the
// dynamic loader would load (ldd, which follows the needed entries of the
// needed libraries), so a GL dependency that sneaks in through a third
// library is caught as well.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace {

const std::filesystem::path kLibDir = VOXFLOW_PLUGIN_DIR;
const std::filesystem::path kSourceDir = VOXFLOW_SOURCE_DIR;

std::string run(const std::string& command) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) out += buf.data();
  ::pclose(p);
  return out;
}

// The GL libraries glvnd and Mesa install: libGL, libOpenGL, libEGL,
// libGLX, libGLdispatch, libGLES*, libgbm.
const std::regex kGlLibrary(R"((^|\s|/)lib(GL|OpenGL|EGL|GLX|GLdispatch|GLES\w*|gbm)\.so)");

void expectNoGl(const std::filesystem::path& lib) {
  ASSERT_TRUE(std::filesystem::exists(lib)) << lib;
  const std::string deps = run("ldd '" + lib.string() + "' 2>&1");
  ASSERT_NE(deps.find("libc.so"), std::string::npos) << "ldd gave no dependency list for " << lib << ":\n" << deps;
  std::smatch m;
  EXPECT_FALSE(std::regex_search(deps, m, kGlLibrary)) << lib << " needs " << m.str() << ":\n" << deps;
}

}  // namespace

TEST(CoreLinks, TheCoreLibraryNeedsNoGl) { expectNoGl(kLibDir / "libvoxflow-core.so"); }

TEST(CoreLinks, APluginBuiltAgainstTheCoreAloneNeedsNoGl) {
  expectNoGl(kLibDir / "libvoxflow-volume-threshold-plugin.so");
}

TEST(CoreLinks, TheGlLibraryDoesNeedGl) {
  // The check can see a GL dependency where there is one.
  const std::string deps = run("ldd '" + (kLibDir / "libvoxflow-gl.so").string() + "' 2>&1");
  EXPECT_TRUE(std::regex_search(deps, kGlLibrary)) << deps;
}

TEST(CoreLinks, NoCoreSourceIncludesAGlHeader) {
  const std::regex glInclude(R"(#\s*include\s*[<"](GL/|EGL/|GLES|KHR/|voxflow/gl/))");
  int files = 0;
  for (const auto& dir : {kSourceDir / "framework" / "voxflow", kSourceDir / "ports" / "voxflow"}) {
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      const auto& p = e.path();
      if (p.string().find("/voxflow/gl/") != std::string::npos) continue;
      if (p.extension() != ".h" && p.extension() != ".cpp") continue;
      std::ifstream in(p);
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      std::smatch m;
      EXPECT_FALSE(std::regex_search(s, m, glInclude)) << p << " includes " << m.str();
      ++files;
    }
  }
  EXPECT_GT(files, 50);
}
