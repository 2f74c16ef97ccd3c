// Shader assembly (#version, defines, #include, #line), error messages that
// name the file and line, the VOXFLOW_SHADER_DIR override and uniform setters.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

#include <unistd.h>

#include <glm/glm.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/shader.h"
#include "voxflow/gl/shader_sources.h"

namespace voxflow::gl {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

class GlShader : public ::testing::Test {
 protected:
  void SetUp() override { context_ = createHeadlessContext(); }
  std::unique_ptr<Context> context_;
};

// The message of the ShaderError that `build` throws ("" if none).
template <class F>
std::string shaderError(F build) {
  try {
    build();
  } catch (const ShaderError& e) {
    return e.what();
  }
  return "";
}

const char* kVertex = R"(out vec2 uv;
void main() { uv = vec2(0.0); gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }
)";

TEST(ShaderLog, MapsSourceNumbersOfEachDriverStyleToFileNames) {
  const std::string names[] = {"edges/edges.frag", "<defines>", "edges/common.glsl"};
  EXPECT_EQ(mapShaderLog("2:42(5): error: `x' undeclared\n0:3(1): warning: y", names),
            "edges/common.glsl:42:5: error: `x' undeclared\nedges/edges.frag:3:1: warning: y");
  EXPECT_EQ(mapShaderLog("0(12) : error C1008: undefined variable \"x\"", names),
            "edges/edges.frag:12: error C1008: undefined variable \"x\"");
  EXPECT_EQ(mapShaderLog("ERROR: 2:7: 'x' : undeclared identifier", names),
            "edges/common.glsl:7: error: 'x' : undeclared identifier");
  // Unknown numbers and other lines stay as they are.
  EXPECT_EQ(mapShaderLog("9:1(2): error: z\nsomething else", names),
            "9:1:2: error: z\nsomething else");
}

TEST(ShaderAssembly, PrependsVersionDefinesAndLineDirectives) {
  const auto sources = ShaderSources::fromStrings({{"a/main.frag", "void f();\n"}});
  const AssembledShader a = assembleShader(sources, "a/main.frag", {"SHADE", "STEPS 64", "K=2"});
  EXPECT_EQ(a.text,
            "#version 450 core\n#line 1 1\n#define SHADE\n#define STEPS 64\n#define K 2\n"
            "#line 1 0\nvoid f();\n");
  EXPECT_EQ(a.fileNames, (std::vector<std::string>{"a/main.frag", "<defines>"}));

  const AssembledShader plain = assembleShader(sources, "a/main.frag");
  EXPECT_EQ(plain.text, "#version 450 core\n#line 1 0\nvoid f();\n");
  EXPECT_EQ(plain.fileNames, (std::vector<std::string>{"a/main.frag"}));
}

TEST(ShaderAssembly, ExpandsIncludesOnceEachWithTheirOwnSourceNumber) {
  const auto sources = ShaderSources::fromStrings({
      {"a/main.frag", "#version 330\n#include \"util.glsl\"\nx;\n  # include \"common.glsl\"\ny;\n"},
      {"a/util.glsl", "#include \"common.glsl\"\nu;"},  // no newline at the end
      {"common.glsl", "c;\n"},
  });
  const AssembledShader a = assembleShader(sources, "a/main.frag");
  // util.glsl is found next to main.frag, common.glsl at the root; the second
  // include of common.glsl is dropped.
  EXPECT_EQ(a.fileNames, (std::vector<std::string>{"a/main.frag", "a/util.glsl", "common.glsl"}));
  EXPECT_EQ(a.text,
            "#version 450 core\n#line 1 0\n"
            "// #version 330  (buildProgram sets the version)\n"
            "#line 1 1\n"
            "#line 1 2\nc;\n#line 2 1\n"
            "u;\n"
            "#line 3 0\n"
            "x;\n"
            "// #include \"common.glsl\" (already included)\n"
            "y;\n");
}

TEST(ShaderAssembly, MissingIncludeAndBadDefineAreShaderErrors) {
  const auto sources = ShaderSources::fromStrings({{"a/main.frag", "x;\n#include \"nope.glsl\"\n"}});
  EXPECT_EQ(shaderError([&] { assembleShader(sources, "a/main.frag"); }),
            "a/main.frag:2: error: cannot #include \"nope.glsl\": no shader file a/nope.glsl and "
            "nope.glsl");
  EXPECT_THAT(shaderError([&] { assembleShader(sources, "missing.frag"); }),
              HasSubstr("no shader file missing.frag (known: a/main.frag, voxflow/fullscreen.vert)"));
  EXPECT_THAT(shaderError([&] { assembleShader(sources, "a/main.frag", {"1BAD"}); }),
              HasSubstr("bad shader define \"1BAD\""));
}

