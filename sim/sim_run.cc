#include "sim/sim_run.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <memory>

#include "sim/fall_detector.h"
#include "sim/sim_robot_interface.h"

namespace hmp::sim {

nlohmann::json SimRunResult::ToJson() const {
  return {{"sim_time", sim_time},
          {"wall_time", wall_time},
          {"realtime_factor", realtime_factor},
          {"fallen", fallen},
          {"fall_reason", fall_reason},
          {"fall_time", fall_time},
          {"torso_height_min", torso_height_min},
          {"torso_tilt_max", torso_tilt_max},
          {"diverged", diverged},
          {"divergence", divergence},
          {"frames", frames},
          {"render_fps", render_fps}};
}

SimRunResult RunSim(const SimRunOptions& options) {
  using Clock = std::chrono::steady_clock;
  Simulation sim = Simulation::FromFile(options.world);
  sim.ResetToKeyframe(options.keyframe);
  const FallCriteria criteria = FallCriteriaForKeyframe(sim);
  SimRobotInterface robot(&sim, options.control_period);
  controllers::StandController controller(options.stand);

  std::unique_ptr<FrameRecorder> recorder;
  if (options.recording) recorder = std::make_unique<FrameRecorder>(sim.model(), *options.recording);

  SimRunResult result;
  result.torso_height_min = sim.TorsoPosition().z();
  const auto start = Clock::now();
  double render_wall = 0;
  if (recorder) {
    const auto t0 = Clock::now();
    recorder->Step(sim.data());
    render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
  }
  const int ticks = static_cast<int>(std::lround(options.duration / robot.ControlPeriod()));
  for (int tick = 0; tick < ticks; ++tick) {
    robot.Refresh();
    controller.Tick(robot);
    const StepReport report = sim.Step(robot.StepsPerTick());
    if (!report.ok()) {
      result.diverged = true;
      result.divergence = report.message;
      spdlog::error("{}", report.message);
      break;
    }
    result.torso_height_min = std::min(result.torso_height_min, sim.TorsoPosition().z());
    result.torso_tilt_max = std::max(
        result.torso_tilt_max, TiltFromReference(sim.TorsoOrientation(), criteria.reference));
    if (!result.fallen) {
      const FallReport fall = CheckFall(sim, criteria);
      if (fall.fallen) {
        result.fallen = true;
        result.fall_reason = fall.reason;
        result.fall_time = sim.time();
        spdlog::warn("robot fell at t={:.3f} s ({})", sim.time(), fall.reason);
        if (options.stop_on_fall) break;
      }
    }
    if (recorder) {
      const auto t0 = Clock::now();
      recorder->Step(sim.data());
      render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
    }
  }
  if (recorder) {
    const auto t0 = Clock::now();
    recorder->Close();
    render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
    result.frames = recorder->stats().frames_recorded;
    result.render_fps = recorder->stats().render_fps();
  }
  result.sim_time = sim.time();
  result.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  const double physics_wall = std::max(1e-9, result.wall_time - render_wall);
  result.realtime_factor = result.sim_time / physics_wall;
  return result;
}

}  // namespace hmp::sim
