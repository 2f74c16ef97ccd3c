#include "editor_options.h"

#include <cstdio>

namespace voxflow::editor {

const char* kEditorHelp = R"(usage: voxflow-editor [WORKSPACE] [--script FILE] [--plugin FILE]... [--python FILE.py]... [--size WxH]

The Voxflow graph editor: build networks of processors, edit their properties,
interact with the canvases, and load and save workspaces (docs/editor.md).

  WORKSPACE       a workspace file to open
  --script FILE   replay the actions in FILE through the editor's own code
                  paths, then exit: 0 when every step succeeded, 1 with a
                  message naming the failing line otherwise (for tests, under
                  xvfb-run -a). The format is described in docs/editor.md.
  --plugin FILE   load a plugin library (repeatable; VOXFLOW_PLUGIN_PATH too)
  --python F.py   run a Python file that registers processors written in
                  Python (repeatable; only in an editor built with Python)
  --size WxH      the window size (default 1600x1000)
)";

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
    else if (a == "--size") {
      const std::string& v = value();
      int w = 0, h = 0;
      char x = 0;
      if (std::sscanf(v.c_str(), "%d%c%d", &w, &x, &h) != 3 || (x != 'x' && x != 'X') || w < 320 || h < 240)
        throw UsageError("--size expects WxH of at least 320x240, got '" + v + "'");
      o.windowSize = {w, h};
    } else if (a.starts_with("-")) throw UsageError("unknown option '" + a + "'");
    else if (!o.workspace) o.workspace = a;
    else throw UsageError("expects at most one WORKSPACE, got '" + o.workspace->string() + "' and '" + a + "'");
  }
  return o;
}

}  // namespace voxflow::editor
