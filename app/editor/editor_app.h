#pragma once
// The editor application: the window, the frame loop, the layout of the
// panels, menus, shortcuts and dialogs, and the operations they share with
// scripts (open, save, export, screenshot, undo).
//
// Each frame: poll input, run a script step (if scripted), evaluate the
// network (only invalid processors run), draw the panels, record an undo
// step if the user has finished a change, autosave if due, render, take a
// requested screenshot, swap.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "canvas_view.h"
#include "common/app_setup.h"
#include "document.h"
#include "editor_actions.h"
#include "editor_options.h"
#include "editor_state.h"
#include "file_dialog.h"
#include "glfw_context.h"
#include "interaction_coarseness.h"
#include "layout.h"
#include "log.h"
#include "network_view.h"
#include "processor_list.h"
#include "property_panel.h"
#include "script_runner.h"
#include "selection.h"
#include "shortcuts.h"
#include "synthetic_input.h"
#include "time_control.h"
#include "timeline.h"
#include "ui_map.h"
#include "voxflow/graph/evaluation_context.h"
#include "voxflow/gl/volume_textures.h"

namespace voxflow::editor {

class EditorApp {
 public:
  // Opens the window (throws gl::Unavailable without a display) and loads
  // plugins (throws PluginError for a bad --plugin).
  explicit EditorApp(const EditorOptions& options);
  ~EditorApp();

  // The frame loop; returns the exit status.
  int run();

  // Operations shared by menus, shortcuts and scripts (no confirmation asked).
  void newWorkspace();
  std::vector<Problem> openWorkspace(const std::filesystem::path& file);
  void saveWorkspace(const std::filesystem::path& file);  // throws
  bool undo();
  bool redo();
  // Renders `canvasId` at `size` (default: its own), writes the PNG and
  // restores the canvas size. Throws ActionError.
  void exportCanvas(const std::string& canvasId, const std::filesystem::path& file,
                    std::optional<glm::ivec2> size = std::nullopt);
  // Captures the whole window `framesFromNow` frames later (0: this frame).
  void requestScreenshot(const std::filesystem::path& file, int framesFromNow = 0);
  // Runs what is invalid now, to the end (scripts, exports).
  void evaluate() { evaluate(std::nullopt); }
  // The time one frame's evaluation may take before it hands back to the
  // window (EvaluationContext::deadline): a ray caster then renders in
  // bands and a file is read on a thread, across frames. nullopt: each
  // frame evaluates to the end. Interactive default kFrameBudgetMs; scripts
  // start without one (their steps expect finished work) and set it with
  // the `frame-budget` step.
  static constexpr double kFrameBudgetMs = 50.0;
  void setFrameBudget(std::optional<double> ms) { frameBudgetMs_ = ms; }
  std::optional<double> frameBudget() const { return frameBudgetMs_; }
  // Whether the last evaluation finished everything (nothing waits for a later frame).
  bool evaluationComplete() const { return evaluationComplete_; }
  // Writes the autosave file now (also done every 30 s while there are unsaved changes).
  void autosaveNow();
  // Autosaves left by editors that did not exit normally (crashed).
  std::vector<EditorState::Orphan> orphanedAutosaves() const { return state_.orphanedAutosaves(); }
  // Takes over an orphaned autosave as an unsaved document and removes the file.
  void restoreAutosave(const EditorState::Orphan& orphan);

  Document& document() { return document_; }
  EditorActions& actions() { return actions_; }
  CanvasView& canvases() { return canvases_; }
  TimeControl& time() { return time_; }
  Timeline& timeline() { return timeline_; }
  Selection& selection() { return selection_; }
  SyntheticInput& input() { return input_; }
  NetworkView& networkView() { return networkView_; }
  Log& log() { return log_; }
  Layout& layout() { return layout_; }
  PropertyPanel& propertyPanel() { return propertyPanel_; }

  // What a measured canvas drag showed (the `measure-drag` script step):
  // frames while the button was held, their wall time, the smallest image
  // the canvas got and the largest coarseness used, and the image size once
  // the mouse was released.
  // Done once the picture after the release is finished (it may take
  // several frames under a frame budget): `refineFrames` of them, and the
  // longest frame of the whole measurement (drag and refinement).
  struct DragMeasurement {
    std::string canvas;
    bool active = false, done = false;
    int frames = 0, refineFrames = 0;
    double start = 0.0, end = 0.0, lastFrameStart = 0.0, longestFrameMs = 0.0;
    glm::ivec2 coarsest{0};
    int maxFactor = 1;
    glm::ivec2 after{0};
    double framesPerSecond() const { return end > start ? frames / (end - start) : 0.0; }
  };
  void startDragMeasurement(const std::string& canvasId);
  const DragMeasurement& dragMeasurement() const { return drag_; }

 private:
  enum class Pending { None, New, Open, OpenFile, Quit };

  void frame(double dt);
  void evaluate(std::optional<double> budgetMs);
  void drawLayout();
  void drawMenuBar();
  void drawLog();
  void drawModals();
  void shortcuts();
  // What a shortcut or its menu entry does (shortcuts.h).
  void runCommand(Command command);
  void maybeCommit();
  void maybeAutosave(double now);
  void takeScreenshot(const std::filesystem::path& file);
  // Runs `action` now, or after asking when there are unsaved changes.
  void confirmThen(Pending action, std::filesystem::path file = {});
  void doPending();
  void chooseOpen();
  void chooseSaveAs();
  void saveOrSaveAs();
  void tryAction(const std::function<void()>& action);
  void logStatusChanges();

  bool scripted_;
  OutputPolicy outputs_;  // files chosen in dialogs: where processors may write
  // Declaration order is destruction order reversed: the context outlives
  // every GL object (textures, processors), the plugins every network.
  std::unique_ptr<GlfwContext> context_;
  AppSetup setup_;
  Log log_;
  EditorState state_;
  Document document_;
  EditorActions actions_;
  Selection selection_;
  FileDialog files_;
  NetworkView networkView_;
  ProcessorList processorList_;
  PropertyPanel propertyPanel_;
  CanvasView canvases_;
  TimeControl time_;
  Timeline timeline_;
  std::optional<ScriptRunner> script_;
  std::optional<UiMap> uiMap_;
  SyntheticInput input_;
  gl::VolumeTextures volumeTextures_;
  EvaluationContext evaluation_;
  bool imguiReady_ = false;
  InteractionCoarseness coarseness_;
  Layout layout_;
  DragMeasurement drag_;
  void applyCoarseness();
  void recordDragFrame(double frameStart, bool dragging);

  int settleFrames_ = 0;  // frames still drawn after an input woke the loop
  bool quit_ = false;
  int exitCode_ = 0;
  Pending pending_ = Pending::None;
  std::filesystem::path pendingFile_;
  bool askDiscard_ = false;
  std::optional<std::filesystem::path> screenshotFile_;
  int screenshotDelay_ = 0;
  std::string exportCanvasId_;
  glm::ivec2 exportSize_{512, 512};
  std::string exportPath_;
  bool showExport_ = false;
  std::vector<EditorState::Orphan> orphans_;
  bool askRestore_ = false;
  std::vector<Problem> loadProblems_;
  bool showProblems_ = false;
  bool showAbout_ = false;
  double lastAutosave_ = 0.0;
  std::string lastAutosaveText_;
  std::map<std::string, std::string> lastStatus_;
  std::size_t lastLogSize_ = 0;
  double lastEvaluationMs_ = 0.0;
  std::optional<double> frameBudgetMs_;
  bool evaluationComplete_ = true;
  std::size_t lastEvaluationRan_ = 0;
};

}  // namespace voxflow::editor
