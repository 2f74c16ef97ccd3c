#pragma once
// The animation timeline, under the network in the bottom region: one row
// per track of the document's animation, its keys as diamonds. Keys are
// added from a property's current value, dragged in time (snapped to
// frames) and deleted; every such edit replaces the document's animation
// (Document::setAnimation), so it is undone and saved like any change.
//
// Scrubbing and Play show the animation through the model's own
// animation::applyAnimationFrame, the function `voxflow animate` calls, so
// the editor shows the picture the command renders for that frame.
//
// Export renders frames in the editor's own loop, one animation frame per
// editor frame (step(), before the frame's evaluation), so the window stays
// live, the progress bar moves and Cancel stops the export before the next
// frame starts. Frames are `DIR/<canvas>-00000.png` as `voxflow animate`
// names them, each written atomically (writePng); a video goes through
// ffmpeg in a pipe and is renamed into place when ffmpeg has finished.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include <glm/glm.hpp>

#include "voxflow/animation/animation.h"

namespace voxflow {
class Network;
class Processor;
}  // namespace voxflow
namespace voxflow::cli {
class FfmpegPipe;
}

namespace voxflow::editor {

class Document;
class EditorApp;
class Log;

struct AnimationExportOptions {
  std::filesystem::path dir;
  std::string format = "png";             // png, mp4, webm, gif
  std::optional<double> fps;              // the animation's when absent
  std::optional<std::pair<int, int>> frames;  // first..last (inclusive); all when absent
  std::optional<glm::ivec2> size;         // every canvas's size; their own when absent
};

class Timeline {
 public:
  Timeline(Document& document, Log& log);
  ~Timeline();
  Timeline(const Timeline&) = delete;
  Timeline& operator=(const Timeline&) = delete;

  // Key edits (all through Document::setAnimation). Throw std::runtime_error
  // with what is wrong: an unknown property, a derived one, a time outside
  // 0..duration (a time after the end lengthens the animation), no key there.
  void addKey(const std::string& target, double time);  // the property's current value
  // At the frame the timeline shows (the property panel's "Key" entry); logs a refusal.
  void keyNow(const std::string& target);
  void moveKey(const std::string& target, double from, double to);
  void deleteKey(const std::string& target, double time);
  std::size_t keyCount(const std::string& target) const;
  // How the segment from the key at `time` runs (a key's menu).
  void setKeyStyle(const std::string& target, double time, animation::Interpolation interpolation,
                   animation::Easing easing);
  // The clock: `duration` seconds at `fps` frames per second (both > 0).
  void setClock(double duration, double fps);

  // Shows the animation at `time` seconds (its nearest frame), as voxflow animate does.
  void scrub(double time);
  double time() const { return time_; }
  void setPlaying(bool playing) { playing_ = playing; }
  bool isPlaying() const { return playing_; }

  // Starts an export (throws std::runtime_error for bad options: no
  // animation, an unknown format, frames outside the animation). The
  // frames are rendered by step().
  void startExport(const AnimationExportOptions& options);
  // Stops the export at once: the frames written stay, a video is closed
  // with them, nothing half-written is left.
  void cancelExport();
  bool exporting() const { return job_ != nullptr; }
  struct ExportResult {
    enum class State { None, Running, Done, Cancelled, Failed } state = State::None;
    int written = 0, total = 0;  // frames
    std::string message;
  };
  const ExportResult& lastExport() const { return result_; }

  // Once per editor frame, before the evaluation: renders the next export
  // frame, or advances playback by `dt` when the last picture is finished.
  void step(EditorApp& app, double dt, bool pictureFinished);
  // Draws the rows (into the current window); `selected` offers its
  // properties to key.
  void draw(Processor* selected);

 private:
  struct Job;
  animation::Animation current() const;  // the document's, or a new one
  int frameOf(double time) const;
  void applyFrame(int frame);
  void finishExport(ExportResult::State state, std::string message);
  void drawExportDialog();
  void drawKeyMenu(bool open);

  Document& doc_;
  Log& log_;
  double time_ = 0.0;
  bool playing_ = false;
  std::string keyProperty_;  // chosen in the "key" combo
  struct Drag {
    std::string target;
    double from = 0.0;
    bool active = false;
  } drag_, menuKey_;  // the key being dragged, the key whose menu is open
  std::unique_ptr<Job> job_;
  ExportResult result_;
  bool showExport_ = false;
  AnimationExportOptions dialog_;
  char dialogDir_[512] = "frames";
  int dialogFormat_ = 0, dialogFirst_ = 0, dialogLast_ = -1;
  float dialogFps_ = 0.0f;
  int dialogSize_[2] = {0, 0};
};

}  // namespace voxflow::editor
