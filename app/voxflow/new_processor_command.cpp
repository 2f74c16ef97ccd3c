// voxflow new-processor NAME [--dir DIR] [--kind image|volume|render]:
// writes a plugin project that builds against an installed Voxflow
// (find_package(voxflow)): one processor with an inport, an outport and two
// properties, a shader for `render`, a GoogleTest test that runs it on a
// phantom through a real network, and a README.
//
// The templates use only the basic processor API (ports, properties,
// process(), initializeResources()), which the ABI-number policy in
// docs/plugins.md keeps stable.
#include <array>
#include <cctype>
#include <filesystem>
#include <iostream>
#include <map>
#include <regex>
#include <string>
#include <vector>

#include "cli.h"
#include "voxflow/atomic_file.h"

#ifndef VOXFLOW_VERSION
#define VOXFLOW_VERSION "0.0.0"
#endif

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow new-processor NAME [--dir DIR] [--kind image|volume|render]

Writes a plugin project for one processor class NAME (CamelCase, e.g. DepthGlow) into DIR
(default: ./<name in snake_case>), which must not exist or be empty:
  CMakeLists.txt            find_package(voxflow) and voxflow_add_plugin(...)
  src/<name>.h, .cpp        the processor: an inport, an outport, two properties
  src/<name>.frag           its fragment shader (--kind render)
  src/plugin.cpp            the plugin's entry point (VOXFLOW_PLUGIN)
  tests/test_<name>.cpp     a GoogleTest test running it on a phantom through a network
  README.md                 how to build, test and use it
Kinds: image (Image -> Image, CPU), volume (Volume -> Volume, CPU, default),
       render (Volume -> Image, OpenGL fragment shader).
Build it with:  cmake -S DIR -B DIR/build -DCMAKE_PREFIX_PATH=<voxflow prefix> &&
                cmake --build DIR/build && ctest --test-dir DIR/build
)";

// ---- templates: @NAME@ class, @SNAKE@ file/target name, @TITLE@ display name,
// ---- @VERSION@ the Voxflow version that wrote them.

const char* kCMake = R"TPL(# @TITLE@: a Voxflow plugin (written by `voxflow new-processor`).
cmake_minimum_required(VERSION 3.25)
project(@SNAKE@ LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(voxflow @VERSION_MM@ REQUIRED)

# The plugin: a shared module with the entry point of src/plugin.cpp@SHADER_NOTE@.
voxflow_add_plugin(@SNAKE@
  SOURCES src/@SNAKE@.cpp src/plugin.cpp@SHADERS@)

# Its test loads the built plugin the way `voxflow` does and runs it.
enable_testing()
find_package(GTest REQUIRED)
add_executable(test_@SNAKE@ tests/test_@SNAKE@.cpp)
target_link_libraries(test_@SNAKE@ PRIVATE voxflow::processors GTest::gtest_main)
target_compile_definitions(test_@SNAKE@ PRIVATE PLUGIN_FILE="$<TARGET_FILE:@SNAKE@>")
add_dependencies(test_@SNAKE@ @SNAKE@)
add_test(NAME @SNAKE@ COMMAND test_@SNAKE@)
)TPL";

const char* kPluginCpp = R"TPL(// The plugin's entry point: the one symbol Voxflow looks up. It carries the
// plugin ABI number and compiler tag this file was compiled with, which the
// loader checks before it calls registerProcessors.
#include "@SNAKE@.h"
#include "voxflow/plugin.h"
#include "voxflow/processor_registry.h"

namespace {

void registerProcessors(voxflow::ProcessorRegistry& registry) { registry.add<plugin::@NAME@>(); }

}  // namespace

VOXFLOW_PLUGIN("@SNAKE@", "@TITLE@", &registerProcessors)
)TPL";

