#include "render/video_encoder.h"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <sstream>
#include <vector>

#include "engine/record/file_text.h"

extern char** environ;

namespace auvsim {
namespace {

std::string FormatFps(double fps) {
  std::ostringstream s;
  s << fps;
  return s.str();
}

// The file without its trailing line breaks ("" when it cannot be read).
std::string ReadTrimmed(const std::filesystem::path& file) {
  std::string s = ReadFileText(file).value_or("");
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s;
}

// Writing to a pipe whose reader died raises SIGPIPE, which would kill the whole program. Block
// it on this thread while writing and swallow a pending one, so the write just fails with EPIPE.
class ScopedSigpipeBlock {
 public:
  ScopedSigpipeBlock() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_set_);
  }
  ~ScopedSigpipeBlock() {
    const timespec zero{0, 0};
    while (sigtimedwait(&pipe_set_, nullptr, &zero) > 0) {
    }
    pthread_sigmask(SIG_SETMASK, &old_set_, nullptr);
  }

 private:
  sigset_t pipe_set_, old_set_;
};

}  // namespace

VideoEncoder::~VideoEncoder() {
  if (pipe_fd_ >= 0) close(pipe_fd_);
  if (pid_ > 0) {
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
}

void VideoEncoder::Fail(const std::string& message) {
  if (error_.empty()) error_ = message;
}

bool VideoEncoder::Open(const std::filesystem::path& output, int width, int height, double fps,
                        const std::string& ffmpeg_command) {
  error_.clear();
  if (width <= 0 || height <= 0 || width % 2 || height % 2) {
    Fail("video: frame size " + std::to_string(width) + "x" + std::to_string(height) +
         " must be even for yuv420p");
    return false;
  }
  width_ = width;
  height_ = height;
  const std::vector<std::string> args = {ffmpeg_command,
                                         "-y",
                                         "-nostdin",
                                         "-loglevel",
                                         "error",
                                         "-f",
                                         "rawvideo",
                                         "-pixel_format",
                                         "rgb24",
                                         "-video_size",
                                         std::to_string(width) + "x" + std::to_string(height),
                                         "-framerate",
                                         FormatFps(fps),
                                         "-i",
                                         "-",
                                         "-an",
                                         "-c:v",
                                         "libx264",
                                         "-preset",
                                         "veryfast",
                                         "-crf",
                                         "23",
                                         "-pix_fmt",
                                         "yuv420p",
                                         "-movflags",
                                         "+faststart",
                                         output.string()};
  command_line_.clear();
  for (const std::string& a : args) command_line_ += (command_line_.empty() ? "" : " ") + a;
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);

  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    Fail(std::string("video: pipe failed: ") + std::strerror(errno));
    return false;
  }
  stderr_file_ = output;
  stderr_file_ += ".ffmpeg.log";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, stderr_file_.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int status =
      posix_spawnp(&pid, ffmpeg_command.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[0]);
  if (status != 0) {
    close(fds[1]);
    std::error_code ignored;
    std::filesystem::remove(stderr_file_, ignored);
    Fail("video: cannot start '" + ffmpeg_command + "': " + std::strerror(status));
    return false;
  }
  pid_ = pid;
  pipe_fd_ = fds[1];
  return true;
}

bool VideoEncoder::Write(const Image& frame) {
  if (pipe_fd_ < 0) return false;
  if (frame.width != width_ || frame.height != height_) {
    Fail("video: frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
         ", expected " + std::to_string(width_) + "x" + std::to_string(height_));
    return false;
  }
  ScopedSigpipeBlock block;
  const auto* data = frame.rgb.data();
  size_t left = frame.rgb.size();
  while (left > 0) {
    const ssize_t n = write(pipe_fd_, data, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      Fail(std::string("video: ffmpeg stopped reading frames: ") + std::strerror(errno));
      close(pipe_fd_);
      pipe_fd_ = -1;
      return false;
    }
    data += n;
    left -= static_cast<size_t>(n);
  }
  return true;
}

bool VideoEncoder::Finish() {
  if (pid_ <= 0) return false;
  if (pipe_fd_ >= 0) {
    close(pipe_fd_);
    pipe_fd_ = -1;
  }
  int status = 0;
  while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
  }
  pid_ = -1;
  const std::string log = ReadTrimmed(stderr_file_);
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && error_.empty();
  if (!ok) {
    const std::string how = WIFEXITED(status)
                                ? "exited with status " + std::to_string(WEXITSTATUS(status))
                                : "was killed by signal " + std::to_string(WTERMSIG(status));
    error_ = "video: ffmpeg " + how + (error_.empty() ? "" : " (" + error_ + ")") +
             (log.empty() ? "" : ": " + log) + " [command: " + command_line_ + "]";
    return false;
  }
  std::error_code ignored;
  std::filesystem::remove(stderr_file_, ignored);
  return true;
}

}  // namespace auvsim
