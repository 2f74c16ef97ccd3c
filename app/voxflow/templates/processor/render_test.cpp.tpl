// Renders the golf-ball phantom with @NAME@ through a real network
// (VolumeSource -> @NAME@ -> Canvas) in a headless GL context, from the
// built plugin. Skipped where no GL context can be made.
#include <gtest/gtest.h>

#include <memory>

#include "base/canvas/canvas.h"
#include "standard_modules.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/context.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "phantoms/golf_ball.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"

using namespace voxflow;

TEST(@NAME@, ShowsTheBallWhereTheGeometryPutsIt) {
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::createHeadlessContext();
  } catch (const std::exception& e) {
    GTEST_SKIP() << "no GL context: " << e.what();
  }
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader loader;
  registerStandardModules(loader, registryModules);
  loader.load(PLUGIN_FILE, registryModules);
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