// -------------------------------------------------------------- volume kind
const char* kVolumeH = R"TPL(#pragma once
// @NAME@: maps the volume's values through a window [low, high] of its
// data range onto [0, 1] (below low: 0, above high: 1), as a float32 volume
// on the same grid.
//
// Inports:    volume (Volume)
// Outports:   volume (Volume)  float32, same grid, spacing and placement
// Properties: low  (float 0..1, of the input's data range; default 0.25)
//             high (float 0..1; default 0.75; a window with high <= low is a step at low)
// Re-runs when the input or a property changes.
#include "voxflow/numeric_property.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::VolumeInport in_{"volume", "The volume to window"};
  voxflow::VolumeOutport out_{"volume", "The windowed values in [0, 1]"};
  voxflow::FloatProperty low_{"low", "Low", 0.25f, 0.0f, 1.0f};
  voxflow::FloatProperty high_{"high", "High", 0.75f, 0.0f, 1.0f};
};

}  // namespace plugin
)TPL";

const char* kVolumeCpp = R"TPL(#include "@SNAKE@.h"

#include <algorithm>
#include <cstring>
#include <vector>

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Volume Operation",
    "Maps the values in a window of the data range onto [0, 1] (a float32 volume)."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(low_);
  addProperty(high_);
}

void @NAME@::process(voxflow::EvaluationContext&) {
  const voxflow::Volume& in = *in_.data();
  const glm::ivec3 d = in.dimensions();
  const float low = low_.get(), width = high_.get() - low_.get();
  std::vector<std::byte> bytes(in.voxelCount() * sizeof(float));
  std::size_t i = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x, ++i) {
        const float n = in.normalizedAt(x, y, z);
        const float v = width > 0.0f ? std::clamp((n - low) / width, 0.0f, 1.0f) : (n > low ? 1.0f : 0.0f);
        std::memcpy(bytes.data() + i * sizeof(float), &v, sizeof(float));
      }
  auto out = std::make_shared<voxflow::Volume>(d, voxflow::VoxelType::Float32, std::move(bytes), in.spacing());
  out->setModelToWorld(in.modelToWorld());
  out->setDataRange({0.0, 1.0});
  out_.setData(std::move(out));
}

}  // namespace plugin
)TPL";

const char* kVolumeTest = R"TPL(// Runs @NAME@ on the golf-ball phantom through a real network:
// VolumeSource -> @NAME@ -> a sink, loaded from the built plugin file.
#include <gtest/gtest.h>

#include "standard_processors.h"
#include "voxflow/evaluator.h"
#include "voxflow/network.h"
#include "voxflow/plugin_loader.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/processor_registry.h"

using namespace voxflow;

namespace {

class VolumeSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"VolumeSink", "Volume Sink", "Test", "Keeps a volume.", true};
  VolumeSink() : Processor(processorInfo) { addPort(in); }
  VolumeInport in{"volume"};
  std::shared_ptr<const Volume> last;

 protected:
  void process(EvaluationContext&) override { last = in.data(); }
};

struct Fixture {
  ProcessorRegistry registry;
  PluginLoader loader;
  Network net;
  VolumeSink* sink = nullptr;
  Fixture() {
    loader.registerEntry(standardProcessorsEntry(), registry);
    loader.load(PLUGIN_FILE, registry);
    net.add(registry.create("VolumeSource"), "source");
    net.add(registry.create("@NAME@"), "proc");
    auto s = std::make_unique<VolumeSink>();
    sink = s.get();
    net.add(std::move(s), "sink");
    EXPECT_FALSE(net.find("source")->property("phantom_size")->fromJson(32));
    net.connect("source.volume", "proc.volume");
    net.connect("proc.volume", "sink.volume");
  }
  std::shared_ptr<const Volume> run() {
    Evaluator evaluator(net);
    EvaluationContext ctx;  // no GL needed
    evaluator.evaluate(ctx);
    return sink->last;
  }
  std::shared_ptr<const Volume> input() const {
    return static_cast<const VolumeOutport*>(net.find("source")->outport("volume"))->data();
  }
};

}  // namespace

