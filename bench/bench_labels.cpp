// bench_labels: what a segmentation costs next to the intensity rendering
// it replaces, for issue 23's targets:
//   - LabelRenderer crisp (the voxel walk) at most 1.3x the RayCaster's DVR
//     of the intensity volume of the same grid, same camera and picture;
//   - LabelToMesh's surfaces of all L labels at most 2x one label's: the
//     labels share one pass over the volume, not L scans.
// The heart phantom (intensities) and heart-labels (its tissues as a label
// map, the same grid and steps) at step 0. Not a test: run it by hand on an
// idle machine (docs/performance.md), or through scripts/bench.sh.
//
//   build/bin/bench_labels [--rounds N] [--size S] [--image PIXELS] [--tsv FILE]
//
// (defaults: 5 rounds, 256^3, 512 x 512. --tsv appends "extra" lines for
// scripts/bench.sh.) Rendering: both Phong-shaded along -z with a narrow
// field of view, the RayCaster at its default sampling rate with its
// empty-space skipping (as a user gets it) and without it, the crisp walk
// with its own; the crisp walk through two layers (heart-infarct: the
// tissues and an infarct overlapping the myocardium); also LabelRenderer
// smooth for reference. Rounds are interleaved; the best wall time of each case is
// kept with its process CPU time. Surfaces: labelSurfaces() (no GL) with
// the default smoothing (sigma 1 voxel) for the whole table, and for each
// label alone; the ratio is against the most expensive single label.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "labels/label_renderer/label_renderer.h"
#include "labels/label_to_mesh/label_surfaces.h"
#include "phantoms/phantom.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"

#include "bench_pipeline.h"
#include "bench_timing.h"

using namespace voxflow;
using bench::measure;
using bench::Pipeline;
using bench::Timing;