TEST_F(GlShader, CompileErrorNamesTheFileAndLine) {
  const auto sources = ShaderSources::fromStrings({
      {"effects/tint.vert", kVertex},
      {"effects/tint.frag",
       "in vec2 uv;\nout vec4 color;\n\nvoid main() {\n  color = vec4(undefinedThing);\n}\n"},
  });
  const std::string message =
      shaderError([&] { buildProgram(sources, "effects/tint.vert", "effects/tint.frag"); });
  std::printf("real shader error:\n%s\n", message.c_str());
  EXPECT_THAT(message, HasSubstr("compiling fragment shader effects/tint.frag failed:\n"));
  EXPECT_THAT(message, HasSubstr("effects/tint.frag:5:"));
  EXPECT_THAT(message, HasSubstr("undefinedThing"));
}

TEST_F(GlShader, CompileErrorInAnIncludedFileNamesThatFileAndLineAfterDefines) {
  const auto sources = ShaderSources::fromStrings({
      {"effects/tint.vert", kVertex},
      {"effects/common.glsl", "// helpers\nfloat twice(float x) { return 2.0 * x }\n"},
      {"effects/tint.frag",
       "#include \"common.glsl\"\nin vec2 uv;\nout vec4 color;\nvoid main() {\n"
       "  color = vec4(twice(GAIN));\n  color.x = missing;\n}\n"},
  });
  const std::string message = shaderError(
      [&] { buildProgram(sources, "effects/tint.vert", "effects/tint.frag", {"GAIN 0.5"}); });
  std::printf("real shader error:\n%s\n", message.c_str());
  EXPECT_THAT(message, HasSubstr("effects/common.glsl:2:"));
  EXPECT_THAT(message, Not(HasSubstr("0:")));
}

TEST_F(GlShader, ErrorAfterAnIncludeGetsTheIncludingFilesLine) {
  const auto sources = ShaderSources::fromStrings({
      {"effects/tint.vert", kVertex},
      {"effects/common.glsl", "float twice(float x) { return 2.0 * x; }\n\n\n"},
      {"effects/tint.frag",
       "#include \"common.glsl\"\nin vec2 uv;\nout vec4 color;\nvoid main() {\n"
       "  color = vec4(twice(GAIN));\n  color.x = missing;\n}\n"},
  });
  const std::string message = shaderError(
      [&] { buildProgram(sources, "effects/tint.vert", "effects/tint.frag", {"GAIN 0.5"}); });
  EXPECT_THAT(message, HasSubstr("effects/tint.frag:6:"));
  EXPECT_THAT(message, HasSubstr("missing"));
}

TEST_F(GlShader, LinkErrorNamesTheProgramsFiles) {
  const auto sources = ShaderSources::fromStrings({
      {"a.vert", "void main() { gl_Position = vec4(0.0); }\n"},
      {"a.frag", "in vec3 notWritten;\nout vec4 color;\nvoid main() { color = vec4(notWritten, 1.0); }\n"},
  });
  const std::string message = shaderError([&] { buildProgram(sources, "a.vert", "a.frag"); });
  std::printf("real link error:\n%s\n", message.c_str());
  EXPECT_THAT(message, HasSubstr("linking a.vert + a.frag failed:"));
  EXPECT_THAT(message, HasSubstr("notWritten"));
}

TEST_F(GlShader, BuildsTheFullscreenVertexShaderFromEverySources) {
  const auto sources = ShaderSources::fromStrings(
      {{"x.frag", "in vec2 texCoord;\nout vec4 color;\nvoid main() { color = vec4(texCoord, 0, 1); }\n"}});
  Program p = buildProgram(sources, kFullscreenVertexShader, "x.frag");
  EXPECT_NE(p.id(), 0u);
  EXPECT_EQ(p.label(), "voxflow/fullscreen.vert + x.frag");
}

