#include "sim/frame_recorder.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace hmp::sim {
namespace {

// Absorbs the rounding of time accumulated over many physics steps (0.002 * 15 != 0.03 exactly),
// so that a frame due at exactly a step's time is taken at that step, not the next.
constexpr double kTimeTolerance = 1e-9;

double Seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

}  // namespace

FrameClock::FrameClock(double fps, double start_time) : fps_(fps), start_time_(start_time) {
  if (!(fps > 0.0) || !std::isfinite(fps)) {
    throw std::invalid_argument("FrameClock: fps must be positive and finite");
  }
}

int FrameClock::FramesUpTo(double sim_time) const {
  // Frames 0..floor((t - start) * fps) are due at t.
  const double index = std::floor((sim_time - start_time_ + kTimeTolerance) * fps_);
  return index < 0 ? 0 : static_cast<int>(index) + 1;
}

int FrameClock::Advance(double sim_time) {
  const int due = FramesUpTo(sim_time) - next_frame_;
  if (due <= 0) return 0;
  next_frame_ += due;
  return due;
}

bool FrameClock::Due(double sim_time) const { return FramesUpTo(sim_time) > next_frame_; }

double FrameClock::NextFrameTime() const { return start_time_ + next_frame_ / fps_; }

FrameRecorder::FrameRecorder(const mjModel* model, const RecorderOptions& options)
    : options_(options), clock_(options.fps), renderer_(model, options.render) {
  camera_ = renderer_.MakeCamera(options_.camera);
  if (options_.camera.mode == CameraMode::kFollow) {
    follow_ = std::make_unique<FollowCamera>(model, nullptr, options_.follow);
    if (options_.camera.picture_in_picture) {
      const int overview = mj_name2id(model, mjOBJ_CAMERA, "overview");
      renderer_.SetPictureInPicture(renderer_.MakeCamera(
          overview >= 0 ? CameraSpec::Fixed("overview") : CameraSpec::Free()));
    }
  }
  if (!options_.png_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(options_.png_dir, error);
    if (error) {
      throw ImageIoError("FrameRecorder: cannot create PNG folder '" + options_.png_dir +
                         "': " + error.message());
    }
  }
  if (!options_.video_path.empty()) {
    VideoOptions video;
    video.width = options_.render.width;
    video.height = options_.render.height;
    video.fps = options_.fps;
    video.crf = options_.crf;
    video_ = std::make_unique<VideoWriter>(options_.video_path, video);
  }
}

FrameRecorder::~FrameRecorder() = default;  // VideoWriter's destructor reaps ffmpeg.

int FrameRecorder::Step(const mjData* data) {
  const int due = clock_.Advance(data->time);
  if (due == 0) return 0;

  const auto render_start = std::chrono::steady_clock::now();
  if (follow_) {
    camera_ = follow_->Camera(follow_->Update(data));
    if (options_.camera.text_overlay) {
      char t[64];
      std::snprintf(t, sizeof t, "%.1f s", data->time);
      const std::string status = status_ ? status_() : "";
      renderer_.SetText(status.empty() ? "time" : "time\nmode\nsegment",
                        std::string(t) + (status.empty() ? "" : "\n" + status));
    }
  }
  renderer_.Render(data, camera_, &frame_);
  if (options_.on_frame) options_.on_frame(data, camera_, renderer_);
  stats_.render_seconds += Seconds(render_start);
  ++stats_.frames_rendered;

  const auto output_start = std::chrono::steady_clock::now();
  for (int i = 0; i < due; ++i) {
    if (video_) video_->Write(frame_);
    if (!options_.png_dir.empty()) {
      char name[32];
      std::snprintf(name, sizeof(name), "frame_%05d.png", stats_.frames_recorded);
      WritePng(frame_, (std::filesystem::path(options_.png_dir) / name).string());
    }
    ++stats_.frames_recorded;
  }
  stats_.output_seconds += Seconds(output_start);
  return due;
}

void FrameRecorder::SetPath(std::shared_ptr<const planner::HybridPath> path) {
  if (options_.camera.mode == CameraMode::kFollow) {
    follow_ = std::make_unique<FollowCamera>(renderer_.model(), std::move(path), options_.follow);
  }
}

void FrameRecorder::Close() {
  if (!video_) return;
  const auto start = std::chrono::steady_clock::now();  // ffmpeg flushes its last frames here.
  video_->Close();
  stats_.output_seconds += Seconds(start);
}

}  // namespace hmp::sim