TEST(@NAME@, WindowsTheGolfBall) {
  Fixture f;
  auto out = f.run();
  ASSERT_TRUE(out) << f.net.find("proc")->status().toString();
  auto in = f.input();
  ASSERT_EQ(out->dimensions(), in->dimensions());
  const glm::ivec3 d = in->dimensions();
  int background = 0, inside = 0, aboveHalf = 0, inputAboveMiddle = 0;
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        const float n = in->normalizedAt(x, y, z), v = out->normalizedAt(x, y, z);
        if (n == 0.0f) {  // empty space stays empty
          EXPECT_EQ(v, 0.0f);
          ++background;
        }
        if (n >= 0.75f) {  // the ball's inside is above the window
          EXPECT_EQ(v, 1.0f);
          ++inside;
        }
        aboveHalf += v > 0.5f;
        inputAboveMiddle += n > 0.5f;
      }
  EXPECT_GT(background, 0);
  EXPECT_GT(inside, 0);
  // The window's middle (0.5 = (low + high) / 2) maps to 0.5.
  EXPECT_EQ(aboveHalf, inputAboveMiddle);
}

TEST(@NAME@, APropertyChangeReRunsIt) {
  Fixture f;
  auto first = f.run();
  ASSERT_FALSE(f.net.find("proc")->property("low")->fromJson(0.9));
  ASSERT_FALSE(f.net.find("proc")->property("high")->fromJson(1.0));
  auto second = f.run();
  ASSERT_TRUE(first && second);
  EXPECT_NE(first, second);
  double sumFirst = 0, sumSecond = 0;
  const glm::ivec3 d = first->dimensions();
  for (int z = 0; z < d.z; ++z)
    for (int y = 0; y < d.y; ++y)
      for (int x = 0; x < d.x; ++x) {
        sumFirst += first->normalizedAt(x, y, z);
        sumSecond += second->normalizedAt(x, y, z);
      }
  EXPECT_LT(sumSecond, sumFirst);  // a higher window selects less
}
)TPL";

// --------------------------------------------------------------- image kind
const char* kImageH = R"TPL(#pragma once
// @NAME@: tints an image: each pixel's colour multiplied by a colour, by
// an amount (0 leaves the image as it is). Alpha and depth pass through.
//
// Inports:    image (Image)
// Outports:   image (Image)
// Properties: tint   (colour, straight RGBA; default orange)
//             amount (float 0..1; default 1)
// Re-runs when the input or a property changes.
#include "voxflow/color_property.h"
#include "voxflow/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();

 protected:
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::ImageInport in_{"image", "The image to tint"};
  voxflow::ImageOutport out_{"image", "The tinted image"};
  voxflow::ColorProperty tint_{"tint", "Tint", {1.0f, 0.6f, 0.2f, 1.0f}};
  voxflow::FloatProperty amount_{"amount", "Amount", 1.0f, 0.0f, 1.0f};
};

}  // namespace plugin
)TPL";

const char* kImageCpp = R"TPL(#include "@SNAKE@.h"

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Image Operation", "Multiplies an image's colour by a tint; alpha and depth pass through."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(tint_);
  addProperty(amount_);
}

void @NAME@::process(voxflow::EvaluationContext&) {
  auto image = std::make_shared<voxflow::Image>(*in_.data());  // keeps size, depth and depth range
  // Colour is premultiplied; multiplying it by a factor keeps it so.
  const glm::vec3 factor = glm::mix(glm::vec3(1.0f), glm::vec3(tint_.get()), amount_.get());
  for (auto& c : image->colors()) c = glm::vec4(glm::vec3(c) * factor, c.a);
  out_.setData(std::move(image));
}

}  // namespace plugin
)TPL";

const char* kImageTest = R"TPL(// Runs @NAME@ on a slice of the golf-ball phantom through a real network:
// VolumeSource -> SliceRenderer -> @NAME@ -> Canvas, from the built plugin.
#include <gtest/gtest.h>

#include "canvas/canvas.h"
#include "standard_processors.h"
#include "voxflow/evaluator.h"
#include "voxflow/network.h"
#include "voxflow/plugin_loader.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/processor_registry.h"

using namespace voxflow;

