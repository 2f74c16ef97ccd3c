// voxflow render: evaluate a workspace headlessly, one PNG per canvas.
#include <charconv>
#include <iostream>

#include "cli.h"
#include "render_session.h"

namespace voxflow::cli {
namespace {

const char* kHelp = R"(usage: voxflow render WORKSPACE [--out DIR] [--size WxH] [--set PROC.PROP=VALUE]... [--frame N] [--plugin F]... [--python F.py]...

Evaluates the workspace with a headless OpenGL context (EGL; Mesa llvmpipe works
without a GPU or display) and writes DIR/<canvas id>.png for every canvas,
printing each path. DIR defaults to the current folder and is created if needed.

  --size WxH             render every canvas at this size instead of its own
  --set PROC.PROP=VALUE  set a property before rendering (repeatable); VALUE is
                         JSON or plain text: --set raycaster.mode=mip
                         --set crosshair.position=0.57,0.08 (normalised, (0,0) top-left)
                         --set canvas.size=[800,600]
  --frame N              render frame N of the workspace's animation (the picture
                         'voxflow animate' writes as <canvas>-0000N.png)
  --python F.py          run a Python file first (repeatable): the processors it
                         registers with voxflow.register can be in the workspace
                         (only in a voxflow built with Python)
)";

}  // namespace

int renderCommand(const std::vector<std::string>& args) {
  auto options = parseOptions(args, {"--plugin", "--python", "--out", "--size", "--set", "--frame"});
  if (options.help) {
    std::cout << kHelp;
    return kOk;
  }
  if (options.positional.size() != 1) throw UsageError("expects exactly one WORKSPACE file");
  const std::filesystem::path file = options.positional.front();
  std::optional<int> frame;
  if (auto it = options.values.find("--frame"); it != options.values.end()) {
    int n = -1;
    const auto& text = it->second;
    auto r = std::from_chars(text.data(), text.data() + text.size(), n);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || n < 0)
      throw UsageError("--frame expects a frame number >= 0, got '" + text + "'");
    frame = n;
  }
  const std::filesystem::path outDir = options.out.value_or(".");
  RenderSession session("voxflow render");
  if (int rc = session.open(file, options, outDir, true); rc != kOk) return rc;
  if (frame) {
    if (!session.animation()) {
      std::cerr << file.string() << " has no \"animation\" section, so there is no frame " << *frame << "\n";
      return kUsage;
    }
    animation::applyAnimationFrame(*session.animation(), session.network(), *frame);
  }
  int result = session.evaluate();
  for (auto* canvas : session.canvases()) {
    auto image = canvas->image();
    if (!image) continue;
    const auto path = outDir / (canvas->id() + ".png");
    writePng(*image, path);
    std::cout << path.string() << "\n";
  }
  return result;
}

}  // namespace voxflow::cli
