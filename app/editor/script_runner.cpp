#include "script_runner.h"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "base/canvas/canvas.h"
#include "editor_app.h"
#include "editor_font.h"
#include "shortcuts.h"
#include "ui_targets.h"
#include "voxflow/properties/file_path_property.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/properties/option_property.h"
#include "voxflow/properties/transfer_function_property.h"
#include "voxflow/io/regular_file.h"

namespace voxflow::editor {
namespace {

class StepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

UiRect target(const std::string& name) {
  auto r = uiTargets().find(name);
  if (!r) throw StepError("nothing called '" + name + "' was drawn in the last frame");
  return *r;
}

int keyCode(const std::string& name) {
  if (name.size() == 1 && std::isalpha(static_cast<unsigned char>(name[0])))
    return GLFW_KEY_A + (std::toupper(static_cast<unsigned char>(name[0])) - 'A');
  if (name == "delete") return GLFW_KEY_DELETE;
  if (name == "backspace") return GLFW_KEY_BACKSPACE;
  if (name == "escape") return GLFW_KEY_ESCAPE;
  if (name == "enter") return GLFW_KEY_ENTER;
  if (name == "f12") return GLFW_KEY_F12;
  throw StepError("ui-key knows the letters, delete, backspace, escape, enter and f12, not '" + name + "'");
}

int buttonIndex(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  if (s == "middle") return 2;
  throw StepError("a mouse button is left, right or middle, not '" + s + "'");
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> words;
  std::string word;
  bool quoted = false, any = false;
  for (char c : line) {
    if (c == '"') {
      quoted = !quoted;
      any = true;
    } else if (!quoted && (c == ' ' || c == '\t')) {
      if (any) words.push_back(word);
      word.clear();
      any = false;
    } else {
      word += c;
      any = true;
    }
  }
  if (any) words.push_back(word);
  return words;
}

int toInt(const std::string& s, const std::string& what) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw StepError(what + " must be an integer, got '" + s + "'");
}

float toFloat(const std::string& s, const std::string& what) {
  try {
    std::size_t used = 0;
    const float v = std::stof(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw StepError(what + " must be a number, got '" + s + "'");
}

MouseButton toButton(const std::string& s) {
  if (s == "left") return MouseButton::Left;
  if (s == "right") return MouseButton::Right;
  if (s == "middle") return MouseButton::Middle;
  if (s == "none") return MouseButton::None;
  throw StepError("a mouse button is left, right, middle or none, not '" + s + "'");
}

unsigned toModifier(const std::string& s) {
  if (s == "shift") return Shift;
  if (s == "ctrl") return Control;
  if (s == "alt") return Alt;
  throw StepError("a modifier is shift, ctrl or alt, not '" + s + "'");
}

}  // namespace

ScriptRunner ScriptRunner::fromFile(const std::filesystem::path& file) {
  // A regular file of bounded size (regular_file.h), not a FIFO or /dev/zero.
  try {
    return ScriptRunner(file, parse(readRegularFile(file, "script")));
  } catch (const FileReadError& e) {
    throw std::runtime_error("cannot read the script '" + file.string() + "': " + e.reason());
  }
}

std::vector<ScriptStep> ScriptRunner::parse(const std::string& text) {
  std::vector<ScriptStep> steps;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    // A '#' outside quotes starts a comment.
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
        line.resize(i);
        break;
      }
    }
    ScriptStep step;
    step.line = number;
    step.text = line;
    step.words = split(line);
    if (step.words.empty()) continue;
    steps.push_back(std::move(step));
  }
  return steps;
}

ScriptRunner::State ScriptRunner::advance(EditorApp& app) {
  if (state_ != State::Running) return state_;
  if (waitFrames_ > 0) {
    --waitFrames_;
    return state_;
  }
  // wait-finished: frames pass until the evaluation is complete.
  if (waitFinished_ > 0) {
    if (!app.evaluationComplete()) {
      if (--waitFinished_ == 0) {
        failure_ = name_.filename().string() + ": wait-finished: the work is still unfinished";
        state_ = State::Failed;
        exitCode_ = 1;
      }
      return state_;
    }
    waitFinished_ = 0;
  }
  // wait-export: frames pass until the animation export has ended.
  if (waitExport_ > 0) {
    if (app.timeline().exporting()) {
      if (--waitExport_ == 0) {
        failure_ = name_.filename().string() + ": wait-export: the export is still under way";
        state_ = State::Failed;
        exitCode_ = 1;
      }
      return state_;
    }
    waitExport_ = 0;
  }
  // A ui-* step is still being played, or a measured drag not yet recorded.
  if (app.input().pending() || app.dragMeasurement().active) return state_;
  app.document().commit();  // what the played input changed is one undo step
  if (next_ >= steps_.size()) {
    state_ = State::Finished;
    return state_;
  }
  const ScriptStep& step = steps_[next_++];
  const std::string where = name_.filename().string() + ":" + std::to_string(step.line);
  try {
    if (step.words[0] == "fail") {
      if (step.words.size() < 2) throw StepError("usage: fail STEP... (the step must fail)");
      bool failed = false;
      try {
        run(app, step, 1);
      } catch (const std::exception& e) {
        failed = true;
        app.log().info(where + ": refused as expected: " + e.what());
      }
      if (!failed) throw StepError("the step succeeded but was expected to fail");
    } else {
      run(app, step, 0);
    }
    app.document().commit();  // one undo step per script step, as a user's action
  } catch (const std::exception& e) {
    failure_ = where + ": " + step.text + ": " + e.what();
    state_ = State::Failed;
    exitCode_ = 1;
  }
  return state_;
}

