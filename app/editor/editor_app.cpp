#include "editor_app.h"

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui_stdlib.h>

#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "base/canvas/canvas.h"
#include "voxflow/data/image.h"
#include "voxflow/graph/evaluator.h"
#include "voxflow/gl/errors.h"
#include "voxflow/gl/gl.h"
#include "editor_font.h"
#include "imgui_glm.h"
#include "ui_targets.h"

namespace voxflow::editor {
namespace {

constexpr double kAutosaveSeconds = 30.0;
constexpr int kSettleFrames = 3;

double seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
    ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

}  // namespace

EditorApp::EditorApp(const EditorOptions& options)
    : scripted_(options.script.has_value()),
      context_(std::make_unique<GlfwContext>(options.windowSize, "Voxflow editor")),
      state_(),
      document_(setup_.registry, log_),
      actions_(document_, setup_, log_),
      networkView_(document_, actions_, setup_.registry, selection_, log_),
      processorList_(setup_.registry, actions_, networkView_, selection_, log_),
      propertyPanel_(document_, files_, outputs_, log_, setup_.modules.propertyWidgets()),
      canvases_(document_, log_),
      time_(document_, actions_, log_),
      timeline_(document_, log_) {
  propertyPanel_.setKeyAction([this](const std::string& path) { timeline_.keyNow(path); });
  log_.info("OpenGL: " + context_->description());
  setUpApplication(setup_, options.plugins);
  for (const auto& w : setup_.warnings) log_.warning(w);
  try {
    loadPythonFiles(setup_, options.python);
  } catch (const std::exception& e) {
    log_.error(e.what());  // the editor still opens; the workspace names the missing types
  }
  log_.info(std::to_string(setup_.registry.all().size()) + " processor types registered");

  evaluation_.gl = context_.get();
  evaluation_.volumeTextures = &volumeTextures_;
  try {
    volumeTextures_.setBudget(gl::VolumeTextures::configuredBudget());
  } catch (const std::invalid_argument& e) {
    log_.error(std::string(e.what()) + "; using " +
               std::to_string(gl::VolumeTextures::defaultBudget() >> 20) + " MB");
    volumeTextures_.setBudget(gl::VolumeTextures::defaultBudget());
  }
  log_.info("volume texture budget: " + std::to_string(volumeTextures_.budget() >> 20) + " MB");
  // Processors may write only files the user chose in a dialog (the property
  // panel adds them): an opened workspace does not choose (output_policy.h).
  evaluation_.outputs = &outputs_;
  evaluation_.progress = [this, last = 0.0](float fraction, std::string_view what) mutable {
    const double now = seconds();
    if (fraction >= 1.0f || now - last > 0.5) {
      last = now;
      log_.info(std::to_string(static_cast<int>(fraction * 100.0f + 0.5f)) + "% " + std::string(what));
    }
  };

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // the layout is the workspace's (layout.h)
  ImGui::StyleColorsDark();
  ImGui::GetStyle().WindowRounding = 0.0f;
  // Dialogs and menus opaque: the dark theme's see-through popups showed
  // the network through the Save dialog.
  ImGui::GetStyle().Colors[ImGuiCol_PopupBg].w = 1.0f;
  log_.info("font: " + loadEditorFont());
  ImGui_ImplGlfw_InitForOpenGL(context_->window(), true);
  ImGui_ImplOpenGL3_Init("#version 450 core");
  imguiReady_ = true;
  glfwSwapInterval(scripted_ ? 0 : 1);
  if (!scripted_) frameBudgetMs_ = kFrameBudgetMs;

  if (options.script) script_ = ScriptRunner::fromFile(*options.script);
  if (options.uiMap) uiMap_.emplace(*options.uiMap);
  if (options.workspace) {
    auto problems = openWorkspace(*options.workspace);
    if (!problems.empty() && !scripted_) {
      loadProblems_ = problems;
      showProblems_ = true;
    }
  }
  if (!scripted_) {
    orphans_ = state_.orphanedAutosaves();
    askRestore_ = !orphans_.empty();
  }
  lastAutosave_ = seconds();
}

EditorApp::~EditorApp() {
  // GL objects go while the context is current, before it does.
  context_->makeCurrent();
  canvases_.releaseTextures();
  document_.reset();
  volumeTextures_.clear();
  if (imguiReady_) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  state_.removeAutosave();
}

void EditorApp::tryAction(const std::function<void()>& action) {
  try {
    action();
  } catch (const std::exception& e) {
    log_.error(e.what());
  } catch (...) {  // plugins are foreign code
    log_.error("the action failed with an exception that is not a std::exception");
  }
}

// ---------------------------------------------------------------- operations

void EditorApp::newWorkspace() {
  document_.reset();
  selection_.clear();
  log_.info("new workspace");
}

std::vector<Problem> EditorApp::openWorkspace(const std::filesystem::path& file) {
  auto problems = document_.open(file);
  selection_.clear();
  if (!document_.path().empty() && document_.path() == std::filesystem::absolute(file).lexically_normal()) {
    state_.addRecent(file);
    log_.info("opened " + file.string() + " (" + std::to_string(document_.network().processors().size()) +
              " processors)");
  }
  for (const auto& p : problems) log_.error(p.toString());
  return problems;
}

void EditorApp::saveWorkspace(const std::filesystem::path& file) {
  document_.save(file);
  state_.addRecent(file);
  state_.removeAutosave();
  lastAutosaveText_.clear();
  log_.info("saved " + file.string());
}

bool EditorApp::undo() {
  const bool done = document_.undo();
  selection_.prune(document_.edited());
  log_.info(done ? "undo" : "nothing to undo");
  return done;
}

bool EditorApp::redo() {
  const bool done = document_.redo();
  selection_.prune(document_.edited());
  log_.info(done ? "redo" : "nothing to redo");
  return done;
}

// GL errors are queued per context: one left by the UI would be reported by
// the next processor that checks (gl::throwOnError). Drain them, and say
// where they came from.
static void drainGlErrors(Log& log, const char* where) {
  for (int i = 0; i < 16; ++i) {
    const GLenum e = glGetError();
    if (e == GL_NO_ERROR) return;
    log.warning(std::string("OpenGL error ") + gl::errorName(e) + " " + where);
  }
}

void EditorApp::evaluate(std::optional<double> budgetMs) {
  drainGlErrors(log_, "before evaluating");
  const auto start = std::chrono::steady_clock::now();
  evaluation_.deadline.reset();
  if (budgetMs)
    evaluation_.deadline = start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                       std::chrono::duration<double, std::milli>(*budgetMs));
  try {
    Evaluator evaluator(document_.network());
    const auto report = evaluator.evaluate(evaluation_);
    evaluationComplete_ = report.complete;
    if (!report.ran.empty()) {
      lastEvaluationRan_ = report.ran.size();
      lastEvaluationMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      // What the whole evaluation would have cost: the time taken over the
      // share of the unfinished work done (a banded render's rows).
      double share = 1.0;
      for (Processor* p : report.unfinished) share = std::min(share, static_cast<double>(p->status().fraction()));
      coarseness_.afterEvaluation(lastEvaluationMs_ / std::max(share, 0.05));
    }
  } catch (const std::exception& e) {
    log_.error(std::string("evaluation failed: ") + e.what());
  } catch (...) {
    log_.error("evaluation failed with an exception that is not a std::exception");
  }
  evaluation_.deadline.reset();
  // Processors may leave their framebuffer, program and vertex array bound.
  // Unbind them: the UI renderer restores what it found bound, and a program
  // deleted meanwhile (its processor removed) would then be an error.
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glUseProgram(0);
  glBindVertexArray(0);
  glActiveTexture(GL_TEXTURE0);
  logStatusChanges();
}