TEST_F(GlShader, UniformSettersReachTheProgram) {
  const auto sources = ShaderSources::fromStrings({
      {"u.vert", "void main() { gl_Position = vec4(0.0); }\n"},
      {"u.frag",
       "uniform int count;\nuniform float gain;\nuniform vec2 a;\nuniform vec3 b;\n"
       "uniform vec4 c;\nuniform mat4 m;\nuniform sampler3D volume;\nout vec4 color;\n"
       "void main() { color = texture(volume, b) * gain * float(count) + c + m * vec4(a, 0, 1); }\n"},
  });
  Program p = buildProgram(sources, "u.vert", "u.frag");
  p.setUniform("count", 7);
  p.setUniform("gain", 0.25);
  p.setUniform("a", glm::vec2(1, 2));
  p.setUniform("b", glm::vec3(3, 4, 5));
  p.setUniform("c", glm::vec4(6, 7, 8, 9));
  glm::mat4 m(1.0f);
  m[3] = glm::vec4(10, 11, 12, 1);
  p.setUniform("m", m);
  p.setSampler("volume", 3);
  p.setUniform("notThere", 1.0f);  // ignored, as GL does
  EXPECT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR));
  EXPECT_FALSE(p.hasUniform("notThere"));
  EXPECT_TRUE(p.hasUniform("gain"));

  GLint i = 0;
  glGetUniformiv(p.id(), p.uniformLocation("count"), &i);
  EXPECT_EQ(i, 7);
  glGetUniformiv(p.id(), p.uniformLocation("volume"), &i);
  EXPECT_EQ(i, 3);
  float f[16] = {};
  glGetUniformfv(p.id(), p.uniformLocation("gain"), f);
  EXPECT_EQ(f[0], 0.25f);
  glGetUniformfv(p.id(), p.uniformLocation("a"), f);
  EXPECT_EQ(glm::make_vec2(f), glm::vec2(1, 2));
  glGetUniformfv(p.id(), p.uniformLocation("b"), f);
  EXPECT_EQ(glm::make_vec3(f), glm::vec3(3, 4, 5));
  glGetUniformfv(p.id(), p.uniformLocation("c"), f);
  EXPECT_EQ(glm::make_vec4(f), glm::vec4(6, 7, 8, 9));
  glGetUniformfv(p.id(), p.uniformLocation("m"), f);
  EXPECT_EQ(glm::make_mat4(f), m);
}

TEST_F(GlShader, ProgramIsMoveOnly) {
  const auto sources = ShaderSources::fromStrings(
      {{"x.frag", "out vec4 color;\nvoid main() { color = vec4(1); }\n"}});
  Program a = buildProgram(sources, kFullscreenVertexShader, "x.frag");
  const GLuint id = a.id();
  Program b = std::move(a);
  EXPECT_EQ(a.id(), 0u);  // NOLINT(bugprone-use-after-move): moved-from owns nothing
  EXPECT_EQ(b.id(), id);
  EXPECT_TRUE(glIsProgram(id));
  b = Program();
  EXPECT_FALSE(glIsProgram(id));
}

class ShaderDirOverride : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("voxflow_shader_dir_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_ / "edges");
    std::ofstream(dir_ / "edges" / "edges.frag") << "// edited on disk\n";
  }
  void TearDown() override {
    std::filesystem::remove_all(dir_);
    ::unsetenv("VOXFLOW_SHADER_DIR");
  }
  std::filesystem::path dir_;
  const ShaderFile table_[2] = {{"edges/edges.frag", "// embedded\n"},
                                {"edges/edges.vert", "// embedded vert\n"}};
};

TEST_F(ShaderDirOverride, FilesOnDiskReplaceEmbeddedOnesAndOthersStayEmbedded) {
  const ShaderSources sources(table_, {dir_});
  EXPECT_EQ(sources.source("edges/edges.frag"), "// edited on disk\n");
  EXPECT_EQ(sources.source("edges/edges.vert"), "// embedded vert\n");
  // Read each time, so an edit shows without restarting.
  std::ofstream(dir_ / "edges" / "edges.frag") << "// edited again\n";
  EXPECT_EQ(sources.source("edges/edges.frag"), "// edited again\n");
}

TEST_F(ShaderDirOverride, EnvironmentVariableNamesTheFolders) {
  ::setenv("VOXFLOW_SHADER_DIR", ("/nonexistent:" + dir_.string()).c_str(), 1);
  const ShaderSources sources(table_);
  EXPECT_EQ(sources.overrideDirectories(),
            (std::vector<std::filesystem::path>{"/nonexistent", dir_}));
  EXPECT_EQ(sources.source("edges/edges.frag"), "// edited on disk\n");
  ::unsetenv("VOXFLOW_SHADER_DIR");
  EXPECT_EQ(ShaderSources(table_).source("edges/edges.frag"), "// embedded\n");
}

}  // namespace
}  // namespace voxflow::gl
