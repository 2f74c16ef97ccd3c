// bench_cheap_paths: the paths that must stay cheap next to a frame, each
// against its target (issue 13, point 6). Not a test: run it by hand or
// through scripts/bench.sh, on an idle machine.
//
//   build/bin/bench_cheap_paths [--rounds N] [--tsv FILE]
//
// Cases (best of N, wall time; the 512 x 512 DVR frame is workspaces/dvr.json
// re-rendered after a camera nudge, the RayCaster and everything after it):
//   cross-hair move     fig2-crosshair-absolute.json at 512 x 512: the
//                       cross-hair position changes, so the cross-hair, the
//                       legend and the canvas re-run, not the ray caster.
//                       Target: at most 0.05x the DVR frame.
//   time-step switch    dvr.json, `source.timestep` moves between steps that
//                       are all resident (each shown once before): the
//                       RayCaster re-runs on another volume. Target: at most
//                       1.05x the DVR frame (a frame plus what the switch costs).
//   no-op evaluation    a 100-processor chain, nothing changed. Target: < 1 ms.
// --tsv appends "extra <case>\t<value>\t<target>" lines for scripts/bench.sh.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <functional>
#include <memory>
#include <string>

#include "base/canvas/canvas.h"
#include "standard_modules.h"
#include "voxflow/properties/camera_property.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/plugin/plugin_loader.h"
#include "voxflow/ports/volume_port.h"
#include "voxflow/plugin/processor_registry.h"
#include "voxflow/workspace/workspace.h"

using namespace voxflow;

namespace {

double bestMs(int rounds, const std::function<void(int)>& prepare, const std::function<void()>& work) {
  double best = 1e30;
  for (int r = 0; r < rounds; ++r) {
    prepare(r);
    const auto t0 = std::chrono::steady_clock::now();
    work();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

// A processor that passes its volume on: the links of the no-op chain.
class PassVolume : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"PassVolume", "Pass volume", "Bench", "passes its volume on"};
  PassVolume() : Processor(processorInfo) {
    addPort(in_);
    addPort(out_);
  }

 protected:
  void process(EvaluationContext&) override { out_.setData(in_.data()); }

 private:
  VolumeInport in_{"in"};
  VolumeOutport out_{"out"};
};

std::unique_ptr<Network> load(const std::string& file, const ProcessorRegistry& registry) {
  auto loaded = loadWorkspace(file, registry);
  if (!loaded.ok()) {
    std::fprintf(stderr, "%s does not load\n", file.c_str());
    std::exit(1);
  }
  return std::move(loaded.network);
}

Property& property(Network& net, const std::string& path) {
  Property* p = net.findProperty(path);
  if (!p) {
    std::fprintf(stderr, "no property %s\n", path.c_str());
    std::exit(1);
  }
  return *p;
}

void setJson(Network& net, const std::string& path, const nlohmann::json& value) {
  if (auto err = property(net, path).fromJson(value)) {
    std::fprintf(stderr, "%s: %s\n", path.c_str(), err->c_str());
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7;
  std::string tsvPath, workspaces = "workspaces";
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc) tsvPath = argv[++i];
    else if (!std::strcmp(argv[i], "--workspaces") && i + 1 < argc) workspaces = argv[++i];
    else {
      std::fprintf(stderr, "usage: %s [--rounds N] [--tsv FILE] [--workspaces DIR]\n", argv[0]);
      return 2;
    }
  }
  auto context = gl::createHeadlessContext();
  std::printf("GL: %s\n", context->description().c_str());
  ModuleRegistry registryModules;
  ProcessorRegistry& registry = registryModules.processors();
  PluginLoader plugins;
  registerStandardModules(plugins, registryModules);
  gl::VolumeTextures textures;
  EvaluationContext ctx{context.get(), &textures, {}};