namespace {

struct Fixture {
  ProcessorRegistry registry;
  PluginLoader loader;
  Network net;
  Canvas* canvas = nullptr;
  Fixture() {
    loader.registerEntry(standardProcessorsEntry(), registry);
    loader.load(PLUGIN_FILE, registry);
    net.add(registry.create("VolumeSource"), "source");
    net.add(registry.create("SliceRenderer"), "slice");
    net.add(registry.create("@NAME@"), "proc");
    canvas = static_cast<Canvas*>(&net.add(registry.create("Canvas"), "canvas"));
    canvas->setSize({64, 64});
    EXPECT_FALSE(net.find("source")->property("phantom_size")->fromJson(32));
    net.connect("source.volume", "slice.volume");
    net.connect("slice.image", "proc.image");
    net.connect("proc.image", "canvas.image");
  }
  void run() {
    Evaluator evaluator(net);
    EvaluationContext ctx;  // CPU only: no GL needed
    evaluator.evaluate(ctx);
  }
  std::shared_ptr<const Image> input() const {
    return static_cast<const ImageOutport*>(net.find("slice")->outport("image"))->data();
  }
};

}  // namespace

TEST(@NAME@, TintsTheSliceAndKeepsAlphaAndDepth) {
  Fixture f;
  ASSERT_FALSE(f.net.find("proc")->property("tint")->fromJson({1.0, 0.0, 0.0, 1.0}));
  f.run();
  auto in = f.input();
  auto out = f.canvas->image();
  ASSERT_TRUE(in && out) << f.net.find("proc")->status().toString();
  ASSERT_EQ(out->width(), in->width());
  ASSERT_EQ(out->height(), in->height());
  int bright = 0;
  for (int y = 0; y < in->height(); ++y)
    for (int x = 0; x < in->width(); ++x) {
      const glm::vec4 a = in->color(x, y), b = out->color(x, y);
      EXPECT_FLOAT_EQ(b.r, a.r);  // red kept
      EXPECT_EQ(b.g, 0.0f);       // green and blue removed
      EXPECT_EQ(b.b, 0.0f);
      EXPECT_EQ(b.a, a.a);
      EXPECT_EQ(out->depth(x, y), in->depth(x, y));
      bright += a.r + a.g + a.b > 0.1f;
    }
  EXPECT_GT(bright, 0) << "the slice should show the ball";
}

TEST(@NAME@, AmountZeroLeavesTheImage) {
  Fixture f;
  ASSERT_FALSE(f.net.find("proc")->property("amount")->fromJson(0.0));
  f.run();
  auto in = f.input();
  auto out = f.canvas->image();
  ASSERT_TRUE(in && out);
  for (int y = 0; y < in->height(); ++y)
    for (int x = 0; x < in->width(); ++x) EXPECT_EQ(out->color(x, y), in->color(x, y));
}
)TPL";

// -------------------------------------------------------------- render kind
const char* kRenderH = R"TPL(#pragma once
// @NAME@: renders a volume as its maximum intensity along the view axis
// (orthographic, looking along -z in model space), drawn in a colour.
// One fragment shader (@SNAKE@.frag) marches each pixel's ray.
//
// Inports:    volume (Volume)
// Outports:   image (Image)  premultiplied colour = colour * maximum,
//                            depth = where along the ray the maximum was
//                            (1 where the ray saw nothing)
// Properties: color   (colour, straight RGBA; default white)
//             samples (int 8..1024: samples per ray; default 128)
// Needs a GL context. Re-runs when the input or a property changes; the
// program is built once (initializeResources).
#include <memory>

#include "voxflow/color_property.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/program.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/numeric_property.h"
#include "voxflow/ports/image_port.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/processor.h"

namespace plugin {

class @NAME@ : public voxflow::Processor {
 public:
  static const voxflow::ProcessorInfo processorInfo;
  @NAME@();
  ~@NAME@() override;

 protected:
  void initializeResources(voxflow::EvaluationContext& ctx) override;
  void process(voxflow::EvaluationContext& ctx) override;

