#include "script_runner.h"

#include <GLFW/glfw3.h>

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "base/canvas/canvas.h"
#include "editor_app.h"
#include "ui_targets.h"
#include "voxflow/io/json_parse.h"
#include "voxflow/io/regular_file.h"

namespace voxflow::editor {
namespace {

class StepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

const char* kSteps =
    "new, open, save, add, remove, connect, disconnect, link, unlink, set, reset, move, select, undo, redo, "
    "time, time-target, speed, play, pause, mouse, drag, wheel, export, screenshot, frames, evaluate, plugin, "
    "expect, expect-status, expect-connected, expect-not-connected, expect-processors, expect-dirty, "
    "expect-clean, expect-no-errors, remember, expect-changed, remember-runs, expect-ran, expect-ran-within, "
    "group, ungroup, save-composite, enter, leave, autosave, crash, restore-autosave, fail, log, quit, "
    "ui-connect, ui-disconnect, ui-move, ui-select, ui-canvas-drag, ui-canvas-move, ui-click, ui-drag, ui-key, "
    "ui-click-item, ui-drop, ui-tf-click, ui-tf-drag, measure-drag, expect-drag-coarsened, expect-drag-full-size, "
    "frame-budget, wait-finished, cancel";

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

void need(const std::vector<std::string>& w, std::size_t at, std::size_t min, std::size_t max, const char* usage) {
  const std::size_t n = w.size() - at - 1;
  if (n < min || n > max) throw StepError(std::string("usage: ") + usage);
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
  // A ui-* step is still being played, or a measured drag not yet recorded.
  if (app.input().pending() || app.dragMeasurement().active) return state_;
  app.document().commit();                   // what the played input changed is one undo step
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

void ScriptRunner::run(EditorApp& app, const ScriptStep& step, std::size_t at) {
  const auto& w = step.words;
  const std::string& cmd = w[at];
  auto arg = [&](std::size_t i) -> const std::string& { return w[at + i]; };
  auto args = w.size() - at - 1;
  EditorActions& actions = app.actions();
  Document& doc = app.document();

  if (cmd == "new") {
    need(w, at, 0, 0, "new");
    app.newWorkspace();
  } else if (cmd == "open") {
    need(w, at, 1, 1, "open FILE");
    auto problems = app.openWorkspace(arg(1));
    if (!problems.empty()) {
      std::string all;
      for (const auto& p : problems) all += "\n  " + p.toString();
      throw StepError(std::to_string(problems.size()) + " problem(s) loading " + arg(1) + ":" + all);
    }
  } else if (cmd == "save") {
    need(w, at, 0, 1, "save [FILE]");
    if (args == 0 && doc.path().empty()) throw StepError("the workspace has no file yet: save FILE");
    app.saveWorkspace(args ? std::filesystem::path(arg(1)) : doc.path());
  } else if (cmd == "add") {
    need(w, at, 1, 4, "add TYPE [ID] [X Y]");
    std::string id = args == 2 || args == 4 ? arg(2) : std::string();
    std::optional<glm::vec2> pos;
    if (args == 3) pos = glm::vec2(toFloat(arg(2), "X"), toFloat(arg(3), "Y"));
    if (args == 4) pos = glm::vec2(toFloat(arg(3), "X"), toFloat(arg(4), "Y"));
    app.selection().set(actions.addProcessor(arg(1), id, pos).id());
  } else if (cmd == "remove") {
    need(w, at, 1, 1000, "remove ID...");
    actions.removeProcessors(std::vector<std::string>(w.begin() + at + 1, w.end()));
    app.selection().prune(doc.edited());
  } else if (cmd == "connect") {
    need(w, at, 2, 2, "connect PROC.OUTPORT PROC.INPORT");
    actions.connect(arg(1), arg(2));
  } else if (cmd == "disconnect") {
    need(w, at, 2, 2, "disconnect PROC.OUTPORT PROC.INPORT");
    actions.disconnect(arg(1), arg(2));
  } else if (cmd == "link") {
    need(w, at, 2, 3, "link PROC.PROP PROC.PROP [both]");
    if (args == 3 && arg(3) != "both") throw StepError("the third word of link can only be 'both'");
    actions.addLink(arg(1), arg(2), args == 3);
  } else if (cmd == "unlink") {
    need(w, at, 2, 2, "unlink PROC.PROP PROC.PROP");
    auto a = splitPath(arg(1)), b = splitPath(arg(2));
    if (!a || !b) throw StepError("link ends are PROC.PROP");
    for (const auto& l : doc.edited().links())
      if (l.from == PropertyPath{a->first, a->second} && l.to == PropertyPath{b->first, b->second}) {
        actions.removeLink(l);
        return;
      }
    throw StepError("no link from " + arg(1) + " to " + arg(2));
  } else if (cmd == "set") {
    if (args < 2) throw StepError("usage: set PROC.PROP VALUE (JSON, a comma list, or text)");
    // The value is the rest of the line, so JSON may contain blanks.
    std::string text = step.text;
    const auto pathAt = text.find(arg(1));
    std::string value = text.substr(pathAt + arg(1).size());
    value.erase(0, value.find_first_not_of(" \t"));
    value.erase(value.find_last_not_of(" \t") + 1);
    if (value.size() >= 2 && value.front() == '"' && value.back() == '"' && value.find('"', 1) == value.size() - 1)
      value = value.substr(1, value.size() - 2);
    actions.setProperty(arg(1), value);
  } else if (cmd == "reset") {
    need(w, at, 1, 1, "reset PROC.PROP");
    actions.resetProperty(arg(1));
  } else if (cmd == "move") {
    need(w, at, 3, 3, "move ID X Y");
    actions.processor(arg(1));
    actions.moveProcessor(arg(1), {toFloat(arg(2), "X"), toFloat(arg(3), "Y")});
  } else if (cmd == "select") {
    need(w, at, 0, 1000, "select [ID...]");
    app.selection().clear();
    for (std::size_t i = 1; i <= args; ++i) {
      actions.processor(arg(i));
      app.selection().add(arg(i));
    }
  } else if (cmd == "undo") {
    need(w, at, 0, 0, "undo");
    if (!app.undo()) throw StepError("there is nothing to undo");
  } else if (cmd == "redo") {
    need(w, at, 0, 0, "redo");
    if (!app.redo()) throw StepError("there is nothing to redo");
  } else if (cmd == "time") {
    need(w, at, 1, 1, "time STEP");
    app.time().setTime(toInt(arg(1), "STEP"));
  } else if (cmd == "time-target") {
    need(w, at, 0, 1, "time-target [PROC.PROP]");
    app.time().setTarget(args ? arg(1) : std::string());
  } else if (cmd == "speed") {
    need(w, at, 1, 1, "speed STEPS_PER_SECOND");
    app.time().setSpeed(toFloat(arg(1), "STEPS_PER_SECOND"));
  } else if (cmd == "play" || cmd == "pause") {
    need(w, at, 0, 0, "play | pause");
    app.time().setPlaying(cmd == "play");
  } else if (cmd == "mouse") {
    need(w, at, 4, 8, "mouse CANVAS press|release|move|wheel X Y [BUTTON] [shift|ctrl|alt]... [DELTA]");
    const std::string& a = arg(2);
    MouseEvent::Action action;
    if (a == "press") action = MouseEvent::Action::Press;
    else if (a == "release") action = MouseEvent::Action::Release;
    else if (a == "move") action = MouseEvent::Action::Move;
    else if (a == "wheel") action = MouseEvent::Action::Wheel;
    else throw StepError("a mouse action is press, release, move or wheel, not '" + a + "'");
    const glm::vec2 pos(toFloat(arg(3), "X"), toFloat(arg(4), "Y"));
    MouseButton button = action == MouseEvent::Action::Press || action == MouseEvent::Action::Release
                             ? MouseButton::Left
                             : MouseButton::None;
    unsigned mods = 0;
    float wheel = 0.0f;
    for (std::size_t i = 5; i <= args; ++i) {
      const std::string& x = arg(i);
      if (x == "left" || x == "right" || x == "middle" || x == "none") button = toButton(x);
      else if (x == "shift" || x == "ctrl" || x == "alt") mods |= toModifier(x);
      else wheel = toFloat(x, "DELTA");
    }
    app.canvases().mouse(arg(1), action, pos, button, mods, wheel);
  } else if (cmd == "drag") {
    need(w, at, 5, 7, "drag CANVAS X0 Y0 X1 Y1 [BUTTON] [shift|ctrl|alt]");
    const glm::vec2 a(toFloat(arg(2), "X0"), toFloat(arg(3), "Y0")), b(toFloat(arg(4), "X1"), toFloat(arg(5), "Y1"));
    MouseButton button = MouseButton::Left;
    unsigned mods = 0;
    for (std::size_t i = 6; i <= args; ++i) {
      if (arg(i) == "shift" || arg(i) == "ctrl" || arg(i) == "alt") mods |= toModifier(arg(i));
      else button = toButton(arg(i));
    }
    auto& canvases = app.canvases();
    canvases.mouse(arg(1), MouseEvent::Action::Press, a, button, mods);
    constexpr int kMoves = 8;
    for (int i = 1; i <= kMoves; ++i)
      canvases.mouse(arg(1), MouseEvent::Action::Move, glm::mix(a, b, i / float(kMoves)), button, mods);
    canvases.mouse(arg(1), MouseEvent::Action::Release, b, button, mods);
  } else if (cmd == "wheel") {
    need(w, at, 4, 4, "wheel CANVAS X Y DELTA");
    app.canvases().mouse(arg(1), MouseEvent::Action::Wheel, {toFloat(arg(2), "X"), toFloat(arg(3), "Y")},
                         MouseButton::None, 0, toFloat(arg(4), "DELTA"));
  } else if (cmd == "export") {
    need(w, at, 2, 3, "export CANVAS FILE [WxH]");
    std::optional<glm::ivec2> size;
    if (args == 3) {
      int x = 0, y = 0;
      char sep = 0;
      if (std::sscanf(arg(3).c_str(), "%d%c%d", &x, &sep, &y) != 3 || sep != 'x' || x < 1 || y < 1)
        throw StepError("the export size is WxH, got '" + arg(3) + "'");
      size = glm::ivec2(x, y);
    }
    app.exportCanvas(arg(1), arg(2), size);
  } else if (cmd == "screenshot") {
    need(w, at, 1, 1, "screenshot FILE");
    // Let windows that just appeared settle their size first.
    app.requestScreenshot(arg(1), 3);
    waitFrames_ = 4;
  } else if (cmd == "frames") {
    need(w, at, 1, 1, "frames N");
    waitFrames_ = std::max(0, toInt(arg(1), "N") - 1);
  } else if (cmd == "evaluate") {
    need(w, at, 0, 0, "evaluate");
    app.evaluate();
  } else if (cmd == "frame-budget") {
    // frame-budget MS | none: each frame's evaluation hands back after MS
    // (work goes on in bands and threads over the next frames), or none.
    need(w, at, 1, 1, "frame-budget MS|none");
    if (arg(1) == "none") {
      app.setFrameBudget(std::nullopt);
    } else {
      const float ms = toFloat(arg(1), "MS");
      if (!(ms > 0.0f && ms <= 10000.0f)) throw StepError("MS must be more than 0 and at most 10000");
      app.setFrameBudget(ms);
    }
  } else if (cmd == "wait-finished") {
    // wait-finished [FRAMES]: frames pass until nothing waits for a later
    // frame (at most FRAMES, default 2000; then the script fails).
    need(w, at, 0, 1, "wait-finished [FRAMES]");
    waitFinished_ = args == 1 ? toInt(arg(1), "FRAMES") : 2000;
    if (waitFinished_ < 1) throw StepError("FRAMES must be at least 1");
  } else if (cmd == "cancel") {
    // cancel PROC: what the node's Cancel button does; fails when PROC has
    // no unfinished work.
    need(w, at, 1, 1, "cancel PROC");
    if (!actions.processor(arg(1)).cancel()) throw StepError(arg(1) + " has no unfinished work to cancel");
  } else if (cmd == "plugin") {
    need(w, at, 1, 1, "plugin FILE");
    actions.loadPlugin(arg(1));
  } else if (cmd == "expect") {
    if (args < 2) throw StepError("usage: expect PROC.PROP JSON");
    std::string text = step.text.substr(step.text.find(arg(1)) + arg(1).size());
    const auto expected = parseJsonOrDiscarded(text);
    if (expected.is_discarded()) throw StepError("the expected value is not JSON: " + text);
    const auto actual = actions.property(arg(1)).toJson();
    if (actual != expected) throw StepError(arg(1) + " is " + actual.dump() + ", expected " + expected.dump());
  } else if (cmd == "expect-status") {
    need(w, at, 2, 1000, "expect-status PROC ready|not-ready|error|working [TEXT...]");
    // Under a frame budget the frames evaluate: the status is what they left.
    if (!app.frameBudget()) app.evaluate();
    const auto status = actions.processor(arg(1)).status();
    const std::string kind = status.isReady()     ? "ready"
                             : status.isError()   ? "error"
                             : status.isWorking() ? "working"
                                                  : "not-ready";
    if (kind != arg(2)) throw StepError(arg(1) + " is " + status.toString() + ", expected " + arg(2));
    for (std::size_t i = 3; i <= args; ++i)
      if (status.reason().find(arg(i)) == std::string::npos)
        throw StepError(arg(1) + ": '" + arg(i) + "' is not in '" + status.toString() + "'");
  } else if (cmd == "expect-connected" || cmd == "expect-not-connected") {
    need(w, at, 2, 2, "expect-connected PROC.OUTPORT PROC.INPORT");
    Outport* o = doc.edited().findOutport(arg(1));
    Inport* i = doc.edited().findInport(arg(2));
    const bool connected = o && i && doc.edited().isConnected(*o, *i);
    if (connected != (cmd == "expect-connected"))
      throw StepError(arg(1) + (connected ? " is" : " is not") + " connected to " + arg(2));
  } else if (cmd == "expect-processors") {
    need(w, at, 1, 1, "expect-processors N");
    const int n = static_cast<int>(doc.edited().processors().size());
    if (n != toInt(arg(1), "N"))
      throw StepError("the network has " + std::to_string(n) + " processor(s), expected " + arg(1));
  } else if (cmd == "expect-position") {
    need(w, at, 3, 4, "expect-position ID X Y [TOLERANCE]");
    const glm::vec2 p = EditorActions::positionOf(actions.processor(arg(1)));
    const glm::vec2 want(toFloat(arg(2), "X"), toFloat(arg(3), "Y"));
    const float tolerance = args == 4 ? toFloat(arg(4), "TOLERANCE") : 0.5f;
    if (glm::any(glm::greaterThan(glm::abs(p - want), glm::vec2(tolerance))))
      throw StepError(arg(1) + " is at " + std::to_string(p.x) + ", " + std::to_string(p.y));
  } else if (cmd == "expect-links") {
    need(w, at, 1, 1, "expect-links N");
    const int n = static_cast<int>(doc.edited().links().size());
    if (n != toInt(arg(1), "N")) throw StepError("the network has " + std::to_string(n) + " link(s), expected " + arg(1));
  } else if (cmd == "expect-dirty" || cmd == "expect-clean") {
    need(w, at, 0, 0, "expect-dirty | expect-clean");
    doc.commit();
    if (doc.isDirty() != (cmd == "expect-dirty"))
      throw StepError(std::string("the workspace is ") + (doc.isDirty() ? "dirty (unsaved changes)" : "clean"));
  } else if (cmd == "expect-no-errors") {
    need(w, at, 0, 0, "expect-no-errors");
    app.evaluate();
    std::string errors;
    for (const auto& p : doc.network().processors())
      if (p->status().isError()) errors += "\n  " + p->id() + ": " + p->status().toString();
    if (!errors.empty()) throw StepError("processors failed:" + errors);
  } else if (cmd == "measure-drag") {
    // measure-drag CANVAS X0 Y0 X1 Y1 [STEPS] [BUTTON]: a canvas drag of
    // STEPS moves (default 20), timed frame by frame (printed when done).
    need(w, at, 5, 7, "measure-drag CANVAS X0 Y0 X1 Y1 [STEPS] [BUTTON]   (canvas pixels)");
    const auto sa = app.canvases().screenPosition(arg(1), {toFloat(arg(2), "X0"), toFloat(arg(3), "Y0")});
    const auto sb = app.canvases().screenPosition(arg(1), {toFloat(arg(4), "X1"), toFloat(arg(5), "Y1")});
    if (!sa || !sb) throw StepError("canvas '" + arg(1) + "' is not shown");
    const int steps = args >= 6 ? static_cast<int>(toFloat(arg(6), "STEPS")) : 20;
    if (steps < 1 || steps > 10000) throw StepError("STEPS must be 1 to 10000");
    app.startDragMeasurement(arg(1));
    app.input().drag(*sa, *sb, args == 7 ? buttonIndex(arg(7)) : 0, false, false, steps);
  } else if (cmd == "expect-drag-coarsened" || cmd == "expect-drag-full-size") {
    // After measure-drag: the drag rendered coarser images (a slow
    // evaluation) or only full-size ones (a cheap one); either way the
    // canvas is back at full size after the release.
    need(w, at, 0, 0, cmd.c_str());
    const auto& m = app.dragMeasurement();
    if (!m.done) throw StepError("no measure-drag has finished");
    auto* canvas = dynamic_cast<Canvas*>(doc.network().find(m.canvas));
    if (!canvas) throw StepError("no canvas '" + m.canvas + "'");
    const glm::ivec2 full = canvas->size();
    auto text = [](glm::ivec2 s) { return std::to_string(s.x) + "x" + std::to_string(s.y); };
    if (m.frames == 0) throw StepError("the drag showed no frame with the button held");
    if (cmd == "expect-drag-coarsened" && !(m.maxFactor > 1 && m.coarsest.x < full.x && m.coarsest.y < full.y))
      throw StepError("the drag was not coarsened: smallest image " + text(m.coarsest) + ", canvas " + text(full));
    if (cmd == "expect-drag-full-size" && (m.maxFactor != 1 || m.coarsest != full))
      throw StepError("the drag was coarsened to " + text(m.coarsest) + " (coarseness " + std::to_string(m.maxFactor) +
                      "), canvas " + text(full));
    if (m.after != full)
      throw StepError("after the release the canvas shows " + text(m.after) + ", not its size " + text(full));
  } else if (cmd == "remember-runs") {
    // Run counts now, for expect-ran / expect-ran-within after some steps.
    need(w, at, 0, 0, "remember-runs");
    app.evaluate();
    rememberedRuns_.clear();
    for (const auto& p : doc.network().processors()) rememberedRuns_[p->id()] = p->stats().runCount;
  } else if (cmd == "expect-ran" || cmd == "expect-ran-within") {
    // expect-ran PROC...: each ran since remember-runs. expect-ran-within
    // PROC...: something ran, and nothing outside the list did.
    need(w, at, 1, 10000, "expect-ran | expect-ran-within PROC...");
    app.evaluate();
    std::set<std::string> listed;
    for (std::size_t i = 1; i <= args; ++i) listed.insert(arg(i));
    std::string ran, outside;
    for (const auto& p : doc.network().processors()) {
      auto it = rememberedRuns_.find(p->id());
      const bool didRun = p->stats().runCount != (it == rememberedRuns_.end() ? 0 : it->second);
      if (didRun) ran += " " + p->id();
      if (didRun && !listed.count(p->id())) outside += " " + p->id();
      if (cmd == "expect-ran" && listed.count(p->id()) && !didRun) throw StepError(p->id() + " did not run");
    }
    if (cmd == "expect-ran-within" && ran.empty()) throw StepError("nothing ran");
    if (cmd == "expect-ran-within" && !outside.empty()) throw StepError("these ran too:" + outside + " (ran:" + ran + ")");
  } else if (cmd == "enter") {
    need(w, at, 1, 1, "enter COMPOSITE");
    try {
      doc.enter(arg(1));
    } catch (const std::runtime_error& e) {
      throw StepError(e.what());
    }
  } else if (cmd == "leave") {
    need(w, at, 0, 0, "leave");
    if (!doc.leave()) throw StepError("not inside a composite");
  } else if (cmd == "group") {
    need(w, at, 1, 10000, "group PROC... [as ID]");
    std::vector<std::string> ids;
    std::string as;
    for (std::size_t i = 1; i <= args; ++i) {
      if (arg(i) == "as" && i + 1 == args) {
        as = arg(i + 1);
        break;
      }
      ids.push_back(arg(i));
    }
    actions.group(ids, as);
  } else if (cmd == "ungroup") {
    need(w, at, 1, 1, "ungroup ID");
    actions.ungroup(arg(1));
  } else if (cmd == "save-composite") {
    need(w, at, 3, 3, "save-composite ID TYPE FILE");
    actions.saveComposite(arg(1), arg(2), arg(3));
  } else if (cmd == "remember") {
    need(w, at, 1, 1, "remember PROC.PROP");
    remembered_[arg(1)] = actions.property(arg(1)).toJson();
  } else if (cmd == "expect-changed") {
    need(w, at, 1, 1, "expect-changed PROC.PROP");
    auto it = remembered_.find(arg(1));
    if (it == remembered_.end()) throw StepError("remember " + arg(1) + " first");
    if (actions.property(arg(1)).toJson() == it->second)
      throw StepError(arg(1) + " did not change (still " + it->second.dump() + ")");
  } else if (cmd == "autosave") {
    need(w, at, 0, 0, "autosave");
    app.autosaveNow();
  } else if (cmd == "crash") {
    // Ends the process the way a crash does: no clean-up, the autosave stays.
    need(w, at, 0, 0, "crash");
    std::cerr << "voxflow-editor: crash requested by the script\n";
    std::_Exit(70);
  } else if (cmd == "restore-autosave") {
    need(w, at, 0, 0, "restore-autosave");
    auto orphans = app.orphanedAutosaves();
    if (orphans.empty()) throw StepError("no autosave of a crashed editor to restore");
    app.restoreAutosave(orphans.front());
  } else if (cmd == "ui-connect" || cmd == "ui-disconnect") {
    // Drags in the network view: from the outport onto the inport, or the
    // connection off its inport onto empty space.
    need(w, at, 2, 2, "ui-connect | ui-disconnect PROC.OUTPORT PROC.INPORT");
    auto& view = app.networkView();
    const auto from = view.portPosition(arg(1), true);
    const auto to = view.portPosition(arg(2), false);
    if (!from) throw StepError("no outport '" + arg(1) + "' in the network view");
    if (!to) throw StepError("no inport '" + arg(2) + "' in the network view");
    if (cmd == "ui-connect") app.input().drag(*from, *to);
    else app.input().drag(*to, view.emptyPointNear(*to));
  } else if (cmd == "ui-move") {
    need(w, at, 3, 3, "ui-move ID DX DY   (screen pixels)");
    const auto p = app.networkView().nodePosition(arg(1));
    if (!p) throw StepError("no processor '" + arg(1) + "' in the network view");
    app.input().drag(*p, *p + glm::vec2(toFloat(arg(2), "DX"), toFloat(arg(3), "DY")));
  } else if (cmd == "ui-select") {
    need(w, at, 1, 2, "ui-select ID [ctrl]");
    const auto p = app.networkView().nodePosition(arg(1));
    if (!p) throw StepError("no processor '" + arg(1) + "' in the network view");
    if (args == 2 && arg(2) != "ctrl") throw StepError("ui-select ID [ctrl]");
    InputFrame f;
    f.mouse = *p;
    f.ctrl = args == 2;
    app.input().add(f);
    app.input().add(f);
    f.buttons[0] = true;
    app.input().add(f);
    f.buttons[0] = false;
    app.input().add(f);
    app.input().add(f);
  } else if (cmd == "ui-canvas-drag" || cmd == "ui-canvas-move") {
    const bool drag = cmd == "ui-canvas-drag";
    if (drag) need(w, at, 5, 6, "ui-canvas-drag CANVAS X0 Y0 X1 Y1 [BUTTON]   (canvas pixels)");
    else need(w, at, 3, 3, "ui-canvas-move CANVAS X Y   (canvas pixels)");
    const glm::vec2 a(toFloat(arg(2), "X"), toFloat(arg(3), "Y"));
    const auto sa = app.canvases().screenPosition(arg(1), a);
    if (!sa) throw StepError("canvas '" + arg(1) + "' is not shown");
    if (drag) {
      const auto sb = app.canvases().screenPosition(arg(1), {toFloat(arg(4), "X1"), toFloat(arg(5), "Y1")});
      app.input().drag(*sa, *sb, args == 6 ? buttonIndex(arg(6)) : 0);
    } else {
      InputFrame f;
      f.mouse = *sa - glm::vec2(3.0f);
      app.input().add(f);
      f.mouse = *sa;
      app.input().add(f);
      app.input().add(f);
    }
  } else if (cmd == "ui-click") {
    need(w, at, 2, 4, "ui-click X Y [BUTTON] [double]   (window pixels)");
    int button = 0;
    bool twice = false;
    for (std::size_t i = 3; i <= args; ++i) {
      if (arg(i) == "double") twice = true;
      else button = buttonIndex(arg(i));
    }
    app.input().click({toFloat(arg(1), "X"), toFloat(arg(2), "Y")}, button, twice);
  } else if (cmd == "ui-drag") {
    need(w, at, 4, 5, "ui-drag X0 Y0 X1 Y1 [BUTTON]   (window pixels)");
    app.input().drag({toFloat(arg(1), "X0"), toFloat(arg(2), "Y0")}, {toFloat(arg(3), "X1"), toFloat(arg(4), "Y1")},
                     args == 5 ? buttonIndex(arg(5)) : 0);
  } else if (cmd == "ui-click-item") {
    need(w, at, 1, 3, "ui-click-item NAME [right] [double]");
    int button = 0;
    bool twice = false;
    for (std::size_t i = 2; i <= args; ++i) {
      if (arg(i) == "double") twice = true;
      else button = buttonIndex(arg(i));
    }
    app.input().click(target(arg(1)).centre(), button, twice);
  } else if (cmd == "ui-drop") {
    // Drags a processor from the list onto the network view so that its node lands at X Y.
    need(w, at, 3, 3, "ui-drop TYPE X Y   (graph coordinates of the node)");
    const UiRect from = target("processor:" + arg(1));
    const glm::vec2 to = app.networkView().toScreen(
        glm::vec2(toFloat(arg(2), "X"), toFloat(arg(3), "Y")) + NetworkView::dropOffset());
    app.input().drag(from.centre(), to, 0, false, false, 12);
  } else if (cmd == "ui-tf-click" || cmd == "ui-tf-drag") {
    const bool drag = cmd == "ui-tf-drag";
    if (drag) need(w, at, 5, 5, "ui-tf-drag PROC.PROP VALUE0 ALPHA0 VALUE1 ALPHA1");
    else need(w, at, 3, 4, "ui-tf-click PROC.PROP VALUE ALPHA [right]");
    const UiRect r = target("tf:" + arg(1));
    auto at2 = [&](const std::string& v, const std::string& a) {
      return r.min + glm::vec2(toFloat(v, "VALUE"), 1.0f - toFloat(a, "ALPHA")) * (r.max - r.min);
    };
    if (drag) app.input().drag(at2(arg(2), arg(3)), at2(arg(4), arg(5)));
    else app.input().click(at2(arg(2), arg(3)), args == 4 ? buttonIndex(arg(4)) : 0);
  } else if (cmd == "ui-key") {
    need(w, at, 1, 1, "ui-key [ctrl+][shift+]KEY");
    std::string k = arg(1);
    bool ctrl = false, shift = false;
    for (;;) {
      if (k.starts_with("ctrl+")) ctrl = true, k = k.substr(5);
      else if (k.starts_with("shift+")) shift = true, k = k.substr(6);
      else break;
    }
    app.input().key(keyCode(k), ctrl, shift);
  } else if (cmd == "log") {
    app.log().info("script: " + step.text.substr(step.text.find("log") + 3));
  } else if (cmd == "quit") {
    need(w, at, 0, 1, "quit [CODE]");
    exitCode_ = args ? toInt(arg(1), "CODE") : 0;
    state_ = State::Finished;
    next_ = steps_.size();
  } else {
    throw StepError("unknown step '" + cmd + "' (known: " + kSteps + ")");
  }
}

}  // namespace voxflow::editor
