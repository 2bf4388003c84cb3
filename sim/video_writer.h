#pragma once

#include <sys/types.h>

#include <stdexcept>
#include <string>

#include "sim/image_io.h"

namespace hmp::sim {

// Thrown when ffmpeg is missing, refuses the options, dies mid-stream or exits non-zero; the
// message names the output path and carries ffmpeg's own error lines.
class VideoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct VideoOptions {
  int width = 640;    // Pixels; must be even (yuv420p halves chroma in both directions).
  int height = 480;   // Pixels; must be even.
  double fps = 30.0;  // Frames per second of the output video.
  int crf = 23;       // x264 constant rate factor 0..51: lower = better, larger.
  std::string preset = "veryfast";  // x264 preset: encoding speed versus size.
  std::string ffmpeg = "ffmpeg";    // Executable, looked up on PATH.
};

// Encodes RGB8 frames to an MP4 file (H.264, yuv420p, plays everywhere) through an ffmpeg
// subprocess fed over a pipe:
//   ffmpeg -y -f rawvideo -pixel_format rgb24 -video_size WxH -framerate F -i -
//          -c:v libx264 -preset P -crf Q -pix_fmt yuv420p -movflags +faststart OUT
// (plus -loglevel error; ffmpeg's messages go to a temporary file quoted in errors). Frames must
// be top-down rows, as Renderer returns them.
// Frame sizes must be even and equal to the options' size: odd sizes are refused at construction
// rather than padded, so that the video shows exactly the rendered pixels.
//
// Close() must be called to learn whether the file is good; the destructor closes too but cannot
// report errors. Not copyable.
class VideoWriter {
 public:
  // Starts ffmpeg. Throws VideoError if the options are invalid or ffmpeg cannot be started
  // (e.g. not installed: "install ffmpeg").
  VideoWriter(const std::string& path, const VideoOptions& options);
  ~VideoWriter();

  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;

  // Sends one frame. Throws VideoError if its size differs from the options or ffmpeg has died.
  void Write(const Image& frame);

  // Ends the stream, waits for ffmpeg and checks its exit status. Throws VideoError on failure
  // (including zero frames written). Idempotent.
  void Close();

  int frames_written() const { return frames_written_; }
  const std::string& path() const { return path_; }
  bool is_open() const { return pid_ > 0; }

 private:
  // Closes the pipe and reaps ffmpeg; returns an error message or "" on success.
  std::string Finish();
  std::string FfmpegLog() const;

  std::string path_;
  VideoOptions options_;
  pid_t pid_ = -1;
  int pipe_fd_ = -1;
  std::string log_path_;  // ffmpeg's stderr, quoted in error messages.
  int frames_written_ = 0;
};

}  // namespace hmp::sim