 private:
  voxflow::VolumeInport in_{"volume", "The volume to project"};
  voxflow::ImageOutport out_{"image", "Its maximum intensity projection"};
  voxflow::ColorProperty color_{"color", "Colour", {1.0f, 1.0f, 1.0f, 1.0f}};
  voxflow::IntProperty samples_{"samples", "Samples", 128, 8, 1024};
  voxflow::gl::Program program_;
  std::unique_ptr<voxflow::gl::FullscreenPass> pass_;
  std::unique_ptr<voxflow::gl::RenderTarget> target_;
};

}  // namespace plugin
)TPL";

const char* kRenderCpp = R"TPL(#include "@SNAKE@.h"

#include <stdexcept>

#include "voxflow/evaluation_context.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"

// Written by voxflow_add_plugin(... SHADERS ...): the plugin's embedded shaders.
namespace voxflow::generated {
std::span<const voxflow::gl::ShaderFile> @SNAKE@_shaders();
}

namespace plugin {

const voxflow::ProcessorInfo @NAME@::processorInfo{
    "@NAME@", "@TITLE@", "Rendering", "Maximum intensity projection of a volume along z, in a colour."};

@NAME@::@NAME@() : Processor(processorInfo) {
  addPort(in_);
  addPort(out_);
  addProperty(color_);
  addProperty(samples_);
}

@NAME@::~@NAME@() = default;

void @NAME@::initializeResources(voxflow::EvaluationContext& ctx) {
  if (!ctx.gl) throw std::runtime_error("@NAME@ needs an OpenGL context");
  if (!pass_) pass_ = std::make_unique<voxflow::gl::FullscreenPass>();
  const voxflow::gl::ShaderSources sources(voxflow::generated::@SNAKE@_shaders());
  program_ = voxflow::gl::buildProgram(sources, voxflow::gl::kFullscreenVertexShader, "@SNAKE@.frag");
}

void @NAME@::process(voxflow::EvaluationContext& ctx) {
  if (!ctx.gl || !ctx.volumeTextures) throw std::runtime_error("@NAME@ needs an OpenGL context");
  if (!pass_) initializeResources(ctx);
  const auto volume = in_.data();
  glm::ivec2 size = out_.requestedSize();
  if (size.x <= 0 || size.y <= 0) size = {256, 256};
  if (!target_ || target_->size() != size) target_ = std::make_unique<voxflow::gl::RenderTarget>(size.x, size.y);

  const voxflow::gl::Texture& texture = ctx.volumeTextures->get(volume);
  const voxflow::gl::ValueMapping mapping = voxflow::gl::VolumeTextures::valueMapping(*volume);
  program_.use();
  texture.bind(0);
  program_.setSampler("volumeTexture", 0);
  program_.setUniform("valueScale", mapping.scale);
  program_.setUniform("valueOffset", mapping.offset);
  program_.setUniform("color", color_.get());
  program_.setUniform("samples", samples_.get());
  target_->clear(glm::vec4(0.0f), 1.0f);
  target_->bind();
  pass_->draw(program_);
  out_.setData(std::make_shared<voxflow::Image>(target_->readImage()));
}

}  // namespace plugin
)TPL";

const char* kRenderFrag = R"TPL(// @NAME@: the maximum of each pixel's ray through the volume along -z
// (model space), in a colour. Outputs follow voxflow/gl/render_target.h.
in vec2 texCoord;
layout(location = 0) out vec4 outColor;
layout(location = 1) out float outDepth;

uniform sampler3D volumeTexture;
uniform float valueScale;   // sampled value -> normalised data value
uniform float valueOffset;
uniform vec4 color;         // straight RGBA
uniform int samples;

void main() {
  float best = 0.0;
  float bestDepth = 1.0;
  for (int i = 0; i < samples; ++i) {
    float depth = (float(i) + 0.5) / float(samples);  // 0 at the front (z = 1)
    float v = texture(volumeTexture, vec3(texCoord, 1.0 - depth)).r * valueScale + valueOffset;
    if (v > best) {
      best = v;
      bestDepth = depth;
    }
  }
  float a = clamp(best, 0.0, 1.0) * color.a;
  outColor = vec4(color.rgb * a, a);  // premultiplied
  outDepth = a > 0.0 ? bestDepth : 1.0;
}
)TPL";

