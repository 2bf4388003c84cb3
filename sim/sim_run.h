#pragma once
// `hmp sim`: load a world, reset to a keyframe, hold it with the standing controller for a
// duration, optionally record video; report metrics judged from the physics state.

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "controllers/stand_controller.h"
#include "sim/frame_recorder.h"

namespace hmp::sim {

struct SimRunOptions {
  std::string world;
  std::string keyframe = "stand";
  double duration = 10.0;    // simulated seconds
  double control_period = 0.002;  // s; the controller ticks at 500 Hz
  std::optional<RecorderOptions> recording;  // none: no GL context is ever made
  controllers::StandConfig stand;
  bool stop_on_fall = false;
};

struct SimRunResult {
  double sim_time = 0;
  double wall_time = 0;
  double realtime_factor = 0;  // sim_time / physics+control wall time (rendering excluded)
  bool fallen = false;
  std::string fall_reason;
  double fall_time = -1;
  double torso_height_min = 0;
  double torso_tilt_max = 0;  // rad from the start orientation's up axis
  bool diverged = false;
  std::string divergence;
  int frames = 0;
  double render_fps = 0;

  nlohmann::json ToJson() const;
};

// Throws InputError for a bad world or keyframe. Divergence and falls are results, not errors.
SimRunResult RunSim(const SimRunOptions& options);

}  // namespace hmp::sim
