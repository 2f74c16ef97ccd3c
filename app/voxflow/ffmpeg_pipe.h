#pragma once
// A video encoder: the `ffmpeg` program in a pipe, fed raw RGB frames on its
// standard input (no temporary images). It writes `<target>.partial` and
// renames it to the target when ffmpeg has finished cleanly, so a video is
// either complete (up to the last frame fed) or absent. MP4 is H.264 yuv420p
// with the index up front (+faststart, plays while downloading); WebM is
// VP9; GIF uses a palette made from the frames (palettegen/paletteuse).
// yuv420p needs even sides, so odd sizes are padded by one pixel.
// ffmpeg runs in its own process group: a Ctrl-C at the terminal reaches
// voxflow, which finishes the frame and closes the video, not ffmpeg.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <sys/types.h>

namespace voxflow::cli {

enum class VideoFormat { Mp4, Webm, Gif };
std::optional<VideoFormat> parseVideoFormat(const std::string& name);
const char* videoExtension(VideoFormat format);

// The ffmpeg program on PATH (or $VOXFLOW_FFMPEG), nullopt when there is none.
std::optional<std::filesystem::path> findFfmpeg();

// The size a video of a `width` x `height` picture has (even sides).
int paddedToEven(int side);

// "<canvas>-00042.png": the file of a frame, written by `voxflow animate`
// and the editor's export alike, so the two can be compared and resumed.
std::string frameFileName(const std::string& canvas, int frame);

class FfmpegPipe {
 public:
  // Starts ffmpeg. Throws std::runtime_error saying what failed.
  FfmpegPipe(const std::filesystem::path& ffmpeg, VideoFormat format, int width, int height, double fps,
             const std::filesystem::path& target);
  ~FfmpegPipe();  // without finish(): stops ffmpeg and removes the partial file
  FfmpegPipe(const FfmpegPipe&) = delete;
  FfmpegPipe& operator=(const FfmpegPipe&) = delete;

  // One frame, width * height * 3 bytes, rows top to bottom. Throws on a write error.
  void write(const std::vector<unsigned char>& rgb);
  // The same from an RGBA8 picture (Image::rgba8()); the alpha is dropped.
  void writeRgba(const std::vector<unsigned char>& rgba);
  // Closes the input, waits for ffmpeg and renames the video into place.
  // Throws std::runtime_error with ffmpeg's exit status.
  void finish();

 private:
  std::filesystem::path target_, partial_;
  std::size_t frameBytes_ = 0;
  int input_ = -1;
  pid_t pid_ = -1;
};

}  // namespace voxflow::cli
