#pragma once
// Options and output shared by CLI commands: video recording flags, the camera check, metrics.

#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "planner/path/number_check.h"
#include "sim/disturbance.h"
#include "sim/frame_recorder.h"
#include "sim/state_estimator.h"
#include "sim/mujoco_model.h"

namespace hmp::cli {

// The check of every floating-point option (planner/path/number_check.h, the one checker of
// numbers where they enter): a NaN, an infinity (CLI::Range lets a NaN through: every comparison
// with it is false) or a value outside [lo, hi] is refused before anything runs; CLI11 prefixes
// the option's name, main() exits 2.
inline CLI::Validator FiniteRange(double lo, double hi, const std::string& unit = "") {
  return CLI::Validator(
      [lo, hi, unit](std::string& text) -> std::string {
        try {
          ParseChecked(text, lo, hi, "value", unit);
        } catch (const NumberRangeError& e) {
          return e.what();
        }
        return {};
      },
      "FINITE in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

struct VideoArgs {
  std::string video, camera = "track";
  double fps = 30.0;
  int width = 640, height = 480, crf = 23;
};

inline void AddVideoOptions(CLI::App* cmd, VideoArgs* v) {
  cmd->add_option("--video", v->video, "MP4 to record (H.264, yuv420p)");
  cmd->add_option("--fps", v->fps, "video frames per simulated second")
      ->capture_default_str()
      ->check(FiniteRange(1.0, 240.0, "frames/s"));
  cmd->add_option("--width", v->width, "video width (even)")
      ->capture_default_str()
      ->check(CLI::Range(16, 4096));
  cmd->add_option("--height", v->height, "video height (even)")
      ->capture_default_str()
      ->check(CLI::Range(16, 4096));
  cmd->add_option("--crf", v->crf, "x264 quality, lower is better")
      ->capture_default_str()
      ->check(CLI::Range(0, 51));
  cmd->add_option("--camera", v->camera, "'track', 'track:BODY', 'free' or a world camera name")
      ->capture_default_str();
}

// A fixed camera or a tracked body must exist before any simulation or rendering starts.
inline void RequireCamera(const mjModel* m, const sim::CameraSpec& camera, const std::string& world) {
  if (camera.mode == sim::CameraMode::kFixed &&
      mj_name2id(m, mjOBJ_CAMERA, camera.target.c_str()) < 0) {
    throw sim::InputError("world " + world + " has no camera named '" + camera.target +
                          "' (use --camera track, track:BODY, free or a camera of the world)");
  }
  if (camera.mode == sim::CameraMode::kTracking &&
      mj_name2id(m, mjOBJ_BODY, camera.target.c_str()) < 0) {
    throw sim::InputError("world " + world + " has no body named '" + camera.target + "' to track");
  }
}

// Recording options for `world`, or none when no --video was asked for. Checks the camera and
// the frame size (H.264 yuv420p needs even sizes) up front: bad input fails before any work.
inline std::optional<sim::RecorderOptions> RecorderFromArgs(const VideoArgs& v,
                                                            const std::string& world) {
  if (v.video.empty()) return std::nullopt;
  if (v.width % 2 != 0 || v.height % 2 != 0) {
    throw sim::InputError("video size must be even for H.264 yuv420p: --width " +
                          std::to_string(v.width) + " --height " + std::to_string(v.height));
  }
  sim::RecorderOptions rec;
  rec.video_path = v.video;
  rec.fps = v.fps;
  rec.crf = v.crf;
  rec.render.width = v.width;
  rec.render.height = v.height;
  rec.camera = sim::CameraSpec::Parse(v.camera);
  RequireCamera(sim::LoadModel(world).get(), rec.camera, world);
  return rec;
}

// Disturbance and state-estimation options of `hmp execute` and `hmp bench-controllers`.
struct RunConditionArgs {
  std::string perturb = "pose,friction,gain";
  std::string estimator = "truth";
  double sensor_noise = 1.0;
};

inline void AddRunConditionOptions(CLI::App* cmd, RunConditionArgs* r) {
  cmd->add_option("--perturb", r->perturb,
                  "seeded perturbation classes, comma-separated (none, pose, friction, gain, mass, "
                  "latency1, latency2, push50, push100, push150; sim/disturbance.h)")
      ->capture_default_str();
  cmd->add_option("--estimator", r->estimator,
                  "torso state the controllers see: truth (the simulator's) or imu (IMU + leg "
                  "odometry, sim/state_estimator.h)")
      ->check(CLI::IsMember({"truth", "imu"}))
      ->capture_default_str();
  cmd->add_option("--sensor-noise", r->sensor_noise,
                  "IMU noise and bias scale (models/README.md, IMU model); with --estimator imu")
      ->check(FiniteRange(0.0, 100.0))
      ->capture_default_str();
}

inline sim::EstimatorOptions EstimatorFromArgs(const RunConditionArgs& r) {
  sim::EstimatorOptions e;
  e.kind = sim::ParseEstimatorKind(r.estimator);
  e.noise_scale = r.sensor_noise;
  return e;
}

// "1.5,-2,0.3" -> exactly `count` numbers; false for anything else (`hmp plan`, `hmp run`).
inline bool ParseNumbers(const std::string& text, int count, std::vector<double>* values) {
  std::stringstream in(text);
  std::string item;
  values->clear();
  while (std::getline(in, item, ',')) {
    try {
      size_t used = 0;
      values->push_back(std::stod(item, &used));
      if (used != item.size()) return false;
    } catch (const std::exception&) {
      return false;
    }
  }
  return static_cast<int>(values->size()) == count;
}

// Writes metrics to `path` (if given) and stdout.
inline void EmitMetrics(const nlohmann::json& metrics, const std::string& path) {
  if (!path.empty()) {
    std::ofstream out(path);
    if (!out) throw sim::InputError("cannot write metrics file " + path);
    out << metrics.dump(2) << "\n";
  }
  std::cout << metrics.dump(2) << "\n";
}

}  // namespace hmp::cli
