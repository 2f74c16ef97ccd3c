// bench_raycaster: frame time and samples per second of the RayCaster (DVR,
// MIP, isosurface) on a 256^3 uint8 volume into 512 x 512 at about 400
// samples per ray, against a bare fragment-shader ray march of the same size
// measured in the same run. Not a test: run it by hand (docs/performance.md).
//
//   build/bin/bench_raycaster [--rounds N] [--size S] [--image PIXELS] [--only TEXT]
//                             [--tsv FILE] [--images DIR]
//
// (defaults: 5 rounds, a 256^3 volume, a 512 x 512 image, every case; --only
// keeps the RayCaster cases whose name contains TEXT; --tsv appends one line
// "case<TAB>wall ms<TAB>cpu ms<TAB>samples" per row for scripts/bench.sh;
// --images saves each RayCaster case's last image as DIR/raycaster-<slug>.png).
//
// Every case is run `rounds` times, interleaved (bare, RayCaster cases, bare,
// ...), so that load from other processes hits all alike; the best (lowest)
// time of each case is reported, with the process CPU time of that frame
// (llvmpipe's threads included), which shared machines disturb less than
// wall time.
//
// Samples: the bare loop takes exactly 400 per pixel. For the RayCaster the
// count is the number of sample positions on each pixel's ray inside the
// volume, computed here on the CPU with the RayCaster's own ray set-up
// (entry/exit, step); early ray termination (DVR) and first-hit exit (ISO)
// take fewer, so those rows give "samples" as the positions the ray would
// have without them. The "every sample" DVR case uses a transfer function too
// faint to terminate any ray, so there every counted sample is taken.
#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cctype>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "base/canvas/canvas.h"
#include "volume/raycaster/raycaster.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/fullscreen_pass.h"
#include "voxflow/gl/render_target.h"
#include "voxflow/gl/shader_sources.h"
#include "voxflow/gl/volume_textures.h"
#include "voxflow/graph/network.h"
#include "voxflow/data/image.h"
#include "phantoms/phantom.h"
#include "voxflow/graph/processor.h"
#include "voxflow/ports/volume_port.h"

#include "bench_timing.h"

using namespace voxflow;

namespace {

using bench::measure;
using bench::Timing;

// The volume handed to the RayCaster by a processor of our own, so the bench
// controls exactly which Volume (and texture) is used.
class FixedVolume : public Processor {
 public:
  static const ProcessorInfo processorInfo;
  explicit FixedVolume(std::shared_ptr<const Volume> v) : Processor(processorInfo), volume_(std::move(v)) {
    addPort(out_);
  }
  void setVolume(std::shared_ptr<const Volume> v) {
    if (v == volume_) return;
    volume_ = std::move(v);
    invalidate();
  }

 protected:
  void process(EvaluationContext&) override { out_.setData(volume_); }