const std::vector<ScriptRunner::StepDef>& ScriptRunner::stepTable() {
  // Every step: its names, its usage line (the `--help-script` listing and
  // the message of a wrong call) and what it does. New steps are added
  // here; the syntax of those that exist is a contract with the scripts
  // that use them: extend it, never change it.
  static const std::vector<StepDef> table{
      {{"new"},
       "new",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.newWorkspace();
       }},
      {{"open"},
       "open FILE",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         auto problems = c.app.openWorkspace(c.arg(1));
         if (!problems.empty()) {
           std::string all;
           for (const auto& p : problems) all += "\n  " + p.toString();
           throw StepError(std::to_string(problems.size()) + " problem(s) loading " + c.arg(1) + ":" + all);
         }
       }},
      {{"save"},
       "save [FILE]",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 1);
         if (c.args == 0 && c.doc.path().empty()) throw StepError("the workspace has no file yet: save FILE");
         c.app.saveWorkspace(c.args ? std::filesystem::path(c.arg(1)) : c.doc.path());
       }},
      {{"add"},
       "add TYPE [ID] [X Y]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 4);
         std::string id = c.args == 2 || c.args == 4 ? c.arg(2) : std::string();
         std::optional<glm::vec2> pos;
         if (c.args == 3) pos = glm::vec2(toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y"));
         if (c.args == 4) pos = glm::vec2(toFloat(c.arg(3), "X"), toFloat(c.arg(4), "Y"));
         c.app.selection().set(c.actions.addProcessor(c.arg(1), id, pos).id());
       }},
      {{"remove"},
       "remove ID...",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1000);
         c.actions.removeProcessors(std::vector<std::string>(c.step.words.begin() + c.at + 1, c.step.words.end()));
         c.app.selection().prune(c.doc.edited());
       }},
      {{"connect"},
       "connect PROC.OUTPORT PROC.INPORT",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         c.actions.connect(c.arg(1), c.arg(2));
       }},
      {{"disconnect"},
       "disconnect PROC.OUTPORT PROC.INPORT",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         c.actions.disconnect(c.arg(1), c.arg(2));
       }},
      {{"link"},
       "link PROC.PROP PROC.PROP [both]",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 3);
         if (c.args == 3 && c.arg(3) != "both") throw StepError("the third word of link can only be 'both'");
         c.actions.addLink(c.arg(1), c.arg(2), c.args == 3);
       }},
      {{"unlink"},
       "unlink PROC.PROP PROC.PROP",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         auto a = splitPath(c.arg(1)), b = splitPath(c.arg(2));
         if (!a || !b) throw StepError("link ends are PROC.PROP");
         for (const auto& l : c.doc.edited().links())
           if (l.from == PropertyPath{a->first, a->second} && l.to == PropertyPath{b->first, b->second}) {
             c.actions.removeLink(l);
             return;
           }
         throw StepError("no link from " + c.arg(1) + " to " + c.arg(2));
       }},
      {{"set"},
       "set PROC.PROP VALUE (JSON, a comma list, or text)",
       [](ScriptRunner&, StepCall& c) {
         if (c.args < 2) c.usageError();
         // The value is the rest of the line, so JSON may contain blanks.
         std::string text = c.step.text;
         const auto pathAt = text.find(c.arg(1));
         std::string value = text.substr(pathAt + c.arg(1).size());
         value.erase(0, value.find_first_not_of(" \t"));
         value.erase(value.find_last_not_of(" \t") + 1);
         if (value.size() >= 2 && value.front() == '"' && value.back() == '"' && value.find('"', 1) == value.size() - 1)
           value = value.substr(1, value.size() - 2);
         c.actions.setProperty(c.arg(1), value);
       }},
      {{"reset"},
       "reset PROC.PROP",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.actions.resetProperty(c.arg(1));
       }},
      {{"move"},
       "move ID X Y",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         c.actions.processor(c.arg(1));
         c.actions.moveProcessor(c.arg(1), {toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y")});
       }},
      {{"select"},
       "select [ID...]",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 1000);
         c.app.selection().clear();
         for (std::size_t i = 1; i <= c.args; ++i) {
           c.actions.processor(c.arg(i));
           c.app.selection().add(c.arg(i));
         }
       }},
      {{"undo"},
       "undo",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         if (!c.app.undo()) throw StepError("there is nothing to undo");
       }},
      {{"redo"},
       "redo",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         if (!c.app.redo()) throw StepError("there is nothing to redo");
       }},
      {{"time"},
       "time STEP",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.app.time().setTime(toInt(c.arg(1), "STEP"));
       }},
      {{"time-target"},
       "time-target [PROC.PROP]",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 1);
         c.app.time().setTarget(c.args ? c.arg(1) : std::string());
       }},
      {{"speed"},
       "speed STEPS_PER_SECOND",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.app.time().setSpeed(toFloat(c.arg(1), "STEPS_PER_SECOND"));
       }},
      {{"play", "pause"},
       "play | pause",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.time().setPlaying(c.cmd == "play");
       }},
      {{"mouse"},
       "mouse CANVAS press|release|move|wheel X Y [BUTTON] [shift|ctrl|alt]... [DELTA]",
       [](ScriptRunner&, StepCall& c) {
         c.need(4, 8);
         const std::string& a = c.arg(2);
         MouseEvent::Action action;
         if (a == "press")
           action = MouseEvent::Action::Press;
         else if (a == "release")
           action = MouseEvent::Action::Release;
         else if (a == "move")
           action = MouseEvent::Action::Move;
         else if (a == "wheel")
           action = MouseEvent::Action::Wheel;
         else
           throw StepError("a mouse action is press, release, move or wheel, not '" + a + "'");
         const glm::vec2 pos(toFloat(c.arg(3), "X"), toFloat(c.arg(4), "Y"));
         MouseButton button = action == MouseEvent::Action::Press || action == MouseEvent::Action::Release
                                  ? MouseButton::Left
                                  : MouseButton::None;
         unsigned mods = 0;
         float wheel = 0.0f;
         for (std::size_t i = 5; i <= c.args; ++i) {
           const std::string& x = c.arg(i);
           if (x == "left" || x == "right" || x == "middle" || x == "none")
             button = toButton(x);
           else if (x == "shift" || x == "ctrl" || x == "alt")
             mods |= toModifier(x);
           else
             wheel = toFloat(x, "DELTA");
         }
         c.app.canvases().mouse(c.arg(1), action, pos, button, mods, wheel);
       }},
      {{"drag"},
       "drag CANVAS X0 Y0 X1 Y1 [BUTTON] [shift|ctrl|alt]",
       [](ScriptRunner&, StepCall& c) {
         c.need(5, 7);
         const glm::vec2 a(toFloat(c.arg(2), "X0"), toFloat(c.arg(3), "Y0")),
             b(toFloat(c.arg(4), "X1"), toFloat(c.arg(5), "Y1"));
         MouseButton button = MouseButton::Left;
         unsigned mods = 0;
         for (std::size_t i = 6; i <= c.args; ++i) {
           if (c.arg(i) == "shift" || c.arg(i) == "ctrl" || c.arg(i) == "alt")
             mods |= toModifier(c.arg(i));
           else
             button = toButton(c.arg(i));
         }
         auto& canvases = c.app.canvases();
         canvases.mouse(c.arg(1), MouseEvent::Action::Press, a, button, mods);
         constexpr int kMoves = 8;
         for (int i = 1; i <= kMoves; ++i)
           canvases.mouse(c.arg(1), MouseEvent::Action::Move, glm::mix(a, b, i / float(kMoves)), button, mods);
         canvases.mouse(c.arg(1), MouseEvent::Action::Release, b, button, mods);
       }},
      {{"wheel"},
       "wheel CANVAS X Y DELTA",
       [](ScriptRunner&, StepCall& c) {
         c.need(4, 4);
         c.app.canvases().mouse(c.arg(1), MouseEvent::Action::Wheel, {toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y")},
                                MouseButton::None, 0, toFloat(c.arg(4), "DELTA"));
       }},
      {{"export"},
       "export CANVAS FILE [WxH]",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 3);
         std::optional<glm::ivec2> size;
         if (c.args == 3) {
           int x = 0, y = 0;
           char sep = 0;
           if (std::sscanf(c.arg(3).c_str(), "%d%c%d", &x, &sep, &y) != 3 || sep != 'x' || x < 1 || y < 1)
             throw StepError("the export size is WxH, got '" + c.arg(3) + "'");
           size = glm::ivec2(x, y);
         }
         c.app.exportCanvas(c.arg(1), c.arg(2), size);
       }},
      // The timeline (timeline.h): keys, scrubbing, an animation export.
      {{"key"},
       "key PROC.PROP TIME",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         c.app.timeline().addKey(c.arg(1), toFloat(c.arg(2), "TIME"));
       }},
      {{"move-key"},
       "move-key PROC.PROP FROM TO",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         c.app.timeline().moveKey(c.arg(1), toFloat(c.arg(2), "FROM"), toFloat(c.arg(3), "TO"));
       }},
      {{"delete-key"},
       "delete-key PROC.PROP TIME",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         c.app.timeline().deleteKey(c.arg(1), toFloat(c.arg(2), "TIME"));
       }},
      {{"key-style"},
       "key-style PROC.PROP TIME step|linear|catmull-rom [none|in|out|in-out]",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 4);
         const auto i = animation::parseInterpolation(c.arg(3));
         if (!i) throw StepError("an interpolation is step, linear or catmull-rom, not '" + c.arg(3) + "'");
         const auto e = animation::parseEasing(c.args == 4 ? c.arg(4) : "none");
         if (!e) throw StepError("an easing is none, in, out or in-out, not '" + c.arg(4) + "'");
         c.app.timeline().setKeyStyle(c.arg(1), toFloat(c.arg(2), "TIME"), *i, *e);
       }},
      {{"expect-keys"},
       "expect-keys PROC.PROP N",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         const auto n = c.app.timeline().keyCount(c.arg(1));
         if (static_cast<int>(n) != toInt(c.arg(2), "N"))
           throw StepError(c.arg(1) + " has " + std::to_string(n) + " key(s), expected " + c.arg(2));
       }},
      {{"animation-clock"},
       "animation-clock DURATION FPS",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         c.app.timeline().setClock(toFloat(c.arg(1), "DURATION"), toFloat(c.arg(2), "FPS"));
       }},
      {{"scrub"},
       "scrub TIME",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.app.timeline().scrub(toFloat(c.arg(1), "TIME"));
       }},
      {{"play-animation", "pause-animation"},
       "play-animation | pause-animation",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.timeline().setPlaying(c.cmd == "play-animation");
       }},
      {{"export-animation"},
       "export-animation DIR [png|mp4|webm|gif] [fps=F] [frames=A:B] [size=WxH]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 5);
         AnimationExportOptions o;
         o.dir = c.arg(1);
         for (std::size_t i = 2; i <= c.args; ++i) {
           const std::string& w = c.arg(i);
           int a = 0, b = 0;
           char sep = 0;
           if (w.starts_with("fps=")) {
             o.fps = toFloat(w.substr(4), "fps");
           } else if (w.starts_with("frames=")) {
             if (std::sscanf(w.c_str() + 7, "%d%c%d", &a, &sep, &b) != 3 || sep != ':')
               throw StepError("frames=A:B, got '" + w + "'");
             o.frames = std::make_pair(a, b);
           } else if (w.starts_with("size=")) {
             if (std::sscanf(w.c_str() + 5, "%d%c%d", &a, &sep, &b) != 3 || sep != 'x' || a < 1 || b < 1)
               throw StepError("size=WxH, got '" + w + "'");
             o.size = glm::ivec2(a, b);
           } else if (i == 2) {
             o.format = w;
           } else {
             c.usageError();
           }
         }
         c.app.timeline().startExport(o);
       }},
      {{"wait-export"},
       "wait-export [FRAMES]",
       [](ScriptRunner& r, StepCall& c) {
         // Frames pass (one animation frame each) until the export ends.
         c.need(0, 1);
         r.waitExport_ = c.args == 1 ? toInt(c.arg(1), "FRAMES") : 5000;
         if (r.waitExport_ < 1) throw StepError("FRAMES must be at least 1");
       }},
      {{"cancel-export"},
       "cancel-export",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.timeline().cancelExport();  // what the dialog's Cancel does
       }},
      {{"expect-export"},
       "expect-export done|cancelled|failed|running [FRAMES]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 2);
         const auto& e = c.app.timeline().lastExport();
         using S = Timeline::ExportResult::State;
         const char* state = e.state == S::Done        ? "done"
                             : e.state == S::Cancelled ? "cancelled"
                             : e.state == S::Failed    ? "failed"
                             : e.state == S::Running   ? "running"
                                                       : "none";
         if (c.arg(1) != state)
           throw StepError("the export is " + std::string(state) + " (" + e.message + "), expected " + c.arg(1));
         if (c.args == 2 && e.written != toInt(c.arg(2), "FRAMES"))
           throw StepError("the export wrote " + std::to_string(e.written) + " frame(s), expected " + c.arg(2));
         std::cout << "export " << state << ": " << e.written << " of " << e.total << " frame(s)\n";
       }},
      {{"screenshot"},
       "screenshot FILE",
       [](ScriptRunner& r, StepCall& c) {
         c.need(1, 1);
         // Let windows that just appeared settle their size first.
         c.app.requestScreenshot(c.arg(1), 3);
         r.waitFrames_ = 4;
       }},
      {{"frames"},
       "frames N",
       [](ScriptRunner& r, StepCall& c) {
         c.need(1, 1);
         r.waitFrames_ = std::max(0, toInt(c.arg(1), "N") - 1);
       }},
      {{"evaluate"},
       "evaluate",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.evaluate();
       }},
      {{"frame-budget"},
       "frame-budget MS|none",
       [](ScriptRunner&, StepCall& c) {
         // frame-budget MS | none: each frame's evaluation hands back after MS
         // (work goes on in bands and threads over the next frames), or none.
         c.need(1, 1);
         if (c.arg(1) == "none") {
           c.app.setFrameBudget(std::nullopt);
         } else {
           const float ms = toFloat(c.arg(1), "MS");
           if (!(ms > 0.0f && ms <= 10000.0f)) throw StepError("MS must be more than 0 and at most 10000");
           c.app.setFrameBudget(ms);
         }
       }},
      {{"wait-finished"},
       "wait-finished [FRAMES]",
       [](ScriptRunner& r, StepCall& c) {
         // wait-finished [FRAMES]: frames pass until nothing waits for a later
         // frame (at most FRAMES, default 2000; then the script fails).
         c.need(0, 1);
         r.waitFinished_ = c.args == 1 ? toInt(c.arg(1), "FRAMES") : 2000;
         if (r.waitFinished_ < 1) throw StepError("FRAMES must be at least 1");
       }},
      {{"cancel"},
       "cancel PROC",
       [](ScriptRunner&, StepCall& c) {
         // cancel PROC: what the node's Cancel button does; fails when PROC has
         // no unfinished work.
         c.need(1, 1);
         if (!c.actions.processor(c.arg(1)).cancel()) throw StepError(c.arg(1) + " has no unfinished work to cancel");
       }},
      {{"plugin"},
       "plugin FILE",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.actions.loadPlugin(c.arg(1));
       }},
      {{"expect"},
       "expect PROC.PROP JSON",
       [](ScriptRunner&, StepCall& c) {
         if (c.args < 2) c.usageError();
         std::string text = c.step.text.substr(c.step.text.find(c.arg(1)) + c.arg(1).size());
         const auto expected = parseJsonOrDiscarded(text);
         if (expected.is_discarded()) throw StepError("the expected value is not JSON: " + text);
         const auto actual = c.actions.property(c.arg(1)).toJson();
         if (actual != expected) throw StepError(c.arg(1) + " is " + actual.dump() + ", expected " + expected.dump());
       }},
      {{"expect-status"},
       "expect-status PROC ready|not-ready|error|working [TEXT...]",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 1000);
         // Under a frame budget the frames evaluate: the status is what they left.
         if (!c.app.frameBudget()) c.app.evaluate();
         const auto status = c.actions.processor(c.arg(1)).status();
         const std::string kind = status.isReady()     ? "ready"
                                  : status.isError()   ? "error"
                                  : status.isWorking() ? "working"
                                                       : "not-ready";
         if (kind != c.arg(2)) throw StepError(c.arg(1) + " is " + status.toString() + ", expected " + c.arg(2));
         for (std::size_t i = 3; i <= c.args; ++i)
           if (status.reason().find(c.arg(i)) == std::string::npos)
             throw StepError(c.arg(1) + ": '" + c.arg(i) + "' is not in '" + status.toString() + "'");
       }},
      {{"expect-connected", "expect-not-connected"},
       "expect-connected PROC.OUTPORT PROC.INPORT",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         Outport* o = c.doc.edited().findOutport(c.arg(1));
         Inport* i = c.doc.edited().findInport(c.arg(2));
         const bool connected = o && i && c.doc.edited().isConnected(*o, *i);
         if (connected != (c.cmd == "expect-connected"))
           throw StepError(c.arg(1) + (connected ? " is" : " is not") + " connected to " + c.arg(2));
       }},
      {{"expect-processors"},
       "expect-processors N",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         const int n = static_cast<int>(c.doc.edited().processors().size());
         if (n != toInt(c.arg(1), "N"))
           throw StepError("the network has " + std::to_string(n) + " processor(s), expected " + c.arg(1));
       }},
      {{"expect-position"},
       "expect-position ID X Y [TOLERANCE]",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 4);
         const glm::vec2 p = EditorActions::positionOf(c.actions.processor(c.arg(1)));
         const glm::vec2 want(toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y"));
         const float tolerance = c.args == 4 ? toFloat(c.arg(4), "TOLERANCE") : 0.5f;
         if (glm::any(glm::greaterThan(glm::abs(p - want), glm::vec2(tolerance))))
           throw StepError(c.arg(1) + " is at " + std::to_string(p.x) + ", " + std::to_string(p.y));
       }},
      {{"expect-links"},
       "expect-links N",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         const int n = static_cast<int>(c.doc.edited().links().size());
         if (n != toInt(c.arg(1), "N"))
           throw StepError("the network has " + std::to_string(n) + " link(s), expected " + c.arg(1));
       }},
      {{"expect-dirty", "expect-clean"},
       "expect-dirty | expect-clean",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.doc.commit();
         if (c.doc.isDirty() != (c.cmd == "expect-dirty"))
           throw StepError(std::string("the workspace is ") + (c.doc.isDirty() ? "dirty (unsaved changes)" : "clean"));
       }},
      {{"expect-no-errors"},
       "expect-no-errors",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.evaluate();
         std::string errors;
         for (const auto& p : c.doc.network().processors())
           if (p->status().isError()) errors += "\n  " + p->id() + ": " + p->status().toString();
         if (!errors.empty()) throw StepError("processors failed:" + errors);
       }},
      {{"measure-drag"},
       "measure-drag CANVAS X0 Y0 X1 Y1 [STEPS] [BUTTON]   (canvas pixels)",
       [](ScriptRunner&, StepCall& c) {
         // measure-drag CANVAS X0 Y0 X1 Y1 [STEPS] [BUTTON]: a canvas drag of
         // STEPS moves (default 20), timed frame by frame (printed when done).
         c.need(5, 7);
         const auto sa = c.app.canvases().screenPosition(c.arg(1), {toFloat(c.arg(2), "X0"), toFloat(c.arg(3), "Y0")});
         const auto sb = c.app.canvases().screenPosition(c.arg(1), {toFloat(c.arg(4), "X1"), toFloat(c.arg(5), "Y1")});
         if (!sa || !sb) throw StepError("canvas '" + c.arg(1) + "' is not shown");
         const int steps = c.args >= 6 ? static_cast<int>(toFloat(c.arg(6), "STEPS")) : 20;
         if (steps < 1 || steps > 10000) throw StepError("STEPS must be 1 to 10000");
         c.app.startDragMeasurement(c.arg(1));
         c.app.input().drag(*sa, *sb, c.args == 7 ? buttonIndex(c.arg(7)) : 0, false, false, steps);
       }},
      {{"expect-drag-coarsened", "expect-drag-full-size"},
       "expect-drag-coarsened | expect-drag-full-size",
       [](ScriptRunner&, StepCall& c) {
         // After measure-drag: the drag rendered coarser images (a slow
         // evaluation) or only full-size ones (a cheap one); either way the
         // canvas is back at full size after the release.
         c.need(0, 0);
         const auto& m = c.app.dragMeasurement();
         if (!m.done) throw StepError("no measure-drag has finished");
         auto* canvas = dynamic_cast<Canvas*>(c.doc.network().find(m.canvas));
         if (!canvas) throw StepError("no canvas '" + m.canvas + "'");
         const glm::ivec2 full = canvas->size();
         auto text = [](glm::ivec2 s) { return std::to_string(s.x) + "x" + std::to_string(s.y); };
         if (m.frames == 0) throw StepError("the drag showed no frame with the button held");
         if (c.cmd == "expect-drag-coarsened" && !(m.maxFactor > 1 && m.coarsest.x < full.x && m.coarsest.y < full.y))
           throw StepError("the drag was not coarsened: smallest image " + text(m.coarsest) + ", canvas " + text(full));
         if (c.cmd == "expect-drag-full-size" && (m.maxFactor != 1 || m.coarsest != full))
           throw StepError("the drag was coarsened to " + text(m.coarsest) + " (coarseness " +
                           std::to_string(m.maxFactor) + "), canvas " + text(full));
         if (m.after != full)
           throw StepError("after the release the canvas shows " + text(m.after) + ", not its size " + text(full));
       }},
      {{"remember-runs"},
       "remember-runs",
       [](ScriptRunner& r, StepCall& c) {
         // Run counts now, for expect-ran / expect-ran-within after some steps.
         c.need(0, 0);
         c.app.evaluate();
         r.rememberedRuns_.clear();
         for (const auto& p : c.doc.network().processors()) r.rememberedRuns_[p->id()] = p->stats().runCount;
       }},
      {{"expect-ran", "expect-ran-within"},
       "expect-ran | expect-ran-within PROC...",
       [](ScriptRunner& r, StepCall& c) {
         // expect-ran PROC...: each ran since remember-runs. expect-ran-within
         // PROC...: something ran, and nothing outside the list did.
         c.need(1, 10000);
         c.app.evaluate();
         std::set<std::string> listed;
         for (std::size_t i = 1; i <= c.args; ++i) listed.insert(c.arg(i));
         std::string ran, outside;
         for (const auto& p : c.doc.network().processors()) {
           auto it = r.rememberedRuns_.find(p->id());
           const bool didRun = p->stats().runCount != (it == r.rememberedRuns_.end() ? 0 : it->second);
           if (didRun) ran += " " + p->id();
           if (didRun && !listed.count(p->id())) outside += " " + p->id();
           if (c.cmd == "expect-ran" && listed.count(p->id()) && !didRun) throw StepError(p->id() + " did not run");
         }
         if (c.cmd == "expect-ran-within" && ran.empty()) throw StepError("nothing ran");
         if (c.cmd == "expect-ran-within" && !outside.empty())
           throw StepError("these ran too:" + outside + " (ran:" + ran + ")");
       }},
      {{"enter"},
       "enter COMPOSITE",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         try {
           c.doc.enter(c.arg(1));
         } catch (const std::runtime_error& e) {
           throw StepError(e.what());
         }
       }},
      {{"leave"},
       "leave",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         if (!c.doc.leave()) throw StepError("not inside a composite");
       }},
      {{"group"},
       "group PROC... [as ID]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 10000);
         std::vector<std::string> ids;
         std::string as;
         for (std::size_t i = 1; i <= c.args; ++i) {
           if (c.arg(i) == "as" && i + 1 == c.args) {
             as = c.arg(i + 1);
             break;
           }
           ids.push_back(c.arg(i));
         }
         c.actions.group(ids, as);
       }},
      {{"ungroup"},
       "ungroup ID",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         c.actions.ungroup(c.arg(1));
       }},
      {{"save-composite"},
       "save-composite ID TYPE FILE",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         c.actions.saveComposite(c.arg(1), c.arg(2), c.arg(3));
       }},
      {{"remember"},
       "remember PROC.PROP",
       [](ScriptRunner& r, StepCall& c) {
         c.need(1, 1);
         r.remembered_[c.arg(1)] = c.actions.property(c.arg(1)).toJson();
       }},
      {{"expect-changed"},
       "expect-changed PROC.PROP",
       [](ScriptRunner& r, StepCall& c) {
         c.need(1, 1);
         auto it = r.remembered_.find(c.arg(1));
         if (it == r.remembered_.end()) throw StepError("remember " + c.arg(1) + " first");
         if (c.actions.property(c.arg(1)).toJson() == it->second)
           throw StepError(c.arg(1) + " did not change (still " + it->second.dump() + ")");
       }},
      {{"autosave"},
       "autosave",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         c.app.autosaveNow();
       }},
      {{"crash"},
       "crash",
       [](ScriptRunner&, StepCall& c) {
         // Ends the process the way a crash does: no clean-up, the autosave stays.
         c.need(0, 0);
         std::cerr << "voxflow-editor: crash requested by the script\n";
         std::_Exit(70);
       }},
      {{"restore-autosave"},
       "restore-autosave",
       [](ScriptRunner&, StepCall& c) {
         c.need(0, 0);
         auto orphans = c.app.orphanedAutosaves();
         if (orphans.empty()) throw StepError("no autosave of a crashed editor to restore");
         c.app.restoreAutosave(orphans.front());
       }},
      {{"ui-connect", "ui-disconnect"},
       "ui-connect | ui-disconnect PROC.OUTPORT PROC.INPORT",
       [](ScriptRunner&, StepCall& c) {
         // Drags in the network view: from the outport onto the inport, or the
         // connection off its inport onto empty space.
         c.need(2, 2);
         auto& view = c.app.networkView();
         const auto from = view.portPosition(c.arg(1), true);
         const auto to = view.portPosition(c.arg(2), false);
         if (!from) throw StepError("no outport '" + c.arg(1) + "' in the network view");
         if (!to) throw StepError("no inport '" + c.arg(2) + "' in the network view");
         if (c.cmd == "ui-connect")
           c.app.input().drag(*from, *to);
         else
           c.app.input().drag(*to, view.emptyPointNear(*to));
       }},
      {{"ui-move"},
       "ui-move ID DX DY   (screen pixels)",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         const auto p = c.app.networkView().nodePosition(c.arg(1));
         if (!p) throw StepError("no processor '" + c.arg(1) + "' in the network view");
         c.app.input().drag(*p, *p + glm::vec2(toFloat(c.arg(2), "DX"), toFloat(c.arg(3), "DY")));
       }},
      {{"ui-select"},
       "ui-select ID [ctrl]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 2);
         const auto p = c.app.networkView().nodePosition(c.arg(1));
         if (!p) throw StepError("no processor '" + c.arg(1) + "' in the network view");
         if (c.args == 2 && c.arg(2) != "ctrl") throw StepError("ui-select ID [ctrl]");
         InputFrame f;
         f.mouse = *p;
         f.ctrl = c.args == 2;
         c.app.input().add(f);
         c.app.input().add(f);
         f.buttons[0] = true;
         c.app.input().add(f);
         f.buttons[0] = false;
         c.app.input().add(f);
         c.app.input().add(f);
       }},
      {{"ui-canvas-drag", "ui-canvas-move"},
       "ui-canvas-drag CANVAS X0 Y0 X1 Y1 [BUTTON]   (canvas pixels) | ui-canvas-move CANVAS X Y   (canvas pixels)",
       [](ScriptRunner&, StepCall& c) {
         const bool drag = c.cmd == "ui-canvas-drag";
         if (drag)
           c.need(5, 6, "ui-canvas-drag CANVAS X0 Y0 X1 Y1 [BUTTON]   (canvas pixels)");
         else
           c.need(3, 3, "ui-canvas-move CANVAS X Y   (canvas pixels)");
         const glm::vec2 a(toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y"));
         const auto sa = c.app.canvases().screenPosition(c.arg(1), a);
         if (!sa) throw StepError("canvas '" + c.arg(1) + "' is not shown");
         if (drag) {
           const auto sb =
               c.app.canvases().screenPosition(c.arg(1), {toFloat(c.arg(4), "X1"), toFloat(c.arg(5), "Y1")});
           c.app.input().drag(*sa, *sb, c.args == 6 ? buttonIndex(c.arg(6)) : 0);
         } else {
           InputFrame f;
           f.mouse = *sa - glm::vec2(3.0f);
           c.app.input().add(f);
           f.mouse = *sa;
           c.app.input().add(f);
           c.app.input().add(f);
         }
       }},
      {{"ui-click"},
       "ui-click X Y [BUTTON] [double]   (window pixels)",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 4);
         int button = 0;
         bool twice = false;
         for (std::size_t i = 3; i <= c.args; ++i) {
           if (c.arg(i) == "double")
             twice = true;
           else
             button = buttonIndex(c.arg(i));
         }
         c.app.input().click({toFloat(c.arg(1), "X"), toFloat(c.arg(2), "Y")}, button, twice);
       }},
      {{"ui-drag"},
       "ui-drag X0 Y0 X1 Y1 [BUTTON]   (window pixels)",
       [](ScriptRunner&, StepCall& c) {
         c.need(4, 5);
         c.app.input().drag({toFloat(c.arg(1), "X0"), toFloat(c.arg(2), "Y0")},
                            {toFloat(c.arg(3), "X1"), toFloat(c.arg(4), "Y1")},
                            c.args == 5 ? buttonIndex(c.arg(5)) : 0);
       }},
      {{"ui-click-item"},
       "ui-click-item NAME [right] [double]",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 3);
         int button = 0;
         bool twice = false;
         for (std::size_t i = 2; i <= c.args; ++i) {
           if (c.arg(i) == "double")
             twice = true;
           else
             button = buttonIndex(c.arg(i));
         }
         c.app.input().click(target(c.arg(1)).centre(), button, twice);
       }},
      {{"ui-drop"},
       "ui-drop TYPE X Y   (graph coordinates of the node)",
       [](ScriptRunner&, StepCall& c) {
         // Drags a processor from the list onto the network view so that its node lands at X Y.
         c.need(3, 3);
         const UiRect from = target("processor:" + c.arg(1));
         const glm::vec2 to = c.app.networkView().toScreen(glm::vec2(toFloat(c.arg(2), "X"), toFloat(c.arg(3), "Y")) +
                                                           NetworkView::dropOffset());
         c.app.input().drag(from.centre(), to, 0, false, false, 12);
       }},
      {{"ui-tf-click", "ui-tf-drag"},
       "ui-tf-drag PROC.PROP VALUE0 ALPHA0 VALUE1 ALPHA1 | ui-tf-click PROC.PROP VALUE ALPHA [right]",
       [](ScriptRunner&, StepCall& c) {
         const bool drag = c.cmd == "ui-tf-drag";
         if (drag)
           c.need(5, 5, "ui-tf-drag PROC.PROP VALUE0 ALPHA0 VALUE1 ALPHA1");
         else
           c.need(3, 4, "ui-tf-click PROC.PROP VALUE ALPHA [right]");
         const UiRect r = target("tf:" + c.arg(1));
         auto at2 = [&](const std::string& v, const std::string& a) {
           return r.min + glm::vec2(toFloat(v, "VALUE"), 1.0f - toFloat(a, "ALPHA")) * (r.max - r.min);
         };
         if (drag)
           c.app.input().drag(at2(c.arg(2), c.arg(3)), at2(c.arg(4), c.arg(5)));
         else
           c.app.input().click(at2(c.arg(2), c.arg(3)), c.args == 4 ? buttonIndex(c.arg(4)) : 0);
       }},
      {{"ui-key"},
       "ui-key [ctrl+][shift+]KEY",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         std::string k = c.arg(1);
         bool ctrl = false, shift = false;
         for (;;) {
           if (k.starts_with("ctrl+"))
             ctrl = true, k = k.substr(5);
           else if (k.starts_with("shift+"))
             shift = true, k = k.substr(6);
           else
             break;
         }
         c.app.input().key(keyCode(k), ctrl, shift);
       }},
      {{"choose"},
       "choose PROC.PROP FILE",
       [](ScriptRunner&, StepCall& c) {
         // What choosing a file in the property panel does (its field or its
         // picker): the path, and the source that reads it.
         c.need(2, 2);
         auto* file = dynamic_cast<FilePathProperty*>(&c.actions.property(c.arg(1)));
         if (!file) throw StepError(c.arg(1) + " is not a file property");
         c.app.propertyPanel().choose(*file, c.arg(2));
       }},
      {{"expect-shown", "expect-not-shown"},
       "expect-shown | expect-not-shown PROC.PROP",
       [](ScriptRunner&, StepCall& c) {
         // Whether the property panel drew the property in the last frame (its
         // processor selected): properties that do not apply are not drawn.
         c.need(1, 1);
         c.actions.property(c.arg(1));
         const bool shown = uiTargets().find("property:" + c.arg(1)).has_value();
         if (shown != (c.cmd == "expect-shown"))
           throw StepError(c.arg(1) + (shown ? " is shown" : " is not shown") + " in the property panel");
       }},
      {{"expect-labels-whole"},
       "expect-labels-whole",
       [](ScriptRunner&, StepCall& c) {
         // No property label of the last frame was cut (two lines of the panel's label column at most).
         c.need(0, 0);
         std::string cut;
         for (const auto& l : c.app.propertyPanel().cutLabels()) cut += " " + l;
         if (!cut.empty()) throw StepError("labels cut in the property panel:" + cut);
       }},
      {{"expect-glyphs"},
       "expect-glyphs",
       [](ScriptRunner&, StepCall& c) {
         // The editor's font has a glyph for every character of the network's
         // processors' names, descriptions, property names and option labels.
         c.need(0, 0);
         const ImFont& font = *ImGui::GetFont();
         std::string missing;
         auto check = [&](const std::string& where, const std::string& text) {
           if (auto m = missingGlyphs(font, text); !m.empty())
             missing += "\n  " + where + ": '" + m + "' in \"" + text + "\"";
         };
         for (const auto& p : c.doc.network().processors()) {
           check(p->id(), p->info().displayName);
           check(p->id(), p->info().description);
           for (const Property* prop : p->properties()) {
             const std::string where = p->id() + "." + prop->id();
             check(where, prop->displayName());
             check(where, prop->description());
             if (auto* o = dynamic_cast<const OptionProperty*>(prop))
               for (const auto& option : o->options()) check(where, option.label);
           }
         }
         if (!missing.empty()) throw StepError("characters without a glyph in the editor's font:" + missing);
       }},
      {{"remember-item"},
       "remember-item NAME",
       [](ScriptRunner& r, StepCall& c) {
         // Where a named widget was drawn, for expect-item-unmoved.
         c.need(1, 1);
         r.rememberedItems_[c.arg(1)] = {target(c.arg(1)).min, target(c.arg(1)).max};
       }},
      {{"expect-item-unmoved"},
       "expect-item-unmoved NAME [TOLERANCE]",
       [](ScriptRunner& r, StepCall& c) {
         c.need(1, 2);
         auto it = r.rememberedItems_.find(c.arg(1));
         if (it == r.rememberedItems_.end()) throw StepError("remember-item " + c.arg(1) + " first");
         const UiRect now = target(c.arg(1));
         const float tolerance = c.args == 2 ? toFloat(c.arg(2), "TOLERANCE") : 0.5f;
         const glm::vec2 moved = glm::abs(now.min - it->second.first);
         if (moved.x > tolerance || moved.y > tolerance)
           throw StepError(c.arg(1) + " moved by " + std::to_string(now.min.x - it->second.first.x) + ", " +
                           std::to_string(now.min.y - it->second.first.y) + " px");
       }},
      {{"expect-shortcut"},
       "expect-shortcut KEYS",
       [](ScriptRunner&, StepCall& c) {
         // The keys (as the menus and docs write them: Ctrl+G, Del, F12) are bound.
         c.need(1, 1);
         if (!findShortcut(c.arg(1))) {
           std::string bound;
           for (const auto& s : shortcutTable()) bound += std::string(bound.empty() ? "" : ", ") + s.keys;
           throw StepError("no shortcut " + c.arg(1) + " is bound (bound: " + bound + ")");
         }
       }},
      {{"layout"},
       "layout processors|canvases|properties|bottom PIXELS",
       [](ScriptRunner&, StepCall& c) {
         // Sets a region's size as its splitter does (processors, canvases,
         // properties: widths; bottom: the height of the time line and log).
         c.need(2, 2);
         if (!c.app.layout().set(c.arg(1), toFloat(c.arg(2), "PIXELS")))
           throw StepError("a region is processors, canvases, properties or bottom, and PIXELS at least 0");
         c.app.layout().toJson(c.doc.network().editorData());
         c.doc.markChanged();
       }},
      {{"expect-layout"},
       "expect-layout processors|canvases|properties|bottom PIXELS [TOLERANCE]",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 3);
         const auto& data = c.doc.network().editorData();
         if (!data.contains("layout") || !data["layout"].contains(c.arg(1)) || !data["layout"][c.arg(1)].is_number())
           throw StepError("the workspace's layout has no size '" + c.arg(1) + "' (" + data.dump() + ")");
         const float v = data["layout"][c.arg(1)].get<float>(), want = toFloat(c.arg(2), "PIXELS");
         if (std::abs(v - want) > (c.args == 3 ? toFloat(c.arg(3), "TOLERANCE") : 0.5f))
           throw StepError("the layout's " + c.arg(1) + " is " + std::to_string(v) + ", expected " + c.arg(2));
       }},
      {{"ui-drop-on-wire"},
       "ui-drop-on-wire TYPE PROC.OUTPORT PROC.INPORT",
       [](ScriptRunner&, StepCall& c) {
         // Drags a processor from the list and drops it on the middle of a wire.
         c.need(3, 3);
         const UiRect from = target("processor:" + c.arg(1));
         const auto to = c.app.networkView().wireMidpoint(c.arg(2), c.arg(3));
         if (!to) throw StepError(c.arg(2) + " is not connected to " + c.arg(3));
         c.app.input().drag(from.centre(), *to, 0, false, false, 12);
       }},
      {{"ui-drag-item"},
       "ui-drag-item NAME DX DY   (screen pixels, from the middle of the named widget)",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         const glm::vec2 from = target(c.arg(1)).centre();
         c.app.input().drag(from, from + glm::vec2(toFloat(c.arg(2), "DX"), toFloat(c.arg(3), "DY")));
       }},
      {{"expect-range"},
       "expect-range PROC.PROP MIN MAX   (a number property's value is within MIN..MAX)",
       [](ScriptRunner&, StepCall& c) {
         c.need(3, 3);
         const auto v = c.actions.property(c.arg(1)).toJson();
         if (!v.is_number()) throw StepError(c.arg(1) + " is " + v.dump() + ", not a number");
         const double x = v.get<double>();
         if (x < toFloat(c.arg(2), "MIN") || x > toFloat(c.arg(3), "MAX"))
           throw StepError(c.arg(1) + " is " + v.dump() + ", outside " + c.arg(2) + ".." + c.arg(3));
       }},
      {{"expect-node-text"},
       "expect-node-text MIN_PIXELS   (the network view drew its node text at least this large in the last frame)",
       [](ScriptRunner&, StepCall& c) {
         c.need(1, 1);
         const float px = c.app.networkView().nodeTextPixels(), want = toFloat(c.arg(1), "MIN_PIXELS");
         if (px < want)
           throw StepError("the node text is " + std::to_string(px) + " px, smaller than " + c.arg(1) + " px");
         c.app.log().info("node text " + std::to_string(px) + " px");
       }},
      {{"expect-disjoint"},
       "expect-disjoint NAME NAME   (two named widgets of the last frame do not overlap: canvas:ID, network, ...)",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         const UiRect a = target(c.arg(1)), b = target(c.arg(2));
         const bool overlap = a.min.x < b.max.x && b.min.x < a.max.x && a.min.y < b.max.y && b.min.y < a.max.y;
         if (overlap)
           throw StepError(c.arg(1) + " (" + std::to_string(a.min.x) + ", " + std::to_string(a.min.y) + " .. " +
                           std::to_string(a.max.x) + ", " + std::to_string(a.max.y) + ") overlaps " + c.arg(2) +
                           " (" + std::to_string(b.min.x) + ", " + std::to_string(b.min.y) + " .. " +
                           std::to_string(b.max.x) + ", " + std::to_string(b.max.y) + ")");
       }},
      {{"expect-tf-mark"},
       "expect-tf-mark PROC.PROP MIN MAX   (the transfer function editor marked a value within MIN..MAX, where it lies)",
       [](ScriptRunner&, StepCall& c) {
         // The processor's mark (the automatic threshold) as the editor drew
         // it in the last frame: at the value's place across the histogram.
         c.need(3, 3);
         auto* tf = dynamic_cast<TransferFunctionProperty*>(&c.actions.property(c.arg(1)));
         if (!tf) throw StepError(c.arg(1) + " is not a transfer function");
         const auto mark = tf->mark();
         if (!mark) throw StepError(c.arg(1) + " has no mark (the processor set none)");
         if (*mark < toFloat(c.arg(2), "MIN") || *mark > toFloat(c.arg(3), "MAX"))
           throw StepError(c.arg(1) + "'s mark is " + std::to_string(*mark) + ", outside " + c.arg(2) + ".." + c.arg(3));
         const UiRect area = target("tf:" + c.arg(1)), line = target("tf-mark:" + c.arg(1));
         const float want = area.min.x + *mark * (area.max.x - area.min.x), drawn = line.centre().x;
         if (std::abs(drawn - want) > 1.0f)
           throw StepError("the mark is drawn at x " + std::to_string(drawn) + ", its value lies at " +
                           std::to_string(want));
         c.app.log().info(c.arg(1) + ": " + tf->markLabel() + " " + std::to_string(*mark) + " marked at x " +
                          std::to_string(drawn));
       }},
      {{"expect-apart"},
       "expect-apart ID ID   (the two nodes do not overlap in the network view)",
       [](ScriptRunner&, StepCall& c) {
         c.need(2, 2);
         const glm::vec2 a = EditorActions::positionOf(c.actions.processor(c.arg(1)));
         const glm::vec2 b = EditorActions::positionOf(c.actions.processor(c.arg(2)));
         const glm::vec2 node = NetworkView::nodeExtent();
         if (std::abs(a.x - b.x) < node.x && std::abs(a.y - b.y) < node.y)
           throw StepError(c.arg(1) + " and " + c.arg(2) + " overlap (at " + std::to_string(a.x) + ", " +
                           std::to_string(a.y) + " and " + std::to_string(b.x) + ", " + std::to_string(b.y) + ")");
       }},
      {{"log"},
       "log TEXT...",
       [](ScriptRunner&, StepCall& c) {
         c.app.log().info("script: " + c.step.text.substr(c.step.text.find("log") + 3));
       }},
      {{"quit"},
       "quit [CODE]",
       [](ScriptRunner& r, StepCall& c) {
         c.need(0, 1);
         r.exitCode_ = c.args ? toInt(c.arg(1), "CODE") : 0;
         r.state_ = State::Finished;
         r.next_ = r.steps_.size();
       }},
  };
  return table;
}

