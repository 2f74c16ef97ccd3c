#include "editor_options.h"

#include <charconv>

#include "voxflow/data/image_size_limit.h"

namespace voxflow::editor {

const char* kEditorHelp = R"(usage: voxflow-editor [WORKSPACE] [--script FILE] [--plugin FILE]... [--python FILE.py]... [--size WxH]
                      [--ui-map FILE] [--help-script]

The Voxflow graph editor: build networks of processors, edit their properties,
interact with the canvases, and load and save workspaces (docs/editor.md).

  WORKSPACE       a workspace file to open
  --script FILE   replay the actions in FILE through the editor's own code
                  paths, then exit: 0 when every step succeeded, 1 with a
                  message naming the failing line otherwise (for tests, under
                  xvfb-run -a). The format is described in docs/editor.md;
                  --help-script lists every step with its usage.
  --plugin FILE   load a plugin library (repeatable; VOXFLOW_PLUGIN_PATH too)
  --python F.py   run a Python file that registers processors written in
                  Python (repeatable; only in an editor built with Python)
  --size WxH      the window size (default 1600x1000)
  --ui-map FILE   write where the named widgets, ports and nodes are and each
                  processor's status to FILE (JSON) whenever they change, for
                  tools that drive the editor with real input (xdotool)
  --help-script   list the script steps and their usage, then exit
)";

glm::ivec2 parseWindowSize(const std::string& text) {
  // The whole text must be WxH: from_chars stops at junk ("800x600junk") and
  // refuses what overflows an int, where sscanf accepted both.
  glm::ivec2 size(0);
  const auto x = text.find_first_of("xX");
  bool ok = x != std::string::npos;
  if (ok) {
    const char* end = text.data() + text.size();
    auto a = std::from_chars(text.data(), text.data() + x, size.x);
    auto b = std::from_chars(text.data() + x + 1, end, size.y);
    ok = a.ec == std::errc() && a.ptr == text.data() + x && b.ec == std::errc() && b.ptr == end;
  }
  // The upper bound is what every OpenGL 4.5 implementation can draw into;
  // a larger window used to end in an X error instead of a message.
  if (!ok || size.x < 320 || size.y < 240 || size.x > kGuaranteedImageSide || size.y > kGuaranteedImageSide)
    throw UsageError("--size expects WxH from 320x240 to " + std::to_string(kGuaranteedImageSide) + "x" +
                     std::to_string(kGuaranteedImageSide) + ", got '" + text + "'");
  return size;
}

EditorOptions parseEditorOptions(const std::vector<std::string>& args) {
  EditorOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> const std::string& {
      if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
      return args[++i];
    };
    if (a == "-h" || a == "--help") o.help = true;
    else if (a == "--script") o.script = value();
    else if (a == "--plugin") o.plugins.emplace_back(value());
    else if (a == "--python") o.python.emplace_back(value());
    else if (a == "--size") o.windowSize = parseWindowSize(value());
    else if (a == "--ui-map") o.uiMap = value();
    else if (a == "--help-script") o.helpScript = true;
    else if (a.starts_with("-")) throw UsageError("unknown option '" + a + "'");
    else if (!o.workspace) o.workspace = a;
    else throw UsageError("expects at most one WORKSPACE, got '" + o.workspace->string() + "' and '" + a + "'");
  }
  return o;
}

}  // namespace voxflow::editor