  // The reference: a 512 x 512 DVR frame after a camera nudge.
  auto dvr = load(workspaces + "/dvr.json", registry);
  setJson(*dvr, "canvas.size", {512, 512});
  Evaluator dvrEvaluator(*dvr);
  auto& camera = dynamic_cast<CameraProperty&>(property(*dvr, "raycaster.camera"));
  const Camera home = camera.get();
  auto nudge = [&](int r) {
    Camera c = home;
    c.eye.x += (r % 2) ? 1.0f : -1.0f;
    camera.set(c);
  };
  dvrEvaluator.evaluate(ctx);  // loads, uploads, packs
  const double frame = bestMs(rounds, nudge, [&] { dvrEvaluator.evaluate(ctx); });

  // Time-step switch between resident steps.
  auto& timestep = property(*dvr, "source.timestep");
  for (int s = 0; s < 4; ++s) {
    setJson(*dvr, "source.timestep", s);
    dvrEvaluator.evaluate(ctx);
  }
  (void)timestep;
  const double stepSwitch =
      bestMs(rounds, [&](int r) { setJson(*dvr, "source.timestep", r % 4); }, [&] { dvrEvaluator.evaluate(ctx); });
  const std::size_t resident = textures.size();

  // Cross-hair move on the depth figure.
  auto crosshair = load(workspaces + "/fig2-crosshair-absolute.json", registry);
  setJson(*crosshair, "canvas.size", {512, 512});
  Evaluator crosshairEvaluator(*crosshair);
  crosshairEvaluator.evaluate(ctx);
  const double move = bestMs(
      rounds, [&](int r) { setJson(*crosshair, "crosshair.position", {0.3 + 0.05 * (r % 5), 0.4}); },
      [&] { crosshairEvaluator.evaluate(ctx); });

  // No-op evaluation of a 100-processor chain (one GL-free source).
  Network chain;
  {
    auto source = registry.create("VolumeSource");
    chain.add(std::move(source), "source");
    std::string previous = "source.volume";
    for (int i = 0; i < 99; ++i) {
      const std::string id = "pass" + std::to_string(i);
      chain.add(std::make_unique<PassVolume>(), id);
      chain.connect(previous, id + ".in");
      previous = id + ".out";
    }
  }
  setJson(chain, "source.phantom_size", 16);
  Evaluator chainEvaluator(chain);
  EvaluationContext noGl;
  chainEvaluator.evaluate(noGl);
  const double noop = bestMs(std::max(rounds, 50), [](int) {}, [&] { chainEvaluator.evaluate(noGl); });

  std::printf("\n%-44s %10s %10s %10s\n", "case (best of rounds, wall)", "time", "vs frame", "target");
  std::printf("%-44s %8.1f ms %10s %10s\n", "DVR frame 512x512 (dvr.json, camera nudge)", frame, "1.00x", "");
  std::printf("%-44s %8.2f ms %9.3fx %10s\n", "cross-hair move (fig2, 512x512)", move, move / frame, "<= 0.05x");
  std::printf("%-44s %8.1f ms %9.3fx %10s\n", "time-step switch, resident steps", stepSwitch, stepSwitch / frame,
              "<= 1.05x");
  std::printf("%-44s %8.3f ms %10s %10s\n", "no-op evaluation, 100 processors", noop, "", "< 1 ms");
  std::printf("(%zu volumes resident during the switch)\n", resident);
  if (!tsvPath.empty()) {
    std::ofstream tsv(tsvPath, std::ios::app);
    tsv << "extra DVR frame 512x512 (dvr.json)\t" << frame << " ms\t\n";
    tsv << "extra cross-hair move vs DVR frame\t" << move / frame << "x (" << move << " ms)\t<= 0.05x\n";
    tsv << "extra time-step switch vs DVR frame\t" << stepSwitch / frame << "x (" << stepSwitch << " ms)\t<= 1.05x\n";
    tsv << "extra no-op evaluation, 100 processors\t" << noop << " ms\t< 1 ms\n";
  }
  dvr.reset();
  crosshair.reset();
  textures.clear();
  return 0;
}
