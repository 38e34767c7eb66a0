#pragma once
// H.264 MP4 through the ffmpeg command line: raw RGB24 frames are piped to
//   ffmpeg -y -loglevel error -f rawvideo -pixel_format rgb24 -video_size WxH -framerate F -i -
//          -c:v libx264 -preset veryfast -crf 23 -pix_fmt yuv420p -movflags +faststart out.mp4
// No libav* linkage: a missing or failing ffmpeg disables the video only. Frames arrive top row
// first (already flipped by the drawer), so no vflip.

#include <filesystem>
#include <string>

#include "render/image.h"

namespace auvsim {

class VideoEncoder {
 public:
  VideoEncoder() = default;
  ~VideoEncoder();  // abandons an unfinished encode (kills ffmpeg)
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Starts `ffmpeg_command` (searched in PATH). Width and height must be even. Returns false
  // and sets error() when it cannot start.
  bool Open(const std::filesystem::path& output, int width, int height, double fps,
            const std::string& ffmpeg_command = "ffmpeg");
  // Returns false (and sets error()) once ffmpeg stopped accepting frames.
  bool Write(const Image& frame);
  // Closes the pipe and waits; false when ffmpeg failed (error() has its exit status and stderr).
  bool Finish();

  bool is_open() const { return pid_ > 0; }
  const std::string& error() const { return error_; }
  const std::string& command_line() const { return command_line_; }

 private:
  void Fail(const std::string& message);

  int pid_ = -1;
  int pipe_fd_ = -1;
  int width_ = 0, height_ = 0;
  std::filesystem::path stderr_file_;
  std::string error_;
  std::string command_line_;
};

}  // namespace auvsim
