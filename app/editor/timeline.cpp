#include "timeline.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <signal.h>

#include "../voxflow/ffmpeg_pipe.h"
#include "base/canvas/canvas.h"
#include "document.h"
#include "editor_app.h"
#include "log.h"
#include "ui_targets.h"
#include "voxflow/animation/property_target.h"
#include "voxflow/data/image.h"

namespace voxflow::editor {
namespace {

constexpr const char* kFormats[] = {"png", "mp4", "webm", "gif"};

std::vector<Canvas*> canvasesOf(Network& net) {
  std::vector<Canvas*> out;
  for (const auto& p : net.processors())
    if (auto* c = dynamic_cast<Canvas*>(p.get())) out.push_back(c);
  return out;
}

animation::Track* findTrack(animation::Animation& a, const std::string& target) {
  for (auto& t : a.tracks)
    if (t.target == target) return &t;
  return nullptr;
}

// The key of `track` at `time` (within half a millisecond: times typed in
// a script or snapped to frames), or keys.end().
std::vector<animation::Key>::iterator keyAt(animation::Track& track, double time) {
  return std::find_if(track.keys.begin(), track.keys.end(),
                      [&](const animation::Key& k) { return std::abs(k.time - time) < 5e-4; });
}

}  // namespace

struct Timeline::Job {
  AnimationExportOptions options;
  animation::Animation anim;
  int first = 0, last = 0, next = 0;
  unsigned generation = 0;  // the document's network when it started
  // By id, looked up each frame: an undo or a new workspace may replace them.
  std::vector<std::string> canvases;
  std::map<std::string, glm::ivec2> oldSizes;
  std::optional<cli::VideoFormat> video;
  std::optional<std::filesystem::path> ffmpeg;
  std::map<std::string, std::unique_ptr<cli::FfmpegPipe>> encoders;
  // While a video is fed, a dead ffmpeg must be a write error, not SIGPIPE
  // ending the editor (voxflow animate ignores it the same way, stop_signals.cpp).
  struct sigaction oldPipe {};
  bool pipeIgnored = false;
  void ignorePipe() {
    struct sigaction ignore {};
    ignore.sa_handler = SIG_IGN;
    sigemptyset(&ignore.sa_mask);
    pipeIgnored = sigaction(SIGPIPE, &ignore, &oldPipe) == 0;
  }
  ~Job() {
    encoders.clear();  // stops an unfinished ffmpeg and removes its partial file
    if (pipeIgnored) sigaction(SIGPIPE, &oldPipe, nullptr);
  }
};

Timeline::Timeline(Document& document, Log& log) : doc_(document), log_(log) {}
Timeline::~Timeline() = default;

animation::Animation Timeline::current() const {
  if (doc_.animation()) return *doc_.animation();
  animation::Animation a;
  a.clock.duration = 2.0;  // a new animation: two seconds at 25 frames per second
  a.clock.fps = 25.0;
  return a;
}

int Timeline::frameOf(double time) const {
  const auto a = current();
  const int count = a.clock.frameCount();
  return std::clamp(static_cast<int>(std::lround(time * a.clock.fps)), 0, std::max(0, count - 1));
}

void Timeline::applyFrame(int frame) {
  if (!doc_.animation()) return;
  try {
    animation::applyAnimationFrame(*doc_.animation(), doc_.network(), frame);
  } catch (const std::exception& e) {
    log_.error(e.what());
  }
}

void Timeline::addKey(const std::string& target, double time) {
  if (!std::isfinite(time) || time < 0.0) throw std::runtime_error("a key's time is 0 s or later, not " + std::to_string(time));
  auto found = findPropertyTarget(doc_.network(), target);
  if (!found.property) throw std::runtime_error(found.error);
  animation::Animation a = current();
  if (time > a.clock.duration) a.clock.duration = time;  // a key after the end lengthens the animation
  animation::Key key;
  key.time = time;
  key.value = found.property->toJson();
  if (animation::valueKindOf(found.property->typeName()) == animation::ValueKind::Discrete)
    key.interpolation = animation::Interpolation::Step;  // a bool or option can only step
  animation::Track* track = findTrack(a, target);
  if (!track) {
    a.tracks.push_back({target, {}});
    track = &a.tracks.back();
  }
  if (auto it = keyAt(*track, time); it != track->keys.end()) {
    key.interpolation = it->interpolation;  // re-keying keeps how the segment runs
    key.easing = it->easing;
    *it = key;
  } else {
    track->keys.push_back(key);
  }
  track->sortKeys();
  // The one check loading does (not derived, the value accepted).
  std::vector<Problem> problems;
  animation::checkAnimation(a, doc_.network(), problems);
  if (!problems.empty()) throw std::runtime_error(problems.front().toString());
  doc_.setAnimation(std::move(a));
  log_.info("key " + target + " at " + std::to_string(time) + " s = " + key.value.dump());
}

void Timeline::keyNow(const std::string& target) {
  try {
    addKey(target, current().clock.timeOfFrame(frameOf(time_)));
  } catch (const std::exception& e) {
    log_.error(e.what());
  }
}

void Timeline::moveKey(const std::string& target, double from, double to) {
  animation::Animation a = current();
  animation::Track* track = findTrack(a, target);
  if (!track) throw std::runtime_error("no track '" + target + "'");
  auto it = keyAt(*track, from);
  if (it == track->keys.end()) throw std::runtime_error("'" + target + "' has no key at " + std::to_string(from) + " s");
  if (!std::isfinite(to) || to < 0.0) throw std::runtime_error("a key's time is 0 s or later");
  if (keyAt(*track, to) != track->keys.end() && keyAt(*track, to) != it)
    throw std::runtime_error("'" + target + "' has a key at " + std::to_string(to) + " s already");
  it->time = to;
  if (to > a.clock.duration) a.clock.duration = to;
  track->sortKeys();
  doc_.setAnimation(std::move(a));
  log_.info("moved the key of " + target + " from " + std::to_string(from) + " s to " + std::to_string(to) + " s");
}

void Timeline::deleteKey(const std::string& target, double time) {
  animation::Animation a = current();
  animation::Track* track = findTrack(a, target);
  if (!track) throw std::runtime_error("no track '" + target + "'");
  auto it = keyAt(*track, time);
  if (it == track->keys.end()) throw std::runtime_error("'" + target + "' has no key at " + std::to_string(time) + " s");
  track->keys.erase(it);
  // A track without keys animates nothing: it goes with its last key.
  if (track->keys.empty())
    a.tracks.erase(std::remove_if(a.tracks.begin(), a.tracks.end(), [&](const auto& t) { return t.target == target; }),
                   a.tracks.end());
  doc_.setAnimation(std::move(a));
  log_.info("deleted the key of " + target + " at " + std::to_string(time) + " s");
}

void Timeline::setClock(double duration, double fps) {
  if (!(duration > 0.0 && std::isfinite(duration))) throw std::runtime_error("the duration is more than 0 s");
  if (!(fps > 0.0 && fps <= 1000.0)) throw std::runtime_error("fps is in (0, 1000]");
  if (duration * fps > animation::AnimationClock::kMaxFrames) throw std::runtime_error("too many frames");
  animation::Animation a = current();
  a.clock.duration = duration;
  a.clock.fps = fps;
  doc_.setAnimation(std::move(a));
  time_ = std::min(time_, duration);
}

std::size_t Timeline::keyCount(const std::string& target) const {
  if (!doc_.animation()) return 0;
  for (const auto& t : doc_.animation()->tracks)
    if (t.target == target) return t.keys.size();
  return 0;
}

void Timeline::scrub(double time) {
  const auto a = current();
  time_ = std::clamp(std::isfinite(time) ? time : 0.0, 0.0, a.clock.duration);
  applyFrame(frameOf(time_));
}

// ---------------------------------------------------------------- export

void Timeline::startExport(const AnimationExportOptions& options) {
  if (job_) throw std::runtime_error("an export is under way: cancel it first");
  if (!doc_.animation()) throw std::runtime_error("the workspace has no animation: add a key first");
  auto job = std::make_unique<Job>();
  job->options = options;
  job->anim = *doc_.animation();
  if (options.fps) {
    if (!(*options.fps > 0.0 && *options.fps <= 1000.0))
      throw std::runtime_error("fps is in (0, 1000], not " + std::to_string(*options.fps));
    job->anim.clock.fps = *options.fps;
  }
  if (options.format != "png") {
    job->video = cli::parseVideoFormat(options.format);
    if (!job->video) throw std::runtime_error("the format is png, mp4, webm or gif, not '" + options.format + "'");
  }
  if (job->anim.clock.duration * job->anim.clock.fps > animation::AnimationClock::kMaxFrames)
    throw std::runtime_error("too many frames");
  const int count = job->anim.clock.frameCount();
  if (count < 1) throw std::runtime_error("the animation has no frames");
  job->first = 0;
  job->last = count - 1;
  if (options.frames) {
    if (options.frames->first < 0 || options.frames->first > options.frames->second || options.frames->second >= count)
      throw std::runtime_error("frames " + std::to_string(options.frames->first) + ":" +
                               std::to_string(options.frames->second) + ": the animation has frames 0 to " +
                               std::to_string(count - 1));
    job->first = options.frames->first;
    job->last = options.frames->second;
  }
  const auto canvases = canvasesOf(doc_.network());
  for (auto* c : canvases) job->canvases.push_back(c->id());
  job->generation = doc_.generation();
  if (canvases.empty()) throw std::runtime_error("the network has no Canvas to export");
  if (options.size && (options.size->x < 1 || options.size->y < 1))
    throw std::runtime_error("the size is at least 1x1");
  std::error_code ec;
  std::filesystem::create_directories(options.dir, ec);
  if (ec) throw std::runtime_error("cannot make the folder " + options.dir.string() + ": " + ec.message());
  if (job->video) {
    job->ffmpeg = cli::findFfmpeg();
    if (job->ffmpeg) job->ignorePipe();
    if (!job->ffmpeg)
      log_.warning("no ffmpeg program on PATH: writing the PNG frames, no " + options.format + " video");
  }
  for (auto* c : canvases) {
    job->oldSizes[c->id()] = c->size();
    if (options.size) c->setSize(*options.size);
  }
  job->next = job->first;
  result_ = {ExportResult::State::Running, 0, job->last - job->first + 1, ""};
  log_.info("exporting frames " + std::to_string(job->first) + " to " + std::to_string(job->last) + " to " +
            options.dir.string());
  job_ = std::move(job);
}

void Timeline::finishExport(ExportResult::State state, std::string message) {
  if (!job_) return;
  for (auto& [id, encoder] : job_->encoders) {
    try {
      encoder->finish();  // a cancelled video still holds the frames so far
    } catch (const std::exception& e) {
      if (state == ExportResult::State::Done) state = ExportResult::State::Failed;
      message += (message.empty() ? "" : "; ") + std::string(e.what());
    }
  }
  if (job_->generation == doc_.generation())
    for (auto& [id, size] : job_->oldSizes)
      if (auto* c = dynamic_cast<Canvas*>(doc_.network().find(id))) c->setSize(size);
  job_.reset();
  result_.state = state;
  result_.message = message;
  const std::string what = std::to_string(result_.written) + " of " + std::to_string(result_.total) + " frame(s)";
  if (state == ExportResult::State::Failed) log_.error("export failed after " + what + ": " + message);
  else log_.info(std::string(state == ExportResult::State::Cancelled ? "export cancelled after " : "exported ") + what);
  applyFrame(frameOf(time_));  // back to what the timeline showed
}

void Timeline::cancelExport() {
  if (!job_) throw std::runtime_error("no export is under way");
  // Frames are rendered between editor frames, so none is half done here.
  finishExport(ExportResult::State::Cancelled, "cancelled");
}

void Timeline::step(EditorApp& app, double dt, bool pictureFinished) {
  if (job_) {
    Job& j = *job_;
    const int f = j.next;
    if (j.generation != doc_.generation()) {
      finishExport(ExportResult::State::Cancelled, "another workspace was opened");
      return;
    }
    try {
      std::vector<Canvas*> canvases;
      for (const auto& id : j.canvases) {
        auto* c = dynamic_cast<Canvas*>(doc_.network().find(id));
        if (!c) throw std::runtime_error("canvas '" + id + "' is gone");
        canvases.push_back(c);
      }
      animation::applyAnimationFrame(j.anim, doc_.network(), f);
      for (auto* c : canvases) c->setInteractionCoarseness(1);
      app.evaluate();  // to the end, no frame budget: the picture voxflow animate renders
      for (auto* c : canvases) {
        auto image = c->image();
        if (!image) throw std::runtime_error("canvas '" + c->id() + "' has no image: " + c->status().toString());
        writePng(*image, j.options.dir / cli::frameFileName(c->id(), f));
        if (j.video && j.ffmpeg) {
          auto& encoder = j.encoders[c->id()];
          if (!encoder)
            encoder = std::make_unique<cli::FfmpegPipe>(
                *j.ffmpeg, *j.video, image->width(), image->height(), j.anim.clock.fps,
                j.options.dir / (c->id() + "." + cli::videoExtension(*j.video)));
          encoder->writeRgba(image->rgba8());
        }
      }
    } catch (const std::exception& e) {
      finishExport(ExportResult::State::Failed, "frame " + std::to_string(f) + ": " + e.what());
      return;
    }
    ++result_.written;
    if (++j.next > j.last) finishExport(ExportResult::State::Done, "");
    return;
  }
  if (!playing_ || !doc_.animation() || !pictureFinished) return;
  const auto& a = *doc_.animation();
  time_ += dt;
  if (time_ >= a.clock.duration) time_ = std::fmod(time_, std::max(1e-6, a.clock.duration));  // loops
  applyFrame(frameOf(time_));
}

// ---------------------------------------------------------------- drawing

void Timeline::draw(Processor* selected) {
  const auto a = current();
  ImGui::PushID("timeline");
  if (ImGui::Button(playing_ ? "Pause##anim" : "Play##anim")) playing_ = !playing_;
  uiTargets().recordLastItem("timeline:play");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Play the animation (the time step above plays the data's time)");
  ImGui::SameLine();
  float t = static_cast<float>(time_);
  ImGui::SetNextItemWidth(260.0f);
  const std::string label = "frame " + std::to_string(frameOf(time_)) + " (%.2f s)";
  if (ImGui::SliderFloat("##animtime", &t, 0.0f, static_cast<float>(a.clock.duration), label.c_str())) scrub(t);
  uiTargets().recordLastItem("timeline:time");
  ImGui::SameLine();
  // The key: a property of the selected processor, keyed at the time shown.
  if (selected) {
    std::vector<std::string> ids;
    for (const Property* p : selected->properties())
      if (!p->isDerived()) ids.push_back(p->id());
    if (std::find(ids.begin(), ids.end(), keyProperty_) == ids.end()) keyProperty_ = ids.empty() ? "" : ids.front();
    ImGui::SetNextItemWidth(150.0f);
    const bool open = ImGui::BeginCombo("##keyprop", keyProperty_.c_str());
    uiTargets().recordLastItem("timeline:property");
    if (open) {
      for (const auto& id : ids) {
        if (ImGui::Selectable(id.c_str(), id == keyProperty_)) keyProperty_ = id;
        uiTargets().recordLastItem("option:" + id);
      }
      ImGui::EndCombo();
    }
    ImGui::SameLine();
    if (ImGui::Button("Key") && !keyProperty_.empty()) keyNow(selected->id() + "." + keyProperty_);
    uiTargets().recordLastItem("timeline:key");
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Key the chosen property's current value at the time shown");
    ImGui::SameLine();
  }
  if (ImGui::Button("Export...##anim")) {
    showExport_ = true;
    dialogFirst_ = 0, dialogLast_ = -1, dialogFps_ = 0.0f;  // the animation's, as it is now
  }
  uiTargets().recordLastItem("timeline:export");
  ImGui::SameLine();
  float duration = static_cast<float>(a.clock.duration), fps = static_cast<float>(a.clock.fps);
  ImGui::SetNextItemWidth(70.0f);
  const bool d = ImGui::InputFloat("s##duration", &duration, 0.0f, 0.0f, "%.2f", ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(50.0f);
  const bool f = ImGui::InputFloat("fps##fps", &fps, 0.0f, 0.0f, "%.0f", ImGuiInputTextFlags_EnterReturnsTrue);
  if (d || f) try {
      setClock(duration, fps);
    } catch (const std::exception& e) {
      log_.error(e.what());
    }
  ImGui::SameLine();
  ImGui::TextDisabled("%d frames", a.clock.frameCount());

  // One row per track: its name, then its keys along the time axis.
  const float rowHeight = ImGui::GetFrameHeight();
  const float nameWidth = 200.0f;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const bool wasDragging = drag_.active;
  // The rows scroll within at most half of what is left, so the log below stays in view.
  const float rowsHeight = std::min(static_cast<float>(a.tracks.size()) * ImGui::GetFrameHeightWithSpacing(),
                                    std::max(ImGui::GetFrameHeightWithSpacing(), ImGui::GetContentRegionAvail().y * 0.5f));
  if (!a.tracks.empty()) ImGui::BeginChild("##tracks", ImVec2(0.0f, rowsHeight), false);
  dl = ImGui::GetWindowDrawList();
  bool openMenu = false;
  for (const auto& track : a.tracks) {
    ImGui::PushID(track.target.c_str());
    ImGui::TextUnformatted(track.target.c_str());
    ImGui::SameLine(nameWidth);
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const float width = std::max(50.0f, ImGui::GetContentRegionAvail().x - 8.0f);
    ImGui::InvisibleButton("row", ImVec2(width, rowHeight));
    uiTargets().recordLastItem("track:" + track.target);
    const bool rowHovered = ImGui::IsItemHovered();
    auto xOf = [&](double time) { return origin.x + static_cast<float>(time / std::max(1e-6, a.clock.duration)) * width; };
    auto timeOf = [&](float x) {
      const double raw = std::clamp((x - origin.x) / width, 0.0f, 1.0f) * a.clock.duration;
      return a.clock.timeOfFrame(static_cast<int>(std::lround(raw * a.clock.fps)));  // snapped to frames
    };
    dl->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + rowHeight), IM_COL32(40, 40, 48, 255));
    const float mouseX = ImGui::GetIO().MousePos.x;
    const animation::Key* hoveredKey = nullptr;
    for (const auto& key : track.keys) {
      const float x = xOf(key.time), cy = origin.y + rowHeight * 0.5f, r = rowHeight * 0.35f;
      const bool dragged = drag_.active && drag_.target == track.target && std::abs(drag_.from - key.time) < 5e-4;
      const float shownX = dragged ? xOf(timeOf(mouseX)) : x;
      if (rowHovered && std::abs(mouseX - x) <= r + 2.0f) hoveredKey = &key;
      const ImU32 color = dragged ? IM_COL32(255, 210, 90, 255) : IM_COL32(230, 170, 60, 255);
      dl->AddQuadFilled(ImVec2(shownX, cy - r), ImVec2(shownX + r, cy), ImVec2(shownX, cy + r), ImVec2(shownX - r, cy), color);
    }
    if (hoveredKey) ImGui::SetTooltip("%.3f s: %s\nDrag to move, right-click to delete", hoveredKey->time,
                                      hoveredKey->value.dump().substr(0, 120).c_str());
    if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) {
      if (hoveredKey) drag_ = {track.target, hoveredKey->time, true};
      else scrub(timeOf(mouseX));
    }
    if (hoveredKey && ImGui::IsItemClicked(ImGuiMouseButton_Right)) {
      menuKey_ = {track.target, hoveredKey->time, true};
      openMenu = true;
    }
    if (wasDragging && drag_.target == track.target && !ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
      drag_.active = false;
      const double to = timeOf(mouseX);
      if (std::abs(to - drag_.from) >= 5e-4) try {
          moveKey(track.target, drag_.from, to);
        } catch (const std::exception& e) {
          log_.error(e.what());
        }
    }
    const float px = xOf(time_);
    dl->AddLine(ImVec2(px, origin.y), ImVec2(px, origin.y + rowHeight), IM_COL32(120, 180, 255, 255), 2.0f);
    ImGui::PopID();
  }
  if (!a.tracks.empty()) ImGui::EndChild();
  drawKeyMenu(openMenu);
  if (a.tracks.empty())
    ImGui::TextDisabled("No tracks: select a processor, choose a property and press Key to animate it.");
  ImGui::PopID();
  drawExportDialog();
}

