#pragma once
// `voxflow-editor --script FILE`: replays a list of actions through the
// editor's own code paths (EditorActions, CanvasView::mouse, the file
// operations, undo) one step per frame in the real window, so that a test
// under xvfb-run drives exactly what a user drives. The format is one step
// per line, documented in docs/editor.md:
//
//   add VolumeSource source 40 40
//   connect source.volume raycaster.volume
//   fail connect source.volume canvas.image     # must be refused
//   set raycaster.mode mip
//   drag canvas 100 100 180 120 left
//   save /tmp/out.json
//   export canvas /tmp/canvas.png
//   quit
//
// A step that fails (or is unknown) stops the script: the editor exits with
// status 1 and prints "FILE:LINE: STEP: why".
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

namespace voxflow::editor {

class EditorApp;
class EditorActions;
class Document;

struct ScriptStep {
  int line = 0;
  std::string text;                 // the whole line, for messages
  std::vector<std::string> words;   // split at blanks, "quoted words" kept whole
  std::string rest;                 // the text after the first two words (for `set`)
};

class ScriptRunner {
 public:
  enum class State { Running, Finished, Failed };

  // Throws std::runtime_error when the file cannot be read.
  static ScriptRunner fromFile(const std::filesystem::path& file);
  static std::vector<ScriptStep> parse(const std::string& text);
  ScriptRunner(std::filesystem::path name, std::vector<ScriptStep> steps)
      : name_(std::move(name)), steps_(std::move(steps)) {}

  // Called once per frame (between NewFrame and Render): runs the next step
  // unless it is waiting for frames to pass.
  State advance(EditorApp& app);
  State state() const { return state_; }
  // Every step's usage line, one a line (`voxflow-editor --help-script`).
  static std::string stepHelp();
  const std::string& failure() const { return failure_; }
  int exitCode() const { return exitCode_; }

 private:
  // Runs one step; throws std::exception with the reason when it fails.
  void run(EditorApp& app, const ScriptStep& step, std::size_t firstWord);

  struct StepDef;
  // One step being run: its words (from `at`, the step's name) and what it works on.
  struct StepCall {
    EditorApp& app;
    EditorActions& actions;
    Document& doc;
    const ScriptStep& step;
    std::size_t at;
    const std::string& cmd;
    std::size_t args;  // the words after the name
    const StepDef& def;
    const std::string& arg(std::size_t i) const { return step.words[at + i]; }
    // Throws "usage: ..." (the step's usage line or `usage`) unless min <= args <= max.
    void need(std::size_t min, std::size_t max, const char* usage = nullptr) const;
    [[noreturn]] void usageError() const;
  };
  struct StepDef {
    std::vector<std::string> names;  // a step may have two spellings of one action (play, pause)
    std::string usage;
    void (*run)(ScriptRunner&, StepCall&);
  };
  static const std::vector<StepDef>& stepTable();

  std::filesystem::path name_;
  std::vector<ScriptStep> steps_;
  std::size_t next_ = 0;
  int waitFrames_ = 0;
  int waitFinished_ = 0;  // wait-finished: frames left
  int waitExport_ = 0;    // wait-export: frames left
  State state_ = State::Running;
  std::string failure_;
  int exitCode_ = 0;
  std::map<std::string, nlohmann::json> remembered_;
  std::map<std::string, std::uint64_t> rememberedRuns_;  // remember-runs: run count per processor
  std::map<std::string, std::pair<glm::vec2, glm::vec2>> rememberedItems_;  // remember-item: where it was drawn
};

}  // namespace voxflow::editor