 private:
  std::shared_ptr<const Volume> volume_;
  VolumeOutport out_{"volume"};
};
const ProcessorInfo FixedVolume::processorInfo{"FixedVolume", "Fixed volume", "Bench", "a given volume"};

// Sample positions of every pixel's ray, as raycaster.frag places them.
double countSamples(const Camera& cam, const Volume& volume, glm::ivec2 size, float rate) {
  const glm::mat4 toModel = glm::inverse(volume.modelToWorld());
  const float step = RayCaster::stepLength(volume.modelToWorld(), volume.dimensions(), rate);
  const float aspect = static_cast<float>(size.x) / static_cast<float>(size.y);
  double total = 0.0;
  for (int y = 0; y < size.y; ++y) {
    for (int x = 0; x < size.x; ++x) {
      const glm::vec3 dir = cam.rayDirection({(x + 0.5f) / size.x, (y + 0.5f) / size.y}, aspect);
      const float cosAngle = glm::dot(dir, cam.forward());
      const glm::vec3 o = glm::vec3(toModel * glm::vec4(cam.eye, 1.0f));
      const glm::vec3 d = glm::mat3(toModel) * dir;
      float tEnter = cam.nearPlane / cosAngle, tExit = cam.farPlane / cosAngle;
      for (int i = 0; i < 3; ++i) {
        const float di = std::abs(d[i]) < 1e-20f ? 1e-20f : d[i];
        float a = -o[i] / di, b = (1.0f - o[i]) / di;
        tEnter = std::max(tEnter, std::min(a, b));
        tExit = std::min(tExit, std::max(a, b));
      }
      const float span = tExit - tEnter;
      if (span > 0.0f) total += std::max(0.0, std::ceil(span / step - 0.5));
    }
  }
  return total;
}

// The bare loop: straight through the volume along -z, one fetch and a max
// per step; UNROLL samples per loop trip (1: the plain loop of the issue's
// reference figure; 8: the trip structure the RayCaster's loops use).
const char* kBareShader = R"(
in vec2 texCoord;
uniform sampler3D volume;
uniform sampler2D table;
uniform int steps;
layout(location = 0) out vec4 color;
layout(location = 1) out float depth;
void main() {
  vec3 p = vec3(texCoord, 1.0);
  vec3 d = vec3(0.0, 0.0, -1.0 / float(steps));
  float m = 0.0;
  for (int i = 0; i < steps; i += UNROLL) {
    for (int k = 0; k < UNROLL; ++k) {
#if defined(TABLE)
      // Plus one lookup in a 4096-entry table read nearest, as the
      // RayCaster's transfer function: the floor of post-classified DVR.
      float v = texture(volume, p).CHANNEL;
      m = max(m, v + texture(table, vec2(v * 0.99975 + 0.000122, 0.5)).a);
#else
      m = max(m, texture(volume, p).CHANNEL);
#endif
#if defined(BREAK)
      // An exit test per sample that never fires (the loop shape kUnroll avoids).
      if (m > 2.0) break;
#endif
      p += d;
    }
  }
  color = vec4(m, m, m, 1.0);
  depth = 0.5;
}
)";

