// voxflow animate: render a workspace's animation frame by frame, to PNGs
// and optionally a video, resumable and stoppable (see animation_manifest.h,
// ffmpeg_pipe.h, stop_signals.h). Each frame is evaluated by RenderSession (render_job.h),
// the evaluation `voxflow render --frame N` does.
#include <charconv>
#include <chrono>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include <unistd.h>

#include "animation_manifest.h"
#include "base/canvas/canvas.h"
#include "cli.h"
#include "ffmpeg_pipe.h"
#include "common/app_setup.h"
#include "render_job.h"
#include "voxflow/gl/egl_context.h"
#include "voxflow/gl/errors.h"
#include "stop_signals.h"
#include "voxflow/data/image.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow animate WORKSPACE --out DIR [--format png|mp4|webm|gif] [--fps F] [--frames A:B] [--size WxH] [--resume] [--set PROC.PROP=VALUE]... [--plugin F]... [--python F.py]...

Renders the workspace's "animation" section: for every frame and canvas
DIR/<canvas>-00000.png (each written atomically; frame N is the picture
'voxflow render --frame N' gives), and with --format mp4|webm|gif also
DIR/<canvas>.<format>, encoded by the ffmpeg program while the frames render
(odd sizes padded to even). DIR/animation.json records what was asked and
which frames are done.

  --format F     png (default): frames only; mp4 (H.264), webm (VP9), gif: a video too
  --fps F        frames per second instead of the animation's own
  --frames A:B   only frames A to B, both included (frame 0 is time 0)
  --size WxH     render every canvas at this size
  --resume       keep the frames DIR already has and render the missing ones; refused
                 when the workspace, its animation or these options changed
  --set P=V      set a property before rendering (repeatable), as 'voxflow render' does;
                 an animated property takes its track's value in every frame

Ctrl-C (SIGINT) or SIGTERM finishes the current frame, closes the video and
exits with status 130; --resume continues from there.
)";

int parseCount(const std::string& text, const std::string& what) {
  int n = -1;
  auto r = std::from_chars(text.data(), text.data() + text.size(), n);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 0)
    throw UsageError(what + " expects frame numbers >= 0, got '" + text + "'");
  return n;
}

std::string fileBytes(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// What an export killed outright (SIGKILL, a power cut) leaves behind: the
// temporary files of atomic writes (.NAME.tmp-PID-N) and a video's
// .partial. Removed before an export starts, so the folder holds only
// complete files.
void removeLeftovers(const std::filesystem::path& dir, const std::vector<std::string>& canvases) {
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    bool ours = false;
    if (const auto tmp = name.find(".tmp-"); name.starts_with(".") && tmp != std::string::npos) {
      const std::string target = name.substr(1, tmp - 1);
      ours = target == AnimationManifest::pathIn(dir).filename().string();
      for (const auto& id : canvases)
        ours = ours || (target.size() == id.size() + 10 && target.starts_with(id + "-") && target.ends_with(".png"));
    } else if (name.ends_with(".partial")) {
      for (const auto& id : canvases) ours = ours || name.starts_with(id + ".");
    }
    if (ours) std::filesystem::remove(entry.path(), ec);
  }
}

}  // namespace

int animateCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python", "--out", "--size", "--set", "--format", "--fps", "--frames"},
                              {"--resume"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one WORKSPACE file");
  if (!options.out) throw UsageError("needs --out DIR (the folder for the frames)");
  const std::filesystem::path file = options.positional.front(), outDir = *options.out;
  const std::string formatName = options.values.count("--format") ? options.values["--format"] : "png";
  std::optional<VideoFormat> video;
  if (formatName != "png") {
    video = parseVideoFormat(formatName);
    if (!video) throw UsageError("--format " + formatName + ": choose one of png, mp4, webm, gif");
  }
  std::optional<double> fps;
  if (auto it = options.values.find("--fps"); it != options.values.end()) {
    char* end = nullptr;
    const double f = std::strtod(it->second.c_str(), &end);
    if (end == it->second.c_str() || *end != '\0' || !(f > 0.0 && f <= 1000.0))
      throw UsageError("--fps expects frames per second in (0, 1000], got '" + it->second + "'");
    fps = f;
  }
  const bool resume = options.flags.count("--resume") > 0;

  // Without ffmpeg the frames are still worth rendering; the video is reported missing at the end.
  std::optional<std::filesystem::path> ffmpeg;
  if (video) {
    ffmpeg = findFfmpeg();
    if (!ffmpeg)
      std::cerr << "voxflow animate: no ffmpeg program on PATH, so no " << formatName
                << " video will be made (install ffmpeg, e.g. scripts/install-deps.sh); writing the PNG frames\n";
  }

  AppSetup setup;
  setUpApplication(setup, options.plugins);
  loadPythonFiles(setup, options.python);
  for (const auto& w : setup.warnings) std::cerr << "warning: " << w << "\n";
  // Declared before the session so that it is destroyed after it: GL objects die with it current.
  std::unique_ptr<gl::Context> context;
  try {
    context = gl::createHeadlessContext();
  } catch (const gl::Unavailable& e) {
    std::cerr << "voxflow animate: " << e.what() << "\n";
    return kFailed;
  }
  RenderJob job;
  job.workspace = file;
  job.sets = options.sets;
  job.size = options.size;
  job.outDir = outDir;
  job.inputsWithin = options.inputsWithin;
  RenderSession session(setup.registry, *context, std::cerr);
  if (int rc = session.open(job); rc != kOk) return rc;
  if (!session.animation()) {
    std::cerr << file.string() << " has no \"animation\" section: nothing to animate\n";
    return kFailed;
  }
  animation::Animation anim = *session.animation();
  if (fps) anim.clock.fps = *fps;
  if (anim.clock.duration * anim.clock.fps > animation::AnimationClock::kMaxFrames)
    throw UsageError("--fps " + std::to_string(anim.clock.fps) + ": more than " +
                     std::to_string(static_cast<int>(animation::AnimationClock::kMaxFrames)) + " frames");
  const int count = anim.clock.frameCount();
  if (count < 1) {
    std::cerr << file.string() << ": the animation has no frames (duration " << anim.clock.duration << " s at "
              << anim.clock.fps << " fps)\n";
    return kFailed;
  }
  int first = 0, last = count - 1;
  if (auto it = options.values.find("--frames"); it != options.values.end()) {
    const auto colon = it->second.find(':');
    if (colon == std::string::npos) throw UsageError("--frames expects A:B, got '" + it->second + "'");
    first = parseCount(it->second.substr(0, colon), "--frames");
    last = parseCount(it->second.substr(colon + 1), "--frames");
    if (first > last || last >= count)
      throw UsageError("--frames " + it->second + ": the animation has frames 0 to " + std::to_string(count - 1));
  }

  AnimationManifest manifest;
  manifest.workspaceHash = contentHash(fileBytes(file));
  manifest.animationHash = contentHash(animation::animationToJson(anim).dump());
  std::vector<std::string> canvasIds;
  for (auto* c : session.canvases()) canvasIds.push_back(c->id());
  manifest.request = {{"format", formatName}, {"fps", anim.clock.fps}, {"frames", {first, last}},
                      {"size", options.size ? nlohmann::json{options.size->x, options.size->y} : nlohmann::json()},
                      {"set", options.sets}, {"canvases", canvasIds}};
  if (resume) {
    if (auto previous = AnimationManifest::read(outDir)) {
      if (auto why = previous->differenceFrom(manifest); !why.empty()) {
        std::cerr << "voxflow animate: cannot --resume in " << outDir.string() << ": " << why
                  << "; export to another folder, or without --resume to start over\n";
        return kFailed;
      }
      for (int f : previous->done) {
        bool complete = true;
        for (const auto& id : canvasIds) complete = complete && std::filesystem::exists(outDir / frameFileName(id, f));
        if (complete) {
          manifest.done.insert(f);
          if (auto s = previous->renderSeconds.find(f); s != previous->renderSeconds.end())
            manifest.renderSeconds[f] = s->second;
        }
      }
    }
  }
  removeLeftovers(outDir, canvasIds);
  manifest.write(outDir);

  StopSignals stop;
  const bool terminal = isatty(STDERR_FILENO);
  std::map<std::string, std::unique_ptr<FfmpegPipe>> encoders;
  auto encode = [&](const std::string& id, const Image& image) {
    if (!ffmpeg) return;
    auto& encoder = encoders[id];
    if (!encoder)
      encoder = std::make_unique<FfmpegPipe>(*ffmpeg, *video, image.width(), image.height(), anim.clock.fps,
                                             outDir / (id + "." + videoExtension(*video)));
    encoder->writeRgba(image.rgba8());
  };

  int result = kOk, rendered = 0, lastDone = -1;
  for (int f = first; f <= last && !stop.requested(); ++f) {
    if (terminal) std::cerr << "\r\033[K  frame " << (f - first + 1) << "/" << (last - first + 1) << std::flush;
    if (manifest.done.count(f)) {
      // Done before: the video still needs it, from its PNG.
      if (ffmpeg)
        for (const auto& id : canvasIds) encode(id, readPng(outDir / frameFileName(id, f)));
      lastDone = f;
      continue;
    }
    const auto started = std::chrono::steady_clock::now();
    animation::applyAnimationFrame(anim, session.network(), f);
    if (session.evaluate() != kOk) {
      std::cerr << "voxflow animate: frame " << f << " (" << anim.clock.timeOfFrame(f) << " s) failed\n";
      result = kFailed;
      break;
    }
    for (auto* canvas : session.canvases()) writePng(*canvas->image(), outDir / frameFileName(canvas->id(), f));
    manifest.renderSeconds[f] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    for (auto* canvas : session.canvases()) encode(canvas->id(), *canvas->image());
    manifest.done.insert(f);
    manifest.write(outDir);
    ++rendered;
    lastDone = f;
  }
  if (terminal) std::cerr << "\r\033[K" << std::flush;
  for (auto& [id, encoder] : encoders) {
    encoder->finish();
    std::cout << (outDir / (id + "." + videoExtension(*video))).string() << "\n";
  }
  std::cerr << "voxflow animate: " << rendered << " frame(s) rendered, " << (lastDone < first ? 0 : lastDone - first + 1)
            << " of " << (last - first + 1) << " in " << outDir.string() << "\n";
  if (stop.requested()) {
    std::cerr << "voxflow animate: stopped by " << (stop.signal() == SIGTERM ? "SIGTERM" : "SIGINT") << " after frame "
              << lastDone << "; run again with --resume to render the rest\n";
    return 130;
  }
  if (video && !ffmpeg && result == kOk) return kFailed;
  return result;
}

}  // namespace voxflow::cli