void EditorApp::applyCoarseness() {
  for (const auto& p : document_.network().processors())
    if (auto* canvas = dynamic_cast<Canvas*>(p.get())) canvas->setInteractionCoarseness(coarseness_.factor());
}

void EditorApp::startDragMeasurement(const std::string& canvasId) {
  drag_ = DragMeasurement{};
  drag_.canvas = canvasId;
  drag_.active = true;
}

void EditorApp::recordDragFrame(double frameStart, bool dragging) {
  if (!drag_.active) return;
  auto* canvas = dynamic_cast<Canvas*>(document_.network().find(drag_.canvas));
  const auto image = canvas ? canvas->image() : nullptr;
  const glm::ivec2 size = image ? image->size() : glm::ivec2(0);
  // A frame lasts from its start to the next frame's start (the UI's
  // drawing and the buffer swap included).
  if (drag_.lastFrameStart > 0.0)
    drag_.longestFrameMs = std::max(drag_.longestFrameMs, (frameStart - drag_.lastFrameStart) * 1e3);
  drag_.lastFrameStart = frameStart;
  if (dragging) {
    if (drag_.frames == 0) drag_.start = frameStart;
    ++drag_.frames;
    if (drag_.coarsest == glm::ivec2(0) || size.x * size.y < drag_.coarsest.x * drag_.coarsest.y) drag_.coarsest = size;
    drag_.maxFactor = std::max(drag_.maxFactor, coarseness_.factor());
  } else if (drag_.frames > 0 && drag_.end == 0.0) {
    drag_.end = frameStart;
  }
  if (!dragging && drag_.frames > 0 && !evaluationComplete_) ++drag_.refineFrames;
  if (!input_.pending() && !dragging && evaluationComplete_) {
    drag_.active = false;
    drag_.done = true;
    drag_.after = size;
    char line[256];
    std::snprintf(line, sizeof line,
                  "drag on '%s': %d frames in %.0f ms = %.1f frames/s; coarsest image %dx%d (coarseness %d); "
                  "after the release %dx%d, finished %d frame(s) later; longest frame %.0f ms",
                  drag_.canvas.c_str(), drag_.frames, (drag_.end - drag_.start) * 1e3, drag_.framesPerSecond(),
                  drag_.coarsest.x, drag_.coarsest.y, drag_.maxFactor, drag_.after.x, drag_.after.y,
                  drag_.refineFrames + 1, drag_.longestFrameMs);
    log_.info(line);
    std::cout << line << std::endl;  // for scripts/bench.sh
  }
}