void Timeline::drawKeyMenu(bool open) {
  // A key's menu: delete it, or choose how its segment runs to the next key.
  if (open) ImGui::OpenPopup("##keymenu");
  if (!ImGui::BeginPopup("##keymenu")) return;
  const std::string target = menuKey_.target;
  const double time = menuKey_.from;
  auto act = [&](const std::function<void()>& f) {
    try {
      f();
    } catch (const std::exception& e) {
      log_.error(e.what());
    }
  };
  const animation::Key* key = nullptr;
  if (doc_.animation())
    for (const auto& t : doc_.animation()->tracks)
      if (t.target == target)
        for (const auto& k : t.keys)
          if (std::abs(k.time - time) < 5e-4) key = &k;
  if (!key) {
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  ImGui::TextDisabled("%s at %.3f s", target.c_str(), time);
  const bool del = ImGui::MenuItem("Delete key");
  uiTargets().recordLastItem("menu:Delete key");
  ImGui::Separator();
  const auto interpolation = key->interpolation;
  const auto easing = key->easing;
  std::optional<animation::Interpolation> newInterpolation;
  std::optional<animation::Easing> newEasing;
  for (auto i : {animation::Interpolation::Step, animation::Interpolation::Linear, animation::Interpolation::CatmullRom}) {
    const std::string name(animation::interpolationName(i));
    if (ImGui::MenuItem(name.c_str(), nullptr, i == interpolation)) newInterpolation = i;
    uiTargets().recordLastItem("menu:" + name);
  }
  ImGui::Separator();
  for (auto e : {animation::Easing::None, animation::Easing::In, animation::Easing::Out, animation::Easing::InOut}) {
    const std::string name = "ease " + std::string(animation::easingName(e));
    if (ImGui::MenuItem(name.c_str(), nullptr, e == easing)) newEasing = e;
    uiTargets().recordLastItem("menu:" + name);
  }
  ImGui::EndPopup();
  // After the last use of `key`: each of these replaces the animation.
  if (del) act([&] { deleteKey(target, time); });
  if (newInterpolation || newEasing)
    act([&] { setKeyStyle(target, time, newInterpolation.value_or(interpolation), newEasing.value_or(easing)); });
}

void Timeline::setKeyStyle(const std::string& target, double time, animation::Interpolation interpolation,
                           animation::Easing easing) {
  animation::Animation a = current();
  animation::Track* track = findTrack(a, target);
  if (!track) throw std::runtime_error("no track '" + target + "'");
  auto it = keyAt(*track, time);
  if (it == track->keys.end()) throw std::runtime_error("'" + target + "' has no key at " + std::to_string(time) + " s");
  it->interpolation = interpolation;
  it->easing = easing;
  std::vector<Problem> problems;
  animation::checkAnimation(a, doc_.network(), problems);  // a bool only steps
  if (!problems.empty()) throw std::runtime_error(problems.front().toString());
  doc_.setAnimation(std::move(a));
  log_.info("the key of " + target + " at " + std::to_string(time) + " s runs " +
            std::string(animation::interpolationName(interpolation)) + ", easing " +
            std::string(animation::easingName(easing)));
}

void Timeline::drawExportDialog() {
  if (!showExport_ && !job_) return;
  const ImGuiViewport* vp = ImGui::GetMainViewport();
  ImGui::SetNextWindowPos(ImVec2(vp->WorkPos.x + vp->WorkSize.x * 0.5f, vp->WorkPos.y + vp->WorkSize.y * 0.4f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));  // over the middle, not over the first node
  ImGui::SetNextWindowSize(ImVec2(420, 0), ImGuiCond_Appearing);
  bool open = true;
  if (ImGui::Begin("Export animation", &open, ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings)) {
    if (job_) {
      ImGui::Text("Exporting to %s", job_->options.dir.string().c_str());
      const float fraction = result_.total ? static_cast<float>(result_.written) / result_.total : 0.0f;
      const std::string text = std::to_string(result_.written) + " / " + std::to_string(result_.total) + " frames";
      ImGui::ProgressBar(fraction, ImVec2(-1, 0), text.c_str());
      if (ImGui::Button("Cancel##export")) cancelExport();
      uiTargets().recordLastItem("dialog:Cancel export");
    } else {
      const auto a = current();
      ImGui::Combo("format", &dialogFormat_, kFormats, 4);
      if (dialogFps_ <= 0.0f) dialogFps_ = static_cast<float>(a.clock.fps);
      ImGui::InputFloat("fps", &dialogFps_, 1.0f, 5.0f, "%.1f");
      if (dialogLast_ < 0) dialogLast_ = a.clock.frameCount() - 1;
      ImGui::InputInt("first frame", &dialogFirst_);
      ImGui::InputInt("last frame", &dialogLast_);
      ImGui::InputInt2("size (0: the canvas's)", dialogSize_);
      ImGui::InputText("folder", dialogDir_, sizeof(dialogDir_));
      if (result_.state != ExportResult::State::None && result_.state != ExportResult::State::Running)
        ImGui::TextDisabled("last export: %d of %d frames %s", result_.written, result_.total,
                            result_.state == ExportResult::State::Done ? "done" : result_.message.c_str());
      if (ImGui::Button("Export##start")) {
        AnimationExportOptions o;
        o.dir = dialogDir_;
        o.format = kFormats[std::clamp(dialogFormat_, 0, 3)];
        o.fps = dialogFps_;
        o.frames = std::make_pair(dialogFirst_, dialogLast_);
        if (dialogSize_[0] > 0 && dialogSize_[1] > 0) o.size = glm::ivec2(dialogSize_[0], dialogSize_[1]);
        try {
          startExport(o);
        } catch (const std::exception& e) {
          log_.error(std::string("export: ") + e.what());
        }
      }
      uiTargets().recordLastItem("dialog:Export animation");
    }
  }
  ImGui::End();
  if (!open) {
    if (job_) cancelExport();
    showExport_ = false;
  }
}

}  // namespace voxflow::editor
