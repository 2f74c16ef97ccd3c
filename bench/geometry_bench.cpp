// bench_geometry: the geometry processors' times. Not a test: run it by
// hand (docs/performance.md), on an idle machine for figures worth keeping.
//
//   build/bin/bench_geometry [--rounds N]
//
// Cases (best of N rounds each, wall time and process CPU time, llvmpipe's
// threads included):
//   iso_256       IsoSurfaceExtractor, iso mode, on the 256^3 golf ball phantom
//   render_1m     GeometryRenderer, a 1 M-triangle sphere at 512 x 512 (tone
//                 shading; the camera moves each round, so each round draws
//                 and reads back but uploads nothing; the first frame's
//                 upload is reported apart)
//   organ_vs_dvr  the heart phantom's lungs (IsoSurfaceExtractor, label 12)
//                 drawn by a GeometryRenderer, and the RayCaster's DVR frame
//                 of the same 128^3 heart in the same 512 x 512 view
#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <memory>
#include <string>

#include "base/canvas/canvas.h"
#include "geometry/geometry_renderer/geometry_renderer.h"
#include "geometry/iso_surface_extractor/iso_surface_extractor.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "phantoms/phantom.h"
#include "voxflow/ports/mesh_port.h"
#include "voxflow/ports/volume_port.h"

#include "bench_timing.h"

using namespace voxflow;

namespace {

using bench::cpuSeconds;

struct Timing {
  double wall = 1e30, cpu = 1e30;
};

// Best of `rounds` calls of f (f is called once more before, unless warm is false).
Timing best(int rounds, const std::function<void(int)>& f) {
  Timing t;
  for (int r = 0; r < rounds; ++r) {
    const double c0 = cpuSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    f(r);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - w0).count();
    t.wall = std::min(t.wall, wall);
    t.cpu = std::min(t.cpu, cpuSeconds() - c0);
  }
  return t;
}

class GivenVolume : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenVolume", "Given volume", "Bench", "Emits a given volume."};
  explicit GivenVolume(std::shared_ptr<const Volume> v) : Processor(processorInfo), volume(std::move(v)) { addPort(out); }
  std::shared_ptr<const Volume> volume;
  VolumeOutport out{"volume"};

 protected:
  void process(EvaluationContext&) override { out.setData(volume); }
};

class GivenMesh : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"GivenMesh", "Given mesh", "Bench", "Emits a given mesh."};
  explicit GivenMesh(std::shared_ptr<const Mesh> m) : Processor(processorInfo), mesh(std::move(m)) { addPort(out); }
  std::shared_ptr<const Mesh> mesh;
  MeshOutport out{"mesh"};

 protected:
  void process(EvaluationContext&) override { out.setData(mesh); }
};

class MeshSink : public Processor {
 public:
  static inline const ProcessorInfo processorInfo{"MeshSink", "Mesh sink", "Bench", "Keeps a mesh.", true};
  MeshSink() : Processor(processorInfo) { addPort(in); }
  MeshInport in{"mesh"};
  std::size_t triangles = 0;

 protected:
  void process(EvaluationContext&) override { triangles = in.data()->triangleCount(); }
};

std::shared_ptr<const Mesh> sphere(int rings, int segments, float radius) {
  auto mesh = std::make_shared<Mesh>();
  MeshPart p;
  const float pi = 3.14159265358979f;
  for (int r = 0; r <= rings; ++r)
    for (int s = 0; s <= segments; ++s) {
      const float theta = pi * r / rings, phi = 2.0f * pi * s / segments;
      const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi));
      p.positions.push_back(radius * n);
      p.normals.push_back(n);
    }
  auto at = [&](int r, int s) { return static_cast<std::uint32_t>(r * (segments + 1) + s); };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s)
      p.indices.insert(p.indices.end(), {at(r, s), at(r, s + 1), at(r + 1, s + 1), at(r, s), at(r + 1, s + 1), at(r + 1, s)});
  mesh->parts().push_back(std::move(p));
  return mesh;
}

void setJson(Processor& p, const std::string& id, const nlohmann::json& v) {
  if (auto err = p.property(id)->fromJson(v)) {
    std::fprintf(stderr, "bench_geometry: %s: %s\n", id.c_str(), err->c_str());
    std::exit(1);
  }
}

