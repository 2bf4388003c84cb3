#pragma once

#include <mujoco/mujoco.h>

#include <functional>
#include <memory>
#include <string>

#include "planner/path/hybrid_path.h"
#include "sim/follow_camera.h"
#include "sim/image_io.h"
#include "sim/renderer.h"
#include "sim/video_writer.h"

namespace hmp::sim {

// Decides, from simulated time, when a frame is due at a fixed frame rate: frame k belongs to
// time start + k / fps. A 500 Hz physics loop asking every step thus records 30 frames per
// simulated second at fps 30, independent of how fast the simulation runs on the wall clock.
// Pure arithmetic, no GL: cheap to keep around in runs that record nothing.
class FrameClock {
 public:
  explicit FrameClock(double fps, double start_time = 0.0);

  // Number of frames whose time has come at `sim_time` and that were not yet taken (usually 0 or
  // 1; more when a step is longer than a frame period), and marks them taken.
  int Advance(double sim_time);
  // Whether Advance(sim_time) would return > 0.
  bool Due(double sim_time) const;
  double NextFrameTime() const;
  int frames_taken() const { return next_frame_; }
  double fps() const { return fps_; }

 private:
  int FramesUpTo(double sim_time) const;

  double fps_;
  double start_time_;
  int next_frame_ = 0;
};

struct RecorderOptions {
  std::string video_path;  // MP4 output; empty: no video.
  std::string png_dir;     // If set, every rendered frame also goes to png_dir/frame_NNNNN.png.
  double fps = 30.0;       // Frames per simulated second.
  int crf = 23;            // x264 quality, see VideoOptions.
  RenderOptions render;
  CameraSpec camera;
  FollowCameraOptions follow;  // CameraMode::kFollow
  // Called after each rendered frame with the state, the frame's camera and the renderer (e.g.
  // a test counting the robot's pixels with Renderer::CountGeomPixels). Empty: none.
  std::function<void(const mjData*, const mjvCamera&, Renderer&)> on_frame;
};

struct RecorderStats {
  int frames_rendered = 0;    // Calls into the renderer.
  int frames_recorded = 0;    // Frames in the video / PNGs (repeats included).
  double render_seconds = 0;  // Wall time in Renderer::Render.
  double output_seconds = 0;  // Wall time handing frames to ffmpeg and writing PNGs.

  // Rendered frames per wall second spent rendering (the `render_fps` metric); 0 if none.
  double render_fps() const { return render_seconds > 0 ? frames_rendered / render_seconds : 0; }
};

// Renders and stores the frames of a running simulation: a FrameClock, a Renderer and an optional
// VideoWriter together. Constructing one creates the GL context and starts ffmpeg, so a run that
// wants no frames should not construct it (hold a null std::unique_ptr<FrameRecorder>).
class FrameRecorder {
 public:
  // `model` must outlive the recorder. Throws RenderError / VideoError with the cause.
  FrameRecorder(const mjModel* model, const RecorderOptions& options);
  ~FrameRecorder();

  // Call after each physics step (or once per control tick) with the current state; renders and
  // records when a frame is due at data->time. Returns the number of frames recorded (0 mostly).
  int Step(const mjData* data);

  // The path being executed: the follow camera looks along it. Call before the first Step.
  void SetPath(std::shared_ptr<const planner::HybridPath> path);
  // The overlay's status text (mode, segment), asked for each rendered frame; the overlay shows
  // "t = <sim time> s" and this. Used by the follow camera when its text overlay is on.
  void SetStatus(std::function<std::string()> status) { status_ = std::move(status); }

  // Finishes the video. Throws VideoError if ffmpeg failed. Idempotent.
  void Close();

  const RecorderStats& stats() const { return stats_; }
  const Image& last_frame() const { return frame_; }  // Empty until the first frame.
  Renderer& renderer() { return renderer_; }
  const FrameClock& clock() const { return clock_; }

 private:
  RecorderOptions options_;
  FrameClock clock_;
  Renderer renderer_;
  mjvCamera camera_;
  std::unique_ptr<FollowCamera> follow_;
  std::function<std::string()> status_;
  std::unique_ptr<VideoWriter> video_;
  Image frame_;
  RecorderStats stats_;
};

}  // namespace hmp::sim
