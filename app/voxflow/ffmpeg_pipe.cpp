#include "ffmpeg_pipe.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

extern char** environ;

namespace voxflow::cli {

std::optional<VideoFormat> parseVideoFormat(const std::string& name) {
  if (name == "mp4") return VideoFormat::Mp4;
  if (name == "webm") return VideoFormat::Webm;
  if (name == "gif") return VideoFormat::Gif;
  return std::nullopt;
}

const char* videoExtension(VideoFormat format) {
  switch (format) {
    case VideoFormat::Mp4: return "mp4";
    case VideoFormat::Webm: return "webm";
    case VideoFormat::Gif: return "gif";
  }
  return "mp4";
}

std::optional<std::filesystem::path> findFfmpeg() {
  if (const char* own = std::getenv("VOXFLOW_FFMPEG"); own && *own) {
    if (::access(own, X_OK) == 0) return std::filesystem::path(own);
    return std::nullopt;
  }
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    const auto candidate = std::filesystem::path(dir.empty() ? "." : dir) / "ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return std::nullopt;
}

int paddedToEven(int side) { return side + (side % 2); }

FfmpegPipe::FfmpegPipe(const std::filesystem::path& ffmpeg, VideoFormat format, int width, int height, double fps,
                       const std::filesystem::path& target)
    : target_(target), partial_(target.string() + ".partial"), frameBytes_(static_cast<std::size_t>(width) * height * 3) {
  std::ostringstream rate;
  rate.precision(10);
  rate << fps;
  const std::string pad = "pad=" + std::to_string(paddedToEven(width)) + ":" + std::to_string(paddedToEven(height));
  std::vector<std::string> args{ffmpeg.string(), "-nostdin", "-hide_banner", "-loglevel", "error", "-y",
                                "-f", "rawvideo", "-pix_fmt", "rgb24",
                                "-s", std::to_string(width) + "x" + std::to_string(height), "-r", rate.str(),
                                "-i", "pipe:0"};
  switch (format) {
    case VideoFormat::Mp4:
      // crf 12: near-lossless for rendered pictures (PSNR well above 40 dB), still a fraction of the PNGs.
      args.insert(args.end(), {"-vf", pad, "-c:v", "libx264", "-preset", "medium", "-crf", "12", "-pix_fmt", "yuv420p",
                               "-movflags", "+faststart", "-f", "mp4"});
      break;
    case VideoFormat::Webm:
      args.insert(args.end(), {"-vf", pad, "-c:v", "libvpx-vp9", "-crf", "20", "-b:v", "0", "-pix_fmt", "yuv420p",
                               "-row-mt", "1", "-f", "webm"});
      break;
    case VideoFormat::Gif:
      args.insert(args.end(), {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse",
                               "-f", "gif"});
      break;
  }
  args.push_back(partial_.string());

  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error(std::string("cannot make a pipe for ffmpeg: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group (see ffmpeg_pipe.h), and the default signal
  // actions, whatever voxflow ignores while it runs.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int rc = posix_spawn(&pid_, ffmpeg.c_str(), &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    pid_ = -1;
    throw std::runtime_error("cannot start " + ffmpeg.string() + ": " + std::strerror(rc));
  }
  input_ = fds[1];
}

FfmpegPipe::~FfmpegPipe() {
  if (input_ >= 0) ::close(input_);
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    ::waitpid(pid_, &status, 0);
  }
  std::error_code ec;
  std::filesystem::remove(partial_, ec);
}

void FfmpegPipe::write(const std::vector<unsigned char>& rgb) {
  if (rgb.size() != frameBytes_) throw std::logic_error("FfmpegPipe::write: a frame of the wrong size");
  std::size_t done = 0;
  while (done < rgb.size()) {
    const ssize_t n = ::write(input_, rgb.data() + done, rgb.size() - done);
    if (n < 0 && errno == EINTR) continue;  // a stop signal: finish the frame anyway
    if (n <= 0) throw std::runtime_error("ffmpeg stopped taking frames (" + std::string(std::strerror(errno)) +
                                         "); its messages are above");
    done += static_cast<std::size_t>(n);
  }
}

void FfmpegPipe::finish() {
  ::close(input_);
  input_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("ffmpeg failed (" +
                             (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status))
                                                : "signal " + std::to_string(WTERMSIG(status))) +
                             ") writing " + target_.string());
  std::error_code ec;
  std::filesystem::rename(partial_, target_, ec);
  if (ec) throw std::runtime_error("cannot rename " + partial_.string() + " to " + target_.string() + ": " + ec.message());
}

void FfmpegPipe::writeRgba(const std::vector<unsigned char>& rgba) {
  std::vector<unsigned char> rgb(rgba.size() / 4 * 3);
  for (std::size_t i = 0, n = rgba.size() / 4; i < n; ++i)
    for (int c = 0; c < 3; ++c) rgb[3 * i + c] = rgba[4 * i + c];
  write(rgb);
}

std::string frameFileName(const std::string& canvas, int frame) {
  std::ostringstream s;
  s << canvas << "-" << std::setw(5) << std::setfill('0') << frame << ".png";
  return s.str();
}

}  // namespace voxflow::cli