std::string ScriptRunner::stepHelp() {
  std::string text =
      "Script steps (one per line; '#' starts a comment; a step that fails stops the script with exit status 1):\n"
      "  fail STEP...   (the step must fail)\n";
  for (const auto& def : stepTable()) text += "  " + def.usage + "\n";
  return text;
}

void ScriptRunner::StepCall::need(std::size_t min, std::size_t max, const char* usage) const {
  if (args < min || args > max) throw StepError(std::string("usage: ") + (usage ? usage : def.usage.c_str()));
}

void ScriptRunner::StepCall::usageError() const { throw StepError("usage: " + def.usage); }

void ScriptRunner::run(EditorApp& app, const ScriptStep& step, std::size_t at) {
  const std::string& cmd = step.words[at];
  for (const auto& def : stepTable())
    for (const auto& name : def.names)
      if (name == cmd) {
        StepCall c{app, app.actions(), app.document(), step, at, cmd, step.words.size() - at - 1, def};
        def.run(*this, c);
        return;
      }
  std::string known;
  for (const auto& def : stepTable())
    for (const auto& name : def.names) known += (known.empty() ? "" : ", ") + name;
  throw StepError("unknown step '" + cmd + "' (known: fail, " + known +
                  "; voxflow-editor --help-script lists their usage)");
}

}  // namespace voxflow::editor