const char* kRenderTest = R"TPL(// Renders the golf-ball phantom with @NAME@ through a real network
// (VolumeSource -> @NAME@ -> Canvas) in a headless GL context, from the
// built plugin. Skipped where no GL context can be made.
#include <gtest/gtest.h>

#include <memory>

#include "canvas/canvas.h"
#include "standard_processors.h"
#include "voxflow/evaluator.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/network.h"
#include "voxflow/phantoms/golf_ball.h"
#include "voxflow/plugin_loader.h"
#include "voxflow/processor_registry.h"

using namespace voxflow;

TEST(@NAME@, ShowsTheBallWhereTheGeometryPutsIt) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::createHeadlessContext();
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no GL context: " << e.what();
  }
  ProcessorRegistry registry;
  PluginLoader loader;
  loader.registerEntry(standardProcessorsEntry(), registry);
  loader.load(PLUGIN_FILE, registry);
  {
    Network net;
    gl::VolumeTextures textures;
    net.add(registry.create("VolumeSource"), "source");
    Processor& proc = net.add(registry.create("@NAME@"), "proc");
    auto* canvas = static_cast<Canvas*>(&net.add(registry.create("Canvas"), "canvas"));
    const int n = 64;
    canvas->setSize({n, n});
    ASSERT_FALSE(net.find("source")->property("phantom_size")->fromJson(32));
    ASSERT_FALSE(proc.property("color")->fromJson({1.0, 0.0, 0.0, 1.0}));
    net.connect("source.volume", "proc.volume");
    net.connect("proc.image", "canvas.image");
    EvaluationContext ctx;
    ctx.gl = context.get();
    ctx.volumeTextures = &textures;
    Evaluator(net).evaluate(ctx);
    auto image = canvas->image();
    ASSERT_TRUE(image) << proc.status().toString();
    ASSERT_EQ(image->width(), n);
    // The ball's centre at step 0, in model space; image row 0 is the top.
    const glm::vec3 c = GolfBallGeometry{}.centre(0);
    const glm::vec4 centre = image->color(int(c.x * n), int((1.0f - c.y) * n));
    EXPECT_GT(centre.a, 0.9f);  // the ball's full intensity
    EXPECT_GT(centre.r, 0.9f);
    EXPECT_EQ(centre.g, 0.0f);  // drawn in red
    EXPECT_LT(image->depth(int(c.x * n), int((1.0f - c.y) * n)), 1.0f);
    // The far corner from the ball sees empty space.
    EXPECT_EQ(image->color(n - 2, n - 2).a, 0.0f);
    EXPECT_EQ(image->depth(n - 2, n - 2), 1.0f);
    net.remove("canvas");  // GL objects go while the context is current
    net.remove("proc");
    textures.clear();
  }
}
)TPL";

const char* kReadme = R"TPL(# @TITLE@

A Voxflow plugin with one processor, `@NAME@` (written by
`voxflow new-processor`, kind `@KIND@`). See `src/@SNAKE@.h` for its ports
and properties.

## Build and test

Against an installed Voxflow (`cmake --install` or the Debian package):

    cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/voxflow/prefix
    cmake --build build
    ctest --test-dir build --output-on-failure

The test loads the built plugin as `voxflow` does and runs the processor on
the golf-ball phantom through a network.

## Use

    voxflow processors --plugin build/lib@SNAKE@.so      # lists @NAME@
    voxflow render my-workspace.json --plugin build/lib@SNAKE@.so

or copy `build/lib@SNAKE@.so` into `~/.local/share/voxflow/plugins/` and
`voxflow` and `voxflow-editor` load it without `--plugin` (`voxflow plugins`
shows what was found).

Rebuild it when Voxflow's plugin ABI number changes (`voxflow --version`):
the loader refuses a plugin built for another one and says so.
)TPL";