int main(int argc, char** argv) {
  const bench::Options o = bench::parseOptions(argc, argv, 16);
  const int rounds = o.rounds, volumeSize = o.volumeSize, imageSide = o.imageSide;
  const std::string& tsvPath = o.tsvPath;
  const glm::ivec2 imageSize{imageSide, imageSide};
  std::unique_ptr<gl::Context> context = gl::createHeadlessContext();
  std::printf("GL: %s\n", context->description().c_str());
  const auto intensity = makePhantom(Phantom::Heart, volumeSize).step(0);
  const auto labels = makePhantom(Phantom::HeartLabels, volumeSize).step(0);
  // The same tissues with an infarct in a second layer (overlapping segments).
  const auto layered = makePhantom(Phantom::HeartInfarct, volumeSize).step(0);
  std::printf("volumes: heart %d^3 uint8 (intensity) and heart-labels %d^3 (%zu labels); image %dx%d\n", volumeSize,
              volumeSize, labels->labels()->labels().size(), imageSize.x, imageSize.y);

  gl::VolumeTextures textures;
  EvaluationContext ctx;
  ctx.gl = context.get();
  ctx.volumeTextures = &textures;
  Camera cam;
  const float half = 0.5f * intensity->worldExtent().x;
  cam.fovY = 5.0f;
  cam.eye = {0.0f, 0.0f, half + half / std::tan(glm::radians(cam.fovY * 0.5f))};
  cam.farPlane = 20000.0f;

  auto dvrPipeline = [&](bool skipEmptySpace) {
    Pipeline p(intensity, std::make_unique<RayCaster>(), imageSize);
    p.set("camera", cam);
    p.set("mode", "dvr");
    p.set("shading", "phong");
    p.set("transfer_function", "phantom");
    p.set("skip_empty_space", skipEmptySpace);
    return p;
  };
  Pipeline dvr = dvrPipeline(true);
  // Every sample taken: what a walk without skipping is up against.
  Pipeline dvrEverySample = dvrPipeline(false);
  Pipeline crisp(labels, std::make_unique<LabelRenderer>(), imageSize);
  crisp.set("camera", cam);
  crisp.set("surface", "crisp");
  Pipeline crispLayers(layered, std::make_unique<LabelRenderer>(), imageSize);
  crispLayers.set("camera", cam);
  crispLayers.set("surface", "crisp");
  Pipeline smooth(labels, std::make_unique<LabelRenderer>(), imageSize);
  smooth.set("camera", cam);
  smooth.set("surface", "smooth");
  struct Case {
    const char* name;
    Pipeline* pipeline;
    Timing best;
  };
  std::vector<Case> cases{{"RayCaster DVR phong", &dvr, {}},
                          {"LabelRenderer crisp phong", &crisp, {}},
                          {"RayCaster DVR phong, no skipping", &dvrEverySample, {}},
                          {"LabelRenderer crisp, 2 layers", &crispLayers, {}},
                          {"LabelRenderer smooth phong", &smooth, {}}};
  for (Case& c : cases) c.pipeline->frame(ctx);  // programs built, volumes uploaded (not timed)
  for (int r = 0; r < rounds; ++r) {
    for (Case& c : cases) {
      c.pipeline->renderer->invalidate();
      measure(c.best, [&] { c.pipeline->frame(ctx); });
    }
    std::fprintf(stderr, "rendering round %d/%d done\n", r + 1, rounds);
  }

  // Surfaces: the whole table, then each label alone.
  const LabelTable& table = *labels->labels();
  Timing all;
  std::size_t triangles = 0;
  for (int r = 0; r < rounds; ++r)
    measure(all, [&] {
      const auto s = labelSurfaces(*labels, table, 1.0f);
      triangles = 0;
      for (const auto& l : s) triangles += l.part.indices.size() / 3;
    });
  struct Single {
    std::string name;
    Timing best;
  };
  std::vector<Single> singles;
  for (const Label& l : table.labels()) {
    const LabelTable one({l});
    Single s{l.name, {}};
    for (int r = 0; r < rounds; ++r) measure(s.best, [&] { labelSurfaces(*labels, one, 1.0f); });
    singles.push_back(s);
  }
  std::fprintf(stderr, "surfaces done\n");

  std::ofstream tsv;
  if (!tsvPath.empty()) tsv.open(tsvPath, std::ios::app);
  auto extra = [&](const std::string& what, double ratio, const char* target) {
    if (!tsv.is_open()) return;
    char value[32];
    std::snprintf(value, sizeof value, "%.2fx", ratio);
    tsv << "extra " << what << '\t' << value << '\t' << target << '\n';
  };
  std::printf("\n%-30s %12s %12s %10s\n", "rendering (best of rounds)", "wall ms", "cpu ms", "/ DVR");
  for (const Case& c : cases)
    std::printf("%-30s %12.1f %12.1f %9.2fx\n", c.name, c.best.wallMs, c.best.cpuMs, c.best.wallMs / cases[0].best.wallMs);
  extra("LabelRenderer crisp / RayCaster DVR", cases[1].best.wallMs / cases[0].best.wallMs, "<= 1.3x");
  std::printf("\n%-30s %12s %12s\n", "surfaces, sigma 1 (best)", "wall ms", "cpu ms");
  std::printf("%-30s %12.1f %12.1f  (%zu labels, %zu triangles)\n", "all labels", all.wallMs, all.cpuMs,
              table.labels().size(), triangles);
  double worst = 0.0;
  for (const Single& s : singles) {
    std::printf("%-30s %12.1f %12.1f\n", ("  " + s.name + " alone").c_str(), s.best.wallMs, s.best.cpuMs);
    worst = std::max(worst, s.best.wallMs);
  }
  std::printf("all labels / the most expensive label alone: %.2fx\n", all.wallMs / worst);
  extra("LabelToMesh all labels / one label (the largest)", all.wallMs / worst, "<= 2x");
  std::printf("targets (issue 23): crisp at most 1.3x DVR; all labels at most 2x one label\n");
  return 0;
}