void EditorApp::logStatusChanges() {
  for (const auto& p : document_.network().processors()) {
    const auto status = p->status();
    auto& last = lastStatus_[p->id()];
    const std::string now = status.toString();
    if (now != last && status.isError()) log_.error(p->id() + ": " + now);
    last = now;
  }
}

void EditorApp::exportCanvas(const std::string& canvasId, const std::filesystem::path& file,
                             std::optional<glm::ivec2> size) {
  auto* canvas = dynamic_cast<Canvas*>(document_.network().find(canvasId));
  if (!canvas) throw ActionError("no canvas '" + canvasId + "'");
  const glm::ivec2 old = canvas->size();
  const glm::ivec2 wanted = size.value_or(old);
  const int maxSide = context_->info().maxImageSide();
  if (wanted.x < 1 || wanted.y < 1 || wanted.x > maxSide || wanted.y > maxSide)
    throw ActionError("cannot export " + std::to_string(wanted.x) + "x" + std::to_string(wanted.y) +
                      " pixels: this OpenGL renders 1 to " + std::to_string(maxSide) + " pixels per side");
  if (wanted != old) canvas->setSize(wanted);
  const int factor = canvas->interactionCoarseness();
  canvas->setInteractionCoarseness(1);  // an export is always full size
  evaluate();
  auto image = canvas->image();
  canvas->setInteractionCoarseness(factor);
  if (wanted != old) canvas->setSize(old);  // the next frame renders at the old size again
  if (!image) {
    std::string why = "canvas '" + canvasId + "' has no image: " + canvas->status().toString();
    for (auto* p : Evaluator(document_.network()).order())
      if (!p->status().isReady() && p != canvas) why += "; " + p->id() + ": " + p->status().toString();
    throw ActionError(why);
  }
  if (image->size() != wanted)
    log_.warning("canvas '" + canvasId + "' got a " + std::to_string(image->width()) + "x" +
                 std::to_string(image->height()) + " image, not the requested size");
  try {
    // As `voxflow render --out`: a folder that does not exist yet is made.
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path());
    writePng(*image, file);
  } catch (const std::exception& e) {
    throw ActionError("cannot export canvas '" + canvasId + "' to " + file.string() + ": " + e.what());
  }
  log_.info("exported canvas '" + canvasId + "' (" + std::to_string(image->width()) + "x" +
            std::to_string(image->height()) + ") to " + file.string());
}

void EditorApp::requestScreenshot(const std::filesystem::path& file, int framesFromNow) {
  screenshotFile_ = file;
  screenshotDelay_ = framesFromNow;
}

