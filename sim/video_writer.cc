#include "sim/video_writer.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

namespace hmp::sim {
namespace {

std::string FormatFps(double fps) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", fps);
  return buffer;
}

// Writes all of `data` to `fd`. SIGPIPE is blocked meanwhile so that a dead ffmpeg makes write()
// fail with EPIPE instead of killing this process; a SIGPIPE raised here is consumed.
int WriteAll(int fd, const unsigned char* data, size_t size) {
  sigset_t pipe_set, old_set;
  sigemptyset(&pipe_set);
  sigaddset(&pipe_set, SIGPIPE);
  pthread_sigmask(SIG_BLOCK, &pipe_set, &old_set);
  int error = 0;
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      error = errno;
      break;
    }
    data += n;
    size -= static_cast<size_t>(n);
  }
  if (error == EPIPE) {
    const timespec no_wait{0, 0};
    sigtimedwait(&pipe_set, nullptr, &no_wait);
  }
  pthread_sigmask(SIG_SETMASK, &old_set, nullptr);
  return error;
}

}  // namespace

VideoWriter::VideoWriter(const std::string& path, const VideoOptions& options)
    : path_(path), options_(options) {
  const std::string where = "VideoWriter(" + path_ + "): ";
  if (options_.width <= 0 || options_.height <= 0 || options_.width % 2 != 0 ||
      options_.height % 2 != 0) {
    throw VideoError(where + "frame size " + std::to_string(options_.width) + "x" +
                     std::to_string(options_.height) +
                     " must be positive and even for H.264 yuv420p; choose an even width and "
                     "height");
  }
  if (!(options_.fps > 0.0) || !std::isfinite(options_.fps)) {
    throw VideoError(where + "fps must be positive, got " + FormatFps(options_.fps));
  }
  if (options_.crf < 0 || options_.crf > 51) {
    throw VideoError(where + "crf must be in 0..51, got " + std::to_string(options_.crf));
  }

  // ffmpeg's stderr goes to a temporary file: it stays small with -loglevel error, never blocks
  // ffmpeg, and is quoted when something fails.
  char log_template[] = "/tmp/hmp_ffmpeg_XXXXXX";
  const int log_fd = mkstemp(log_template);
  if (log_fd < 0) throw VideoError(where + "cannot create a log file: " + std::strerror(errno));
  log_path_ = log_template;

  int data_pipe[2];
  int exec_pipe[2];  // Close-on-exec: reports a failed exec from the child, stays silent if ok.
  if (pipe2(data_pipe, O_CLOEXEC) != 0 || pipe2(exec_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    ::close(log_fd);
    std::remove(log_path_.c_str());
    throw VideoError(where + "pipe failed: " + std::strerror(error));
  }

  const std::string size = std::to_string(options_.width) + "x" + std::to_string(options_.height);
  const std::string fps = FormatFps(options_.fps);
  const std::string crf = std::to_string(options_.crf);
  // clang-format off
  std::vector<std::string> args = {
      options_.ffmpeg, "-hide_banner", "-nostats", "-loglevel", "error", "-y",
      "-f", "rawvideo", "-pixel_format", "rgb24", "-video_size", size, "-framerate", fps, "-i", "-",
      "-c:v", "libx264", "-preset", options_.preset, "-crf", crf, "-pix_fmt", "yuv420p",
      "-movflags", "+faststart",  // Index first: the video plays while still downloading.
      path_};
  // clang-format on
  std::vector<char*> argv;
  for (std::string& arg : args) argv.push_back(arg.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) {
    const int error = errno;
    for (int fd : {data_pipe[0], data_pipe[1], exec_pipe[0], exec_pipe[1], log_fd}) ::close(fd);
    std::remove(log_path_.c_str());
    throw VideoError(where + "fork failed: " + std::strerror(error));
  }
  if (pid == 0) {
    // Child: only async-signal-safe calls until exec.
    dup2(data_pipe[0], STDIN_FILENO);
    dup2(log_fd, STDOUT_FILENO);
    dup2(log_fd, STDERR_FILENO);
    execvp(argv[0], argv.data());
    const int error = errno;
    ssize_t ignored = ::write(exec_pipe[1], &error, sizeof(error));
    (void)ignored;
    _exit(127);
  }
  ::close(data_pipe[0]);
  ::close(exec_pipe[1]);
  // A pipe that holds a whole 640x480 frame lets rendering of the next frame overlap encoding
  // (one core each). Best effort: the default 64 KiB works, just with less overlap.
  fcntl(data_pipe[1], F_SETPIPE_SZ, 1 << 20);
  ::close(log_fd);
  pid_ = pid;
  pipe_fd_ = data_pipe[1];

  int exec_error = 0;
  ssize_t n;
  do {
    n = ::read(exec_pipe[0], &exec_error, sizeof(exec_error));
  } while (n < 0 && errno == EINTR);
  ::close(exec_pipe[0]);
  if (n == static_cast<ssize_t>(sizeof(exec_error))) {
    Finish();
    std::remove(log_path_.c_str());
    throw VideoError(
        where + "cannot run '" + options_.ffmpeg + "': " + std::strerror(exec_error) +
        (exec_error == ENOENT ? " (install ffmpeg, e.g. apt-get install ffmpeg)" : ""));
  }
}

VideoWriter::~VideoWriter() {
  if (pid_ > 0) Finish();
  if (!log_path_.empty()) std::remove(log_path_.c_str());
}

void VideoWriter::Write(const Image& frame) {
  const std::string where = "VideoWriter(" + path_ + "): ";
  if (pid_ <= 0) throw VideoError(where + "Write after Close");
  if (frame.width != options_.width || frame.height != options_.height ||
      frame.rgb.size() != frame.stride() * frame.height) {
    throw VideoError(where + "frame " + std::to_string(frame.width) + "x" +
                     std::to_string(frame.height) + " does not match the video size " +
                     std::to_string(options_.width) + "x" + std::to_string(options_.height));
  }
  const int error = WriteAll(pipe_fd_, frame.rgb.data(), frame.rgb.size());
  if (error != 0) {
    const std::string reason = Finish();
    throw VideoError(where + "ffmpeg stopped accepting frames after " +
                     std::to_string(frames_written_) + " (" + std::strerror(error) + ")" +
                     (reason.empty() ? "" : ": " + reason));
  }
  ++frames_written_;
}

void VideoWriter::Close() {
  if (pid_ <= 0) return;
  const std::string reason = Finish();
  if (!reason.empty()) throw VideoError("VideoWriter(" + path_ + "): " + reason);
  if (frames_written_ == 0) {
    throw VideoError("VideoWriter(" + path_ + "): no frames were written; no valid video");
  }
}

std::string VideoWriter::Finish() {
  if (pipe_fd_ >= 0) {
    ::close(pipe_fd_);  // EOF tells ffmpeg to flush and write the MP4 index.
    pipe_fd_ = -1;
  }
  if (pid_ <= 0) return "";
  int status = 0;
  pid_t waited;
  do {
    waited = waitpid(pid_, &status, 0);
  } while (waited < 0 && errno == EINTR);
  pid_ = -1;
  if (waited < 0) return std::string("waitpid failed: ") + std::strerror(errno);
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return "";
  std::string what = WIFEXITED(status)
                         ? "ffmpeg exited with status " + std::to_string(WEXITSTATUS(status))
                         : "ffmpeg killed by signal " + std::to_string(WTERMSIG(status));
  const std::string log = FfmpegLog();
  return log.empty() ? what : what + ": " + log;
}

std::string VideoWriter::FfmpegLog() const {
  std::ifstream in(log_path_);
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string log = buffer.str();
  while (!log.empty() && (log.back() == '\n' || log.back() == '\r')) log.pop_back();
  constexpr size_t kMaxLog = 2000;  // Keep messages readable; the tail holds the cause.
  if (log.size() > kMaxLog) log = "..." + log.substr(log.size() - kMaxLog);
  return log;
}

}  // namespace hmp::sim