std::string snakeCase(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const char c = camel[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0 && !std::isupper(static_cast<unsigned char>(camel[i - 1]))) out += '_';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

std::string titleCase(const std::string& camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    if (i > 0 && std::isupper(static_cast<unsigned char>(camel[i])) &&
        !std::isupper(static_cast<unsigned char>(camel[i - 1])))
      out += ' ';
    out += camel[i];
  }
  return out;
}

std::string fill(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values) {
    const std::string tag = "@" + key + "@";
    for (auto pos = text.find(tag); pos != std::string::npos; pos = text.find(tag, pos + value.size()))
      text.replace(pos, tag.size(), value);
  }
  return text;
}

}  // namespace

int newProcessorCommand(const std::vector<std::string>& args) {
  std::vector<std::string> positional;
  std::string kind = "volume";
  std::filesystem::path dir;
  bool help = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* option) {
      if (i + 1 >= args.size()) throw UsageError(std::string("option ") + option + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") help = true;
    else if (a == "--dir") dir = value("--dir");
    else if (a == "--kind") kind = value("--kind");
    else if (a.rfind("--", 0) == 0) throw UsageError("unknown option '" + a + "'");
    else positional.push_back(a);
  }
  if (help) {
    std::cout << kHelp;
    return kOk;
  }
  if (positional.size() != 1) throw UsageError("expects exactly one NAME");
  const std::string name = positional.front();
  if (!std::regex_match(name, std::regex("[A-Z][A-Za-z0-9]*")))
    throw UsageError("NAME must be a C++ class name in CamelCase (a capital letter, then letters and digits), got '" +
                     name + "'");
  if (kind != "image" && kind != "volume" && kind != "render")
    throw UsageError("--kind must be image, volume or render, got '" + kind + "'");
  const std::string snake = snakeCase(name);
  if (dir.empty()) dir = snake;
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) &&
      (!std::filesystem::is_directory(dir, ec) || !std::filesystem::is_empty(dir, ec))) {
    std::cerr << "voxflow new-processor: '" << dir.string() << "' exists and is not an empty folder; "
              << "choose another --dir\n";
    return kFailed;
  }

  const std::string version = VOXFLOW_VERSION;
  const std::string majorMinor = version.substr(0, version.rfind('.'));
  const bool render = kind == "render";
  const std::map<std::string, std::string> values{
      {"NAME", name},
      {"SNAKE", snake},
      {"TITLE", titleCase(name)},
      {"KIND", kind},
      {"VERSION_MM", majorMinor},
      {"SHADERS", render ? "\n  SHADERS src/" + snake + ".frag" : ""},
      {"SHADER_NOTE", render ? " and its shader embedded" : ""}};
  struct File {
    std::filesystem::path path;
    const char* text;
  };
  std::vector<File> files{{"CMakeLists.txt", kCMake}, {"README.md", kReadme}, {"src/plugin.cpp", kPluginCpp}};
  using Texts = std::array<const char*, 3>;  // header, source, test
  const Texts kindFiles = kind == "image"    ? Texts{kImageH, kImageCpp, kImageTest}
                          : kind == "volume" ? Texts{kVolumeH, kVolumeCpp, kVolumeTest}
                                             : Texts{kRenderH, kRenderCpp, kRenderTest};
  files.push_back({"src/" + snake + ".h", kindFiles[0]});
  files.push_back({"src/" + snake + ".cpp", kindFiles[1]});
  files.push_back({"tests/test_" + snake + ".cpp", kindFiles[2]});
  if (render) files.push_back({"src/" + snake + ".frag", kRenderFrag});
  for (const auto& f : files) {
    const auto path = dir / f.path;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) {
      std::cerr << "voxflow new-processor: cannot create '" << path.parent_path().string() << "': " << ec.message()
                << "\n";
      return kFailed;
    }
    writeFileAtomically(path, fill(f.text, values));
    std::cout << path.string() << "\n";
  }
  return kOk;
}

}  // namespace voxflow::cli