// "RayCaster DVR phong, every sample" -> "dvr-phong-every-sample".
std::string slug(const std::string& name) {
  std::string out;
  for (char c : name.substr(name.rfind("RayCaster ", 0) == 0 ? 10 : 0)) {
    if (std::isalnum(static_cast<unsigned char>(c))) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    else if (!out.empty() && out.back() != '-') out += '-';
  }
  while (!out.empty() && out.back() == '-') out.pop_back();
  return out;
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 5;
  int volumeSize = 256;
  int imageSide = 512;
  std::string only;  // case names containing this (all when empty)
  std::string tsvPath, imageDir;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--rounds") && i + 1 < argc) rounds = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--size") && i + 1 < argc) volumeSize = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--image") && i + 1 < argc) imageSide = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
    else if (!std::strcmp(argv[i], "--tsv") && i + 1 < argc) tsvPath = argv[++i];
    else if (!std::strcmp(argv[i], "--images") && i + 1 < argc) imageDir = argv[++i];
    else {
      std::fprintf(stderr,
                   "usage: %s [--rounds N] [--size S] [--image PIXELS] [--only TEXT] [--tsv FILE] [--images DIR]\n",
                   argv[0]);
      return 2;
    }
  }
  const glm::ivec2 imageSize{imageSide, imageSide};
  const int bareSteps = 400;
  const float rate = 400.0f / static_cast<float>(volumeSize);  // 400 samples along the axis

  std::unique_ptr<gl::Context> context = gl::createHeadlessContext();
  std::printf("GL: %s\n", context->description().c_str());
  const auto volume = makePhantom(Phantom::Heart, volumeSize).step(0);
  std::printf("volume: heart phantom %d^3 uint8, %.0f mm; image %dx%d; sampling rate %.4f/voxel\n", volumeSize,
              volume->worldExtent().x, imageSize.x, imageSize.y, rate);

  gl::VolumeTextures textures;
  EvaluationContext ctx;
  ctx.gl = context.get();
  ctx.volumeTextures = &textures;

  // The RayCaster network: FixedVolume -> RayCaster -> Canvas.
  // The sparse volume of the empty-space skipping cases: the vessels phantom
  // (thin tubes in empty space), same size.
  const auto vessels = makePhantom(Phantom::Vessels, volumeSize).step(0);
  auto network = std::make_unique<Network>();
  auto* source = static_cast<FixedVolume*>(&network->add(std::make_unique<FixedVolume>(volume), "source"));
  auto* raycaster = static_cast<RayCaster*>(&network->add(std::make_unique<RayCaster>(), "raycaster"));
  auto* canvas = static_cast<Canvas*>(&network->add(std::make_unique<Canvas>(), "canvas"));
  network->connect("source.volume", "raycaster.volume");
  network->connect("raycaster.image", "canvas.image");
  canvas->setSize(imageSize);
  // Along -z, a narrow field of view so that (nearly) every pixel's ray runs
  // front face to back face: the front face just fills the view.
  auto cameraFor = [](const Volume& v) {
    Camera c;
    const float half = 0.5f * v.worldExtent().x;
    c.fovY = 5.0f;
    c.eye = {0.0f, 0.0f, half + half / std::tan(glm::radians(c.fovY * 0.5f))};
    c.farPlane = 20000.0f;
    return c;
  };
  const Camera cam = cameraFor(*volume);
  auto set = [&](const char* prop, const nlohmann::json& value) {
    if (auto err = raycaster->property(prop)->fromJson(value)) {
      std::fprintf(stderr, "%s: %s\n", prop, err->c_str());
      std::exit(1);
    }
  };
  set("camera", cam);
  set("sampling_rate", rate);
  set("skip_empty_space", false);
  Evaluator evaluator(*network);
  const auto warm = [&] {
    evaluator.evaluate(ctx);
    if (!raycaster->status().isReady()) {
      std::fprintf(stderr, "RayCaster: %s\n", raycaster->status().toString().c_str());
      std::exit(1);
    }
  };
  auto since = [](std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
  };
  auto t0 = std::chrono::steady_clock::now();
  textures.get(volume);
  glFinish();
  std::printf("upload of the volume texture: %.0f ms\n", since(t0));
  t0 = std::chrono::steady_clock::now();
  warm();  // builds the DVR program, packs the volume, renders
  const double firstFrame = since(t0);
  raycaster->invalidate(InvalidationLevel::InvalidResources);
  t0 = std::chrono::steady_clock::now();
  warm();  // builds the program again and renders, no packing
  const double rebuiltFrame = since(t0);
  raycaster->invalidate();
  t0 = std::chrono::steady_clock::now();
  warm();  // renders only
  const double plainFrame = since(t0);
  std::printf("first frame %.0f ms = packing %.0f ms + program build %.0f ms + frame %.0f ms\n", firstFrame,
              firstFrame - rebuiltFrame, rebuiltFrame - plainFrame, plainFrame);
  const double raySamples = countSamples(cam, *volume, imageSize, rate);
  std::printf("RayCaster samples per frame: %.1f M (%.0f per pixel on average)\n", raySamples / 1e6,
              raySamples / (imageSize.x * imageSize.y));

  struct Case {
    std::string name;
    std::string mode;
    nlohmann::json tf;
    std::string shading = "phong";
    Timing best;
    bool skip = true;
    std::shared_ptr<const Volume> volume;
  };
  // A transfer function too faint for any ray to reach the termination
  // opacity: every sample is taken and composited.
  const nlohmann::json faint = nlohmann::json::array(
      {{{"pos", 0.0}, {"color", {0.0, 0.0, 0.0, 0.0}}}, {{"pos", 0.1}, {"color", {0.8, 0.6, 0.5, 0.001}}},
       {{"pos", 1.0}, {"color", {1.0, 1.0, 1.0, 0.004}}}});
  std::vector<Case> cases;
  auto addCase = [&](std::string name, std::string mode, nlohmann::json tf, std::string shading = "phong",
                     bool skip = true, std::shared_ptr<const Volume> v = nullptr) {
    cases.push_back(Case{std::move(name), std::move(mode), std::move(tf), std::move(shading), Timing{}, skip,
                         v ? v : volume});
  };
  // The per-sample cases: every sample is taken (the faint function, MIP,
  // and ISO without a hit before the heart), so skipping would only
  // measure the volume, not the sample; they run without it.
  addCase("RayCaster MIP", "mip", "phantom", "phong", false);
  addCase("RayCaster DVR phong, every sample", "dvr", faint, "phong", false);
  addCase("RayCaster DVR none, every sample", "dvr", faint, "none", false);
  addCase("RayCaster DVR phong, preset phantom", "dvr", "phantom", "phong", false);
  addCase("RayCaster ISO phong", "iso", "phantom", "phong", false);
  // Empty-space skipping: on the dense heart (the cost of looking) and the
  // sparse vessels (the gain), each with and without.
  addCase("heart DVR phong every sample, skipping", "dvr", faint, "phong", true);
  addCase("heart DVR none every sample, skipping", "dvr", faint, "none", true);
  addCase("heart DVR phong, skipping", "dvr", "phantom", "phong", true);
  addCase("heart MIP, skipping", "mip", "phantom", "phong", true);
  addCase("heart MIP, no skipping", "mip", "phantom", "phong", false);
  addCase("vessels DVR phong, skipping", "dvr", "phantom", "phong", true, vessels);
  addCase("vessels DVR phong, no skipping", "dvr", "phantom", "phong", false, vessels);
  addCase("vessels MIP, skipping", "mip", "phantom", "phong", true, vessels);
  addCase("vessels MIP, no skipping", "mip", "phantom", "phong", false, vessels);
  std::erase_if(cases, [&](const Case& c) { return c.name.find(only) == std::string::npos; });
  auto select = [&](const Case& c) {
    source->setVolume(c.volume);
    set("camera", cameraFor(*c.volume));
    set("mode", c.mode);
    set("shading", c.shading);
    set("transfer_function", c.tf);
    set("skip_empty_space", c.skip);
  };
  for (auto& c : cases) {  // build each variant once (not timed)
    select(c);
    warm();
  }

  // The bare loops, on the volume's own R8 texture and on the RayCaster's packed RGBA8 one.
  gl::RenderTarget target(imageSize.x, imageSize.y);
  gl::FullscreenPass pass;
  auto bareProgram = [&](const std::string& channel, int unroll = 1, bool table = false, bool withBreak = false) {
    const auto sources = gl::ShaderSources::fromStrings({{"bare.frag", replaced(kBareShader, "CHANNEL", channel)}});
    std::vector<std::string> defines{"UNROLL " + std::to_string(unroll)};
    if (table) defines.push_back("TABLE");
    if (withBreak) defines.push_back("BREAK");
    gl::Program p = gl::buildProgram(sources, gl::kFullscreenVertexShader, "bare.frag", defines);
    p.setSampler("volume", 0);
    p.setSampler("table", 1);
    p.setUniform("steps", bareSteps);
    return p;
  };
  gl::Program bareR8 = bareProgram("r");
  gl::Program bareRgba8 = bareProgram("a");
  gl::Program bareR8Unrolled = bareProgram("r", 8);
  gl::Program bareR8Table = bareProgram("r", 8, true);
  gl::Program bareRgba8Table = bareProgram("a", 8, true);
  gl::Program bareR8Break = bareProgram("r", 1, false, true);
  gl::Texture table = gl::Texture::create2D(GL_RGBA8, {4096, 1});
  table.setFilter(GL_NEAREST, GL_NEAREST);
  table.setWrap(GL_CLAMP_TO_EDGE);
  {
    std::vector<std::uint8_t> texels(4096 * 4);
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<std::uint8_t>(i * 7);
    table.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
  }
  // The same table as RGBA32F (the format MIP and ISO read once per pixel).
  gl::Texture table32 = gl::Texture::create2D(GL_RGBA32F, {4096, 1});
  table32.setFilter(GL_NEAREST, GL_NEAREST);
  table32.setWrap(GL_CLAMP_TO_EDGE);
  {
    std::vector<float> texels(4096 * 4);
    for (std::size_t i = 0; i < texels.size(); ++i) texels[i] = static_cast<float>(i % 251) / 251.0f;
    table32.upload(GL_RGBA, GL_FLOAT, std::span<const float>(texels));
  }
  const gl::Texture& r8 = textures.get(volume);
  // The packed texture: make a second, identical one here (the RayCaster's is private).
  gl::Texture rgba8 = gl::Texture::create3D(GL_RGBA8, volume->dimensions());
  {
    std::vector<std::uint8_t> texels(volume->voxelCount() * 4);
    const auto bytes = volume->bytes();
    for (std::size_t i = 0; i < volume->voxelCount(); ++i) {
      texels[4 * i] = texels[4 * i + 1] = texels[4 * i + 2] = 128;
      texels[4 * i + 3] = static_cast<std::uint8_t>(bytes[i]);
    }
    rgba8.upload(GL_RGBA, GL_UNSIGNED_BYTE, std::span<const std::uint8_t>(texels));
  }
  auto bareFrame = [&](const gl::Program& p, const gl::Texture& t, const gl::Texture* tf = nullptr) {
    return [&, tf] {
      t.bind(0);
      (tf ? *tf : table).bind(1);
      target.clear();
      target.bind();
      pass.draw(p);
      Image image = target.readImage();  // the RayCaster reads back too
      (void)image;
    };
  };
  Timing bareR8Best, bareRgba8Best, bareUnrolledBest, bareR8TableBest, bareRgba8TableBest, bareR8Table32Best,
      bareBreakBest;
  bareFrame(bareR8, r8)();  // warm-up
  bareFrame(bareRgba8, rgba8)();
  bareFrame(bareR8Unrolled, r8)();
  bareFrame(bareR8Table, r8)();
  bareFrame(bareRgba8Table, rgba8)();

  for (int r = 0; r < rounds; ++r) {
    measure(bareR8Best, bareFrame(bareR8, r8));
    for (auto& c : cases) {
      select(c);
      evaluator.evaluate(ctx);  // rebuilds the variant's program if the mode changed (not timed below)
      raycaster->invalidate();
      measure(c.best, [&] { evaluator.evaluate(ctx); });
    }
    measure(bareRgba8Best, bareFrame(bareRgba8, rgba8));
    measure(bareUnrolledBest, bareFrame(bareR8Unrolled, r8));
    measure(bareR8TableBest, bareFrame(bareR8Table, r8));
    measure(bareRgba8TableBest, bareFrame(bareRgba8Table, rgba8));
    measure(bareR8Table32Best, bareFrame(bareR8Table, r8, &table32));
    measure(bareBreakBest, bareFrame(bareR8Break, r8));
    std::fprintf(stderr, "round %d/%d done\n", r + 1, rounds);
  }

  const double bareSamples = static_cast<double>(imageSize.x) * imageSize.y * bareSteps;
  const double bareWallNs = bareR8Best.wallMs * 1e6 / bareSamples;
  const double bareCpuNs = bareR8Best.cpuMs * 1e6 / bareSamples;
  const double rgbaWallNs = bareRgba8Best.wallMs * 1e6 / bareSamples;
  std::ofstream tsv;
  if (!tsvPath.empty()) tsv.open(tsvPath, std::ios::app);
  auto row = [&](const std::string& name, const Timing& t, double samples) {
    if (tsv.is_open()) tsv << name << '\t' << t.wallMs << '\t' << t.cpuMs << '\t' << samples << '\n';
    const double wallNs = t.wallMs * 1e6 / samples, cpuNs = t.cpuMs * 1e6 / samples;
    std::printf("%-38s %8.1f ms %8.1f ms %7.1f M %8.1f M/s %7.2fx %7.2fx %7.2fx\n", name.c_str(), t.wallMs, t.cpuMs,
                samples / 1e6, samples / t.wallMs / 1e3, wallNs / bareWallNs, cpuNs / bareCpuNs, wallNs / rgbaWallNs);
  };
  std::printf("\n%-38s %11s %11s %9s %12s %8s %8s %8s\n", "case (best of rounds)", "frame wall", "frame cpu",
              "samples", "samples/s", "vs bare", "(cpu)", "vs RGBA8");
  row("bare loop, R8 (the volume's texture)", bareR8Best, bareSamples);
  row("bare loop, RGBA8 (packed texture)", bareRgba8Best, bareSamples);
  row("bare loop, R8, 8 samples a trip", bareUnrolledBest, bareSamples);
  row("bare loop, R8 + table fetch", bareR8TableBest, bareSamples);
  row("bare loop, RGBA8 + table fetch", bareRgba8TableBest, bareSamples);
  row("bare loop, R8 + RGBA32F table fetch", bareR8Table32Best, bareSamples);
  row("bare loop, R8, break test per sample", bareBreakBest, bareSamples);
  const double vesselSamples = countSamples(cameraFor(*vessels), *vessels, imageSize, rate);
  for (const auto& c : cases) row(c.name, c.best, c.volume == volume ? raySamples : vesselSamples);
  std::printf("\nvs bare = wall time per sample / that of the bare R8 loop (the target: <= 1.2); (cpu) the same\n"
              "by process CPU time; vs RGBA8 = against the bare loop on the packed texture format.\n");

  if (!imageDir.empty()) {
    std::filesystem::create_directories(imageDir);
    for (const auto& c : cases) {
      select(c);
      warm();
      const auto path = std::filesystem::path(imageDir) / ("raycaster-" + slug(c.name) + ".png");
      writePng(*canvas->image(), path);
      std::printf("image: %s\n", path.c_str());
    }
  }

  network.reset();  // GL objects go while the context is current
  textures.clear();
  return 0;
}
