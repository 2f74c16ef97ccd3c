// bench_multichannel: the frame time of four channels against one, at the
// same volume size and picture: the RayCaster on a one-channel volume
// against the MultiChannelRayCaster on a four-channel volume of the same
// grid (each channel a copy of the one channel, each with the same transfer
// function), into 512 x 512, front face filling the view. Issue 23's target:
// four channels at most 2.5x one channel. Not a test: run it by hand on an
// idle machine (docs/performance.md), or through scripts/bench.sh.
//
//   build/bin/bench_multichannel [--rounds N] [--size S] [--image PIXELS] [--tsv FILE]
//
// (defaults: 5 rounds, a 256^3 heart phantom, 512 x 512; --tsv appends one
// "extra" line per pair, "extra <case>\t<ratio>x\t<= 2.5x", for scripts/bench.sh.)
//
// Pairs, each at the RayCaster's bench sampling rate (400 samples along the
// axis): DVR phong / over phong, DVR none / over none, DVR phong / sum
// phong, MIP / max. The RayCaster runs without empty-space skipping, which
// the multi-channel ray caster does not have, so both take every sample.
// Rounds are interleaved (one frame of every case per round) and the best
// (lowest) wall time of each case is kept, with its process CPU time. Last,
// the lit frame after a transfer function edit, which makes the
// multi-channel caster's packed gradient again (no target).
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "phantoms/phantom.h"
#include "volume/multichannel_raycaster/multichannel_raycaster.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/volume_textures.h"

#include "bench_pipeline.h"
#include "bench_timing.h"

using namespace voxflow;