void EditorApp::takeScreenshot(const std::filesystem::path& file) {
  const glm::ivec2 size = context_->framebufferSize();
  std::vector<unsigned char> pixels(static_cast<std::size_t>(size.x) * size.y * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glReadBuffer(GL_BACK);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, size.x, size.y, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  Image image(size.x, size.y);
  for (int y = 0; y < size.y; ++y)
    for (int x = 0; x < size.x; ++x) {
      const unsigned char* p = &pixels[(static_cast<std::size_t>(size.y - 1 - y) * size.x + x) * 4];
      image.color(x, y) = glm::vec4(p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, 1.0f);
    }
  try {
    writePng(image, file);
    log_.info("screenshot " + file.string() + " (" + std::to_string(size.x) + "x" + std::to_string(size.y) + ")");
  } catch (const std::exception& e) {
    log_.error(e.what());
    if (script_) throw;
  }
}

// ---------------------------------------------------------------- frame loop

int EditorApp::run() {
  double last = seconds();
  while (!quit_) {
    // Sleep while nothing happens; stay live while something is running.
    bool busy = scripted_ || time_.isPlaying() || document_.hasPendingChange() || screenshotFile_;
    for (const auto& p : document_.network().processors())
      if ((!p->isValid() && p->status().isReady()) || p->hasUnfinishedWork()) busy = true;
    // Idle, it sleeps until input arrives (or the next autosave is due);
    // then it draws a few frames more, which Dear ImGui needs to settle what
    // the input began (a menu or a combo opening, a text selection drawn),
    // so nothing waits for the mouse to move again.
    if (busy || settleFrames_ > 0) {
      glfwPollEvents();
      if (settleFrames_ > 0) --settleFrames_;
    } else {
      glfwWaitEventsTimeout(kAutosaveSeconds);
      settleFrames_ = kSettleFrames;
    }
    if (glfwWindowShouldClose(context_->window())) {
      glfwSetWindowShouldClose(context_->window(), GLFW_FALSE);
      if (scripted_) quit_ = true;
      else confirmThen(Pending::Quit);
    }
    const double now = seconds();
    frame(now - last);
    last = now;
  }
  return exitCode_;
}

void EditorApp::frame(double dt) {
  ImGui_ImplOpenGL3_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  input_.apply();
  ImGui::NewFrame();
  uiTargets().newFrame();

  if (script_) {
    const auto state = script_->advance(*this);
    if (state == ScriptRunner::State::Failed) {
      std::cerr << "voxflow-editor: script failed: " << script_->failure() << "\n";
      exitCode_ = 1;
      quit_ = true;
    } else if (state == ScriptRunner::State::Finished) {
      exitCode_ = script_->exitCode();
      quit_ = true;
    }
  }
  timeline_.step(*this, ImGui::GetIO().DeltaTime, evaluationComplete_);  // an export frame, or playback
  const double frameStart = seconds();
  const bool dragging = canvases_.interacting();
  coarseness_.beforeEvaluation(dragging);
  applyCoarseness();
  evaluate(frameBudgetMs_);
  recordDragFrame(frameStart, dragging);
  selection_.prune(document_.edited());
  document_.refreshDirtyWhilePending();
  drawLayout();
  if (const std::string id = networkView_.takeSaveCompositeRequest(); !id.empty())
    files_.open("Save the composite as a processor type", FileDialog::Mode::Save, ".composite.json",
                id + ".composite.json", [this, id](const std::filesystem::path& f) {
                  // The type is named after the file: HeartEdges.composite.json -> HeartEdges.
                  std::string type = f.filename().string();
                  type = type.substr(0, type.find('.'));
                  tryAction([&] { actions_.saveComposite(id, type, f); });
                });
  drawModals();
  files_.draw();
  if (uiMap_) uiMap_->update(*this);
  shortcuts();
  maybeCommit();
  maybeAutosave(seconds());
  context_->setTitle(document_.title());

  ImGui::Render();
  const glm::ivec2 fb = context_->framebufferSize();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, fb.x, fb.y);
  glDisable(GL_SCISSOR_TEST);
  glClearColor(0.09f, 0.09f, 0.11f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  drainGlErrors(log_, "drawing the user interface");
  if (screenshotFile_) {
    if (screenshotDelay_ > 0) {
      --screenshotDelay_;
    } else {
      const auto file = *screenshotFile_;
      screenshotFile_.reset();
      try {
        takeScreenshot(file);
      } catch (const std::exception& e) {
        std::cerr << "voxflow-editor: screenshot failed: " << e.what() << "\n";
        exitCode_ = 1;
        quit_ = true;
      }
    }
  }
  glfwSwapBuffers(context_->window());
  (void)dt;
}

void EditorApp::maybeCommit() {
  // An undo step once the user has finished: no button held, no widget
  // being edited, and a moment of quiet (a wheel zoom is one step).
  if (!document_.hasPendingChange() || time_.isPlaying() || scripted_) return;
  const ImGuiIO& io = ImGui::GetIO();
  for (bool down : io.MouseDown)
    if (down) return;
  if (ImGui::IsAnyItemActive() || document_.secondsSinceChange() < 0.3) return;
  document_.commit();
}

void EditorApp::maybeAutosave(double now) {
  if (scripted_ || now - lastAutosave_ < kAutosaveSeconds) return;
  lastAutosave_ = now;
  if (document_.isDirty()) autosaveNow();
}

void EditorApp::autosaveNow() {
  std::string text = document_.snapshot();
  if (text == lastAutosaveText_) return;
  if (auto err = state_.autosave(text, document_.path())) log_.warning("autosave failed: " + *err);
  else lastAutosaveText_ = std::move(text);
}

void EditorApp::restoreAutosave(const EditorState::Orphan& o) {
  // Read (and checked) first: a damaged autosave leaves the document as it
  // is, unbound from the user's file, and stays on disk (editor_state.h).
  const std::string text = EditorState::readOrphan(o);
  auto problems = document_.restore(text, o.origin);
  selection_.clear();
  for (const auto& p : problems) log_.error("restoring: " + p.toString());
  log_.info("restored unsaved work of " + (o.origin.empty() ? std::string("an untitled workspace") : o.origin.string()) +
            " from " + o.file.string());
  // What did not load is still only in the autosave: it goes once it is all in.
  if (problems.empty()) EditorState::discard(o);
  else log_.warning("the autosave " + o.file.string() + " is kept: " + std::to_string(problems.size()) +
                    " problem(s) while restoring it");
}

// ---------------------------------------------------------------- layout

void EditorApp::drawLayout() {
  drawMenuBar();
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  const glm::vec2 origin(vp->WorkPos.x, vp->WorkPos.y), size(vp->WorkSize.x, vp->WorkSize.y);
  // The sizes are the workspace's (undo, open and new bring theirs).
  layout_.fromJson(document_.network().editorData());
  const Layout::Regions r = layout_.regions(origin, size, canvases_.anyShown());
  // Where each region is, for tests (a canvas must lie in its own).
  for (const auto& [name, region] : {std::pair{"processors", &r.processors}, {"network", &r.network},
                                     {"canvases", &r.canvases}, {"properties", &r.properties},
                                     {"bottom", &r.bottom}})
    uiTargets().record(std::string("region:") + name, {region->min, region->max()});
  auto place = [](const Region& region) {
    ImGui::SetNextWindowPos(iv(region.min));
    ImGui::SetNextWindowSize(iv(region.size));
  };

  place(r.processors);
  if (ImGui::Begin("Processors", nullptr, kPanelFlags)) processorList_.draw();
  ImGui::End();

  place(r.network);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  const std::string networkTitle = "Network - " + (document_.path().empty() ? std::string("untitled")
                                                                           : document_.path().filename().string()) +
                                   (document_.isDirty() ? " (unsaved changes)" : "") + "###network";
  if (ImGui::Begin(networkTitle.c_str(), nullptr,
                   kPanelFlags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse))
    networkView_.draw();
  ImGui::End();
  ImGui::PopStyleVar();

  place(r.properties);
  if (ImGui::Begin("Properties", nullptr, kPanelFlags)) propertyPanel_.draw(selection_.primary(document_.edited()));
  ImGui::End();

  place(r.bottom);
  if (ImGui::Begin("Time and log", nullptr, kPanelFlags | ImGuiWindowFlags_NoTitleBar)) {
    time_.draw(ImGui::GetIO().DeltaTime, evaluationComplete_);
    ImGui::SameLine();
    ImGui::TextDisabled("| last evaluation: %zu ran, %.0f ms", lastEvaluationRan_, lastEvaluationMs_);
    ImGui::Separator();
    timeline_.draw(document_.editedPath().empty() ? selection_.primary(document_.edited()) : nullptr);
    ImGui::Separator();
    drawLog();
  }
  ImGui::End();

  canvases_.draw(r.canvases.min, r.canvases.size, [this](const std::string& id) {
    auto* c = dynamic_cast<Canvas*>(document_.network().find(id));
    exportCanvasId_ = id;
    exportSize_ = c ? c->size() : glm::ivec2(512);
    const auto dir = document_.path().empty() ? std::filesystem::current_path() : document_.path().parent_path();
    exportPath_ = (dir / (id + ".png")).string();
    showExport_ = true;
  });

  if (layout_.drawSplitters(r)) {
    // A resized panel is part of the workspace: saved, undone, marked.
    layout_.toJson(document_.network().editorData());
    document_.markChanged();
  }
}

void EditorApp::drawLog() {
  if (ImGui::SmallButton("Clear")) log_.clear();
  ImGui::SameLine();
  ImGui::TextDisabled("log (%zu)", log_.entries().size());
  ImGui::BeginChild("log_entries", ImVec2(0, 0), false, ImGuiWindowFlags_HorizontalScrollbar);
  for (const auto& e : log_.entries()) {
    const ImVec4 color = e.level == Log::Level::Error     ? ImVec4(1.0f, 0.45f, 0.4f, 1.0f)
                         : e.level == Log::Level::Warning ? ImVec4(0.95f, 0.8f, 0.35f, 1.0f)
                                                          : ImVec4(0.8f, 0.82f, 0.86f, 1.0f);
    ImGui::TextColored(ImVec4(0.5f, 0.5f, 0.55f, 1.0f), "%7.2f", e.time);
    ImGui::SameLine();
    ImGui::TextColored(color, "%s", e.text.c_str());
  }
  if (log_.entries().size() != lastLogSize_) {
    ImGui::SetScrollHereY(1.0f);
    lastLogSize_ = log_.entries().size();
  }
  ImGui::EndChild();
}

namespace {

// Menu entries that scripts can point at ("menu:LABEL").
bool menuItem(const char* label, const char* shortcut = nullptr, bool selected = false, bool enabled = true) {
  const bool clicked = ImGui::MenuItem(label, shortcut, selected, enabled);
  uiTargets().recordLastItem(std::string("menu:") + label);
  return clicked;
}
bool menuItem(const char* label, const char* shortcut, bool* selected) {
  const bool clicked = ImGui::MenuItem(label, shortcut, selected);
  uiTargets().recordLastItem(std::string("menu:") + label);
  return clicked;
}
bool beginMenu(const char* label, bool enabled = true) {
  const bool open = ImGui::BeginMenu(label, enabled);
  uiTargets().recordLastItem(std::string("menu:") + label);
  return open;
}
bool button(const char* label, const char* target) {
  const bool clicked = ImGui::Button(label);
  uiTargets().recordLastItem(target);
  return clicked;
}

}  // namespace

void EditorApp::drawMenuBar() {
  if (!ImGui::BeginMainMenuBar()) return;
  if (beginMenu("File")) {
    if (menuItem("New", keysOf(Command::New))) runCommand(Command::New);
    if (menuItem("Open...", keysOf(Command::Open))) runCommand(Command::Open);
    if (beginMenu("Open recent", !state_.recent().empty())) {
      for (const auto& f : state_.recent())
        if (menuItem(f.string().c_str())) confirmThen(Pending::OpenFile, f);
      ImGui::EndMenu();
    }
    if (menuItem("Save", keysOf(Command::Save))) runCommand(Command::Save);
    if (menuItem("Save as...", keysOf(Command::SaveAs))) runCommand(Command::SaveAs);
    ImGui::Separator();
    if (beginMenu("Export canvas to PNG")) {
      bool any = false;
      for (const auto& p : document_.network().processors())
        if (auto* c = dynamic_cast<Canvas*>(p.get())) {
          any = true;
          if (menuItem(c->id().c_str())) {
            exportCanvasId_ = c->id();
            exportSize_ = c->size();
            exportPath_ = ((document_.path().empty() ? std::filesystem::current_path()
                                                     : document_.path().parent_path()) /
                           (c->id() + ".png"))
                              .string();
            showExport_ = true;
          }
        }
      if (!any) ImGui::TextDisabled("the network has no canvas");
      ImGui::EndMenu();
    }
    if (menuItem("Screenshot of the window...", keysOf(Command::Screenshot))) runCommand(Command::Screenshot);
    ImGui::Separator();
    if (menuItem("Quit", keysOf(Command::Quit))) runCommand(Command::Quit);
    ImGui::EndMenu();
  }
  if (beginMenu("Edit")) {
    if (menuItem("Undo", keysOf(Command::Undo), false, document_.canUndo())) undo();
    if (menuItem("Redo", keysOf(Command::Redo), false, document_.canRedo())) redo();
    ImGui::Separator();
    if (menuItem("Delete selected", keysOf(Command::Delete), false, !selection_.empty())) runCommand(Command::Delete);
    if (menuItem("Select all", keysOf(Command::SelectAll))) runCommand(Command::SelectAll);
    if (menuItem("Group selected into a composite", keysOf(Command::Group), false, !selection_.empty()))
      runCommand(Command::Group);
    ImGui::EndMenu();
  }
  if (beginMenu("View")) {
    if (menuItem("Frame the network", keysOf(Command::FrameAll))) runCommand(Command::FrameAll);
    ImGui::Separator();
    ImGui::TextDisabled("canvases");
    for (const auto& p : document_.network().processors())
      if (dynamic_cast<Canvas*>(p.get())) {
        bool visible = canvases_.isVisible(p->id());
        if (menuItem(p->id().c_str(), nullptr, &visible)) canvases_.setVisible(p->id(), visible);
      }
    ImGui::EndMenu();
  }
  if (beginMenu("Plugins")) {
    if (menuItem("Load plugin..."))
      files_.open("Load plugin", FileDialog::Mode::Open, ".so", std::filesystem::current_path(),
                  [this](const std::filesystem::path& f) { tryAction([&] { actions_.loadPlugin(f); }); });
    if (menuItem("Load plugin folder..."))
      files_.open("Load every plugin of a folder", FileDialog::Mode::Folder, "", std::filesystem::current_path(),
                  [this](const std::filesystem::path& f) { tryAction([&] { actions_.loadPluginFolder(f); }); });
    const auto path = PluginLoader::pathFromEnvironment();
    if (menuItem("Reload VOXFLOW_PLUGIN_PATH", nullptr, false, !path.empty()))
      for (const auto& entry : path) {
        std::error_code ec;
        if (std::filesystem::is_directory(entry, ec)) tryAction([&] { actions_.loadPluginFolder(entry); });
        else tryAction([&] { actions_.loadPlugin(entry); });
      }
    ImGui::Separator();
    ImGui::TextDisabled("modules");
    for (const auto& p : setup_.modules.modules()) {
      int count = 0;
      for (auto* r : setup_.registry.all()) count += r->origin == p.name;
      ImGui::Text("%s %d: %d processor(s)%s%s", p.name.c_str(), p.version, count,
                  p.file.empty() ? " (built in)" : " from ", p.file.string().c_str());
    }
    ImGui::EndMenu();
  }
  if (beginMenu("Help")) {
    if (menuItem("About")) showAbout_ = true;
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void EditorApp::shortcuts() {
  // The table (shortcuts.h) is what the menus show; the network view acts
  // on its own keys (Delete, F) while it has the focus.
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput || files_.isOpen()) return;
  for (const auto& s : shortcutTable())
    if (!s.networkView && pressed(s)) runCommand(s.command);
}

void EditorApp::runCommand(Command command) {
  switch (command) {
    case Command::New: confirmThen(Pending::New); break;
    case Command::Open: confirmThen(Pending::Open); break;
    case Command::Save: saveOrSaveAs(); break;
    case Command::SaveAs: chooseSaveAs(); break;
    case Command::Quit: confirmThen(Pending::Quit); break;
    case Command::Undo: undo(); break;
    case Command::Redo: redo(); break;
    case Command::SelectAll:
      for (const auto& p : document_.edited().processors()) selection_.add(p->id());
      break;
    case Command::Group:
      if (selection_.empty()) {
        log_.warning("Group: select the processors to group first");
      } else {
        const auto ids = selection_.ids();
        tryAction([&] { selection_.set(actions_.group(ids)); });
      }
      break;
    case Command::Delete: {
      const auto ids = selection_.ids();
      selection_.clear();
      tryAction([&] { actions_.removeProcessors(ids); });
      break;
    }
    case Command::FrameAll: networkView_.frameAll(); break;
    case Command::Screenshot:
      files_.open("Save screenshot", FileDialog::Mode::Save, ".png", "screenshot.png",
                  [this](const std::filesystem::path& f) { requestScreenshot(f, 1); });
      break;
  }
}

// ---------------------------------------------------------------- files and dialogs

void EditorApp::confirmThen(Pending action, std::filesystem::path file) {
  pending_ = action;
  pendingFile_ = std::move(file);
  if (document_.commit(), document_.isDirty()) askDiscard_ = true;
  else doPending();
}

void EditorApp::doPending() {
  const Pending p = pending_;
  pending_ = Pending::None;
  switch (p) {
    case Pending::New: newWorkspace(); break;
    case Pending::Open: chooseOpen(); break;
    case Pending::OpenFile: openWorkspace(pendingFile_); break;
    case Pending::Quit: quit_ = true; break;
    case Pending::None: break;
  }
}

void EditorApp::chooseOpen() {
  const auto start = document_.path().empty() ? std::filesystem::current_path() : document_.path().parent_path();
  files_.open("Open workspace", FileDialog::Mode::Open, ".json", start, [this](const std::filesystem::path& f) {
    auto problems = openWorkspace(f);
    if (!problems.empty()) {
      loadProblems_ = problems;
      showProblems_ = true;
    }
  });
}

void EditorApp::chooseSaveAs() {
  const auto start = document_.path().empty() ? std::filesystem::current_path() / "untitled.json" : document_.path();
  files_.open("Save workspace as", FileDialog::Mode::Save, ".json", start,
              [this](const std::filesystem::path& f) { tryAction([&] { saveWorkspace(f); }); });
}

void EditorApp::saveOrSaveAs() {
  if (document_.path().empty()) chooseSaveAs();
  else tryAction([&] { saveWorkspace(document_.path()); });
}

void EditorApp::drawModals() {
  if (askDiscard_) {
    ImGui::OpenPopup("Unsaved changes");
    askDiscard_ = false;
  }
  if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("%s has unsaved changes.", document_.path().empty() ? "The workspace"
                                                                    : document_.path().filename().string().c_str());
    if (button("Save", "dialog:Save changes")) {
      ImGui::CloseCurrentPopup();
      if (document_.path().empty()) {
        pending_ = Pending::None;
        chooseSaveAs();
      } else {
        bool saved = false;
        tryAction([&] {
          saveWorkspace(document_.path());
          saved = true;
        });
        if (saved) doPending();
      }
    }
    ImGui::SameLine();
    if (button("Discard changes", "dialog:Discard changes")) {
      ImGui::CloseCurrentPopup();
      doPending();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) {
      pending_ = Pending::None;
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (askRestore_) {
    ImGui::OpenPopup("Restore unsaved work?");
    askRestore_ = false;
  }
  if (ImGui::BeginPopupModal("Restore unsaved work?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted("An editor that did not exit normally left unsaved work:");
    for (std::size_t i = 0; i < orphans_.size(); ++i) {
      const auto& o = orphans_[i];
      ImGui::PushID(static_cast<int>(i));
      ImGui::BulletText("%s (%s)", o.origin.empty() ? "untitled" : o.origin.string().c_str(),
                        o.file.filename().string().c_str());
      ImGui::SameLine();
      if (ImGui::SmallButton("Restore")) {
        try {
          restoreAutosave(o);
        } catch (const std::exception& e) {
          log_.error(e.what());
        }
        orphans_.clear();
        ImGui::CloseCurrentPopup();
      }
      ImGui::SameLine();
      if (ImGui::SmallButton("Discard")) {
        EditorState::discard(o);
        orphans_.erase(orphans_.begin() + static_cast<long>(i));
        if (orphans_.empty()) ImGui::CloseCurrentPopup();
      }
      ImGui::PopID();
      if (orphans_.empty()) break;
    }
    if (ImGui::Button("Decide later")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (showProblems_) {
    ImGui::OpenPopup("Workspace problems");
    showProblems_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(720, 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Workspace problems")) {
    ImGui::TextWrapped("The workspace loaded with %zu problem(s); what could be built is shown:", loadProblems_.size());
    for (const auto& p : loadProblems_) ImGui::BulletText("%s", p.toString().c_str());
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (showExport_) {
    ImGui::OpenPopup("Export canvas");
    showExport_ = false;
  }
  if (ImGui::BeginPopupModal("Export canvas", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Render canvas '%s' at a chosen size and save it as PNG.", exportCanvasId_.c_str());
    ImGui::SetNextItemWidth(200);
    ImGui::InputInt2("size (pixels)", &exportSize_.x);
    // The GL's own limit (image_size_limit.h), the same one `voxflow render` applies.
    exportSize_ = glm::clamp(exportSize_, glm::ivec2(1), glm::ivec2(context_->info().maxImageSide()));
    ImGui::SameLine();
    if (ImGui::SmallButton("x2")) exportSize_ *= 2;
    ImGui::SetNextItemWidth(460);
    ImGui::InputText("file", &exportPath_);
    if (button("Export", "dialog:Export")) {
      tryAction([&] { exportCanvas(exportCanvasId_, exportPath_, exportSize_); });
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }

  if (showAbout_) {
    ImGui::OpenPopup("About");
    showAbout_ = false;
  }
  if (ImGui::BeginPopupModal("About", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("Voxflow editor");
    ImGui::Text("OpenGL: %s", context_->description().c_str());
    ImGui::Text("Dear ImGui %s", IMGUI_VERSION);
    ImGui::Text("state folder: %s", state_.folder().string().c_str());
    if (ImGui::Button("OK")) ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
  }
}

}  // namespace voxflow::editor
