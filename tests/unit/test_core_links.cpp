// The core library (the engine: the library that defines Network) links no
// domain library, not even transitively: no GL or EGL, no GDCM, nifticlib
// or tinygltf. Its shared objects (and the test plugin built against it
// alone) need none of them at run time, and no engine source includes
// their headers, nor a module's (readers, phantoms and text drawing live in
// processors/<module>/). The check reads what the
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

// The domain libraries the standard modules use: GDCM (libgdcm*), nifticlib
// (libnifti*, libznz) and tinygltf.
const std::regex kDomainLibrary(R"((^|\s|/)lib(gdcm\w*|nifti\w*|znz|tinygltf)\.so)");

// `lib` needs no library that `forbidden` matches, as the dynamic loader sees it.
void expectNoLibrary(const std::filesystem::path& lib, const std::regex& forbidden) {
  ASSERT_TRUE(std::filesystem::exists(lib)) << lib;
  const std::string deps = run("ldd '" + lib.string() + "' 2>&1");
  ASSERT_NE(deps.find("libc.so"), std::string::npos) << "ldd gave no dependency list for " << lib << ":\n" << deps;
  std::smatch m;
  EXPECT_FALSE(std::regex_search(deps, m, forbidden)) << lib << " needs " << m.str() << ":\n" << deps;
}
void expectNoGl(const std::filesystem::path& lib) { expectNoLibrary(lib, kGlLibrary); }

// No .h or .cpp below `dirs` (but those under `skip`, when given) includes
// what `include` matches; returns how many files were read.
int expectNoInclude(std::initializer_list<std::filesystem::path> dirs, const std::regex& include,
                    const std::string& skip = {}) {
  int files = 0;
  for (const auto& dir : dirs)
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir)) {
      const auto& p = e.path();
      if (!skip.empty() && p.string().find(skip) != std::string::npos) continue;
      if (p.extension() != ".h" && p.extension() != ".cpp") continue;
      std::ifstream in(p);
      std::stringstream text;
      text << in.rdbuf();
      const std::string s = text.str();
      std::smatch m;
      EXPECT_FALSE(std::regex_search(s, m, include)) << p << " includes " << m.str();
      ++files;
    }
  return files;
}

}  // namespace

TEST(CoreLinks, TheEngineLinksNoDomainLibrary) {
  expectNoLibrary(kLibDir / "libvoxflow-core.so", kDomainLibrary);
  expectNoGl(kLibDir / "libvoxflow-core.so");
}

TEST(CoreLinks, TheModulesLibraryDoesLinkThem) {
  // The check can see a domain library where there is one.
  const std::string deps = run("ldd '" + (kLibDir / "libvoxflow-processors.so").string() + "' 2>&1");
  EXPECT_NE(deps.find("libgdcmMSFF"), std::string::npos) << deps;
  EXPECT_NE(deps.find("libnifti2"), std::string::npos) << deps;
  EXPECT_NE(deps.find("libtinygltf"), std::string::npos) << deps;
}

TEST(CoreLinks, NoEngineSourceIncludesADomainOrModuleHeader) {
  const std::regex domainInclude(
      R"(#\s*include\s*[<"](gdcm\w*\.h|nifti\w*\.h|znzlib\.h|tiny_gltf\.h|(base|volume|perception|geometry|medical_io|phantoms)/))");
  const int files = expectNoInclude({kSourceDir / "framework" / "voxflow"}, domainInclude);
  EXPECT_GT(files, 100);
}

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
  const int files =
      expectNoInclude({kSourceDir / "framework" / "voxflow", kSourceDir / "ports" / "voxflow"}, glInclude, "/voxflow/gl/");
  EXPECT_GT(files, 50);
}