void report(const char* name, const Timing& t, const std::string& extra) {
  std::printf("%-14s %9.1f ms wall %9.1f ms cpu   %s\n", name, 1e3 * t.wall, 1e3 * t.cpu, extra.c_str());
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 5;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--rounds") == 0 && i + 1 < argc) rounds = std::max(1, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr, "usage: bench_geometry [--rounds N]\n");
      return 2;
    }
  }
  auto context = gl::createHeadlessContext();
  gl::VolumeTextures textures;
  EvaluationContext ctx;
  ctx.gl = context.get();
  ctx.volumeTextures = &textures;
  double load[3] = {0, 0, 0};
  if (getloadavg(load, 3) == 3) std::printf("load average %.2f %.2f %.2f; %d rounds, best of each\n", load[0], load[1], load[2], rounds);

  {  // iso_256
    Network net;
    net.add(std::make_unique<GivenVolume>(makePhantom(Phantom::GolfBall, 256).step(0)), "source");
    auto& iso = net.add(std::make_unique<IsoSurfaceExtractor>(), "iso");
    auto& sink = static_cast<MeshSink&>(net.add(std::make_unique<MeshSink>(), "sink"));
    net.connect("source.volume", "iso.volume");
    net.connect("iso.mesh", "sink.mesh");
    Evaluator evaluator(net);
    const Timing t = best(rounds, [&](int r) {
      setJson(iso, "iso_value", 0.5 + 0.001 * r);  // a new level: a new extraction
      evaluator.evaluate(ctx);
    });
    report("iso_256", t, std::to_string(sink.triangles) + " triangles");
  }

  {  // render_1m
    Network net;
    auto mesh = sphere(500, 1000, 60.0f);
    net.add(std::make_unique<GivenMesh>(mesh), "mesh");
    auto& renderer = net.add(std::make_unique<GeometryRenderer>(), "renderer");
    auto& canvas = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas"));
    net.connect("mesh.mesh", "renderer.mesh");
    net.connect("renderer.image", "canvas.image");
    canvas.setSize({512, 512});
    Evaluator evaluator(net);
    const Timing first = best(1, [&](int) { evaluator.evaluate(ctx); });
    const Timing t = best(rounds, [&](int r) {
      Camera c;
      c.eye = {40.0f * r, 0.0f, 300.0f};
      setJson(renderer, "camera", c);
      evaluator.evaluate(ctx);
    });
    report("render_1m", t, std::to_string(mesh->triangleCount()) + " triangles at 512x512; first frame with upload " +
                               std::to_string(static_cast<int>(1e3 * first.wall)) + " ms");
  }

  {  // organ_vs_dvr
    Network net;
    net.add(std::make_unique<GivenVolume>(makePhantom(Phantom::Heart, 128).step(0)), "source");
    auto& iso = net.add(std::make_unique<IsoSurfaceExtractor>(), "lungs");
    auto& renderer = net.add(std::make_unique<GeometryRenderer>(), "renderer");
    auto& raycaster = net.add(std::make_unique<RayCaster>(), "raycaster");
    auto& canvasMesh = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas_mesh"));
    auto& canvasDvr = static_cast<Canvas&>(net.add(std::make_unique<Canvas>(), "canvas_dvr"));
    net.connect("source.volume", "lungs.volume");
    net.connect("lungs.mesh", "renderer.mesh");
    net.connect("renderer.image", "canvas_mesh.image");
    net.connect("source.volume", "raycaster.volume");
    net.connect("raycaster.image", "canvas_dvr.image");
    canvasMesh.setSize({512, 512});
    canvasDvr.setSize({512, 512});
    setJson(iso, "mode", "label");
    setJson(iso, "label", 12);
    setJson(iso, "label_tolerance", 4);
    setJson(iso, "smoothing", 2);
    Evaluator evaluator(net);
    evaluator.evaluate(ctx);  // extraction, upload, packing: not timed
    auto frame = [&](Processor& p) {
      return best(rounds, [&](int r) {
        Camera c;
        c.eye = {30.0f * r, 100.0f, 760.0f};
        setJson(p, "camera", c);
        evaluator.evaluate(ctx);
      });
    };
    const Timing mesh = frame(renderer);
    const Timing dvr = frame(raycaster);
    report("organ_mesh", mesh, "heart phantom lungs (" +
                                   std::to_string(static_cast<const MeshOutport*>(iso.outport("mesh"))->data()->triangleCount()) +
                                   " triangles), 512x512");
    report("organ_dvr", dvr, "RayCaster DVR of the same 128^3 heart, same view");
  }
  return 0;
}
