// bench_render_path: the C++ side of the render-into-numpy comparison
// (bench/python_render_bench.py runs it). Loads a workspace and renders its
// canvas `rounds` times as `voxflow render` does, nudging the camera each
// time so the ray caster really re-runs, and reports the best time of
//   evaluate + rgba8     (the CLI's PNG path minus the encoding)
//   evaluate + writePng  (the CLI's whole path to the file)
// Not a test: run it by hand.
//
//   build/bin/bench_render_path WORKSPACE [--rounds N] [--size S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>

#include "base/canvas/canvas.h"
#include "standard_modules.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_render_path WORKSPACE [--rounds N] [--size S]\n");
    return 2;
  }
  int rounds = 20, size = 512;
  for (int i = 2; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--rounds")) rounds = std::atoi(argv[i + 1]);
    else if (!std::strcmp(argv[i], "--size")) size = std::atoi(argv[i + 1]);
  }
  auto context = gl::createHeadlessContext();
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader plugins;
  registerStandardModules(plugins, registryModules);
  auto loaded = loadWorkspace(argv[1], registry);
  if (!loaded.ok()) {
    std::fprintf(stderr, "%s does not load\n", argv[1]);
    return 1;
  }
  Network& net = *loaded.network;
  auto* canvas = dynamic_cast<Canvas*>(net.find("canvas"));
  auto* camera = dynamic_cast<CameraProperty*>(net.findProperty("raycaster.camera"));
  if (!canvas || !camera) {
    std::fprintf(stderr, "the workspace needs a 'canvas' and a 'raycaster' with a camera\n");
    return 1;
  }
  canvas->setSize({size, size});
  gl::VolumeTextures textures;
  EvaluationContext ctx{context.get(), &textures, {}};
  Evaluator evaluator(net);
  const auto tmp = std::filesystem::temp_directory_path() / "bench_render_path.png";
  double bestBytes = 1e30, bestPng = 1e30;
  for (int r = 0; r < rounds; ++r) {
    for (int withPng = 0; withPng < 2; ++withPng) {
      Camera c = camera->get();
      c.eye.x = (r * 2 + withPng) % 2 ? 1.0f : -1.0f;  // a different view each time: the ray caster re-runs
      camera->set(c);
      const auto t0 = std::chrono::steady_clock::now();
      evaluator.evaluate(ctx);
      if (withPng) writePng(*canvas->image(), tmp);
      else {
        auto bytes = canvas->image()->rgba8();
        if (bytes.empty()) return 1;
      }
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      (withPng ? bestPng : bestBytes) = std::min(withPng ? bestPng : bestBytes, ms);
    }
  }
  std::filesystem::remove(tmp);
  std::printf("{\"size\": %d, \"rounds\": %d, \"evaluate_rgba8_ms\": %.3f, \"evaluate_png_ms\": %.3f}\n", size, rounds,
              bestBytes, bestPng);
  loaded.network.reset();
  textures.clear();
  return 0;
}