namespace {

using bench::measure;
using bench::Pipeline;
using bench::Timing;

// `channels` interleaved copies of the one-channel `v`.
std::shared_ptr<const Volume> copies(const Volume& v, int channels) {
  const auto src = v.bytes();
  const std::size_t n = v.voxelCount();
  std::vector<std::byte> bytes(n * static_cast<std::size_t>(channels));
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < channels; ++c) bytes[i * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)] = src[i];
  auto out = std::make_shared<Volume>(v.dimensions(), v.voxelType(), channels, std::move(bytes), v.spacing());
  out->setModelToWorld(v.modelToWorld());
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const bench::Options o = bench::parseOptions(argc, argv, 8);
  const int rounds = o.rounds, volumeSize = o.volumeSize, imageSide = o.imageSide;
  const std::string& tsvPath = o.tsvPath;
  const glm::ivec2 imageSize{imageSide, imageSide};
  const float rate = 400.0f / static_cast<float>(volumeSize);

  std::unique_ptr<gl::Context> context = gl::createHeadlessContext();
  std::printf("GL: %s\n", context->description().c_str());
  const auto one = makePhantom(Phantom::Heart, volumeSize).step(0);
  const auto four = copies(*one, 4);
  std::printf("volume: heart phantom %d^3 uint8, 1 channel and 4 channels; image %dx%d; sampling rate %.4f/voxel\n",
              volumeSize, imageSize.x, imageSize.y, rate);

  gl::VolumeTextures textures;
  EvaluationContext ctx;
  ctx.gl = context.get();
  ctx.volumeTextures = &textures;

  // Along -z, a narrow field of view: (nearly) every ray runs front face to back face.
  Camera cam;
  const float half = 0.5f * one->worldExtent().x;
  cam.fovY = 5.0f;
  cam.eye = {0.0f, 0.0f, half + half / std::tan(glm::radians(cam.fovY * 0.5f))};
  cam.farPlane = 20000.0f;

  Pipeline single(one, std::make_unique<RayCaster>(), imageSize);
  Pipeline multi(four, std::make_unique<MultiChannelRayCaster>(), imageSize);
  single.set("camera", cam);
  single.set("sampling_rate", rate);
  single.set("skip_empty_space", false);
  single.set("transfer_function", "phantom");
  multi.set("camera", cam);
  multi.set("sampling_rate", rate);
  for (int c = 0; c < 4; ++c) multi.set("transfer_function_" + std::to_string(c), "phantom");

  struct Pair {
    std::string name;
    std::string mode, shading;     // the RayCaster's
    std::string combine;           // the MultiChannelRayCaster's (its shading is the RayCaster's)
    Timing one, four;
  };
  std::vector<Pair> pairs{{"DVR phong / over phong", "dvr", "phong", "over", {}, {}},
                          {"DVR none / over none", "dvr", "none", "over", {}, {}},
                          {"DVR phong / sum phong", "dvr", "phong", "sum", {}, {}},
                          {"MIP / max", "mip", "none", "max", {}, {}}};
  auto select = [&](const Pair& p) {
    single.set("mode", p.mode);
    single.set("shading", p.shading);
    multi.set("combine", p.combine);
    multi.set("shading", p.shading);
  };
  for (const Pair& p : pairs) {  // build every variant and upload both volumes once (not timed)
    select(p);
    single.frame(ctx);
    multi.frame(ctx);
  }
  for (int r = 0; r < rounds; ++r) {
    for (Pair& p : pairs) {
      select(p);
      single.frame(ctx);  // rebuilds the variant's program (not timed below)
      multi.frame(ctx);
      single.renderer->invalidate();
      measure(p.one, [&] { single.frame(ctx); });
      multi.renderer->invalidate();
      measure(p.four, [&] { multi.frame(ctx); });
    }
    std::fprintf(stderr, "round %d/%d done\n", r + 1, rounds);
  }

  std::ofstream tsv;
  if (!tsvPath.empty()) tsv.open(tsvPath, std::ios::app);
  std::printf("\n%-24s %14s %14s %14s %14s %8s %8s\n", "case (best of rounds)", "1 ch wall ms", "1 ch cpu ms",
              "4 ch wall ms", "4 ch cpu ms", "ratio", "(cpu)");
  for (const Pair& p : pairs) {
    const double ratio = p.four.wallMs / p.one.wallMs, cpuRatio = p.four.cpuMs / p.one.cpuMs;
    std::printf("%-24s %14.1f %14.1f %14.1f %14.1f %7.2fx %7.2fx\n", p.name.c_str(), p.one.wallMs, p.one.cpuMs,
                p.four.wallMs, p.four.cpuMs, ratio, cpuRatio);
    if (tsv.is_open()) {
      char value[32];
      std::snprintf(value, sizeof value, "%.2fx", ratio);
      tsv << "extra 4 channels / 1 channel, " << p.name << '\t' << value << '\t' << "<= 2.5x" << '\n';
    }
  }
  std::printf("target (issue 23): 4 channels at most 2.5x one channel\n");

  // A transfer function edit while lit: the frame makes the channels'
  // weighted gradient again (one compute pass over the volume) before it
  // draws. Reported, no target.
  select(pairs[0]);
  // Two functions that differ only in a key's colour, so both pictures take
  // the same work.
  const nlohmann::json phantom = multi.renderer->property("transfer_function_0")->toJson();
  nlohmann::json recoloured = phantom;
  recoloured.back()["color"][0] = recoloured.back()["color"][0].get<float>() * 0.5f;
  const auto& caster = static_cast<const MultiChannelRayCaster&>(*multi.renderer);
  const int packsBefore = caster.gradientPackCount();
  Timing edited;
  for (int r = 0; r < rounds; ++r) {
    multi.set("transfer_function_0", r % 2 == 0 ? recoloured : phantom);
    measure(edited, [&] { multi.frame(ctx); });
  }
  std::printf("over phong, the frame after a transfer function edit (%d gradients made in %d frames): %.1f ms "
              "wall, %.1f ms cpu\n",
              caster.gradientPackCount() - packsBefore, rounds, edited.wallMs, edited.cpuMs);
  return 0;
}
