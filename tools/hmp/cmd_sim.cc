#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "sim/mujoco_model.h"
#include "sim/sim_run.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

Command AddSimCommand(CLI::App& app) {
  struct Args {
    std::string world, keyframe = "stand", metrics, controller_config;
    double duration = 10.0;
    VideoArgs video;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sim", "Simulate the robot holding a keyframe posture, headless");
  cmd->add_option("WORLD", a->world, "MJCF world")->required();
  cmd->add_option("--keyframe", a->keyframe, "start posture")->capture_default_str();
  cmd->add_option("--duration", a->duration, "simulated seconds")
      ->capture_default_str()->check(FiniteRange(0.0, 1e6, "s"));
  AddVideoOptions(cmd, &a->video);
  cmd->add_option("--metrics", a->metrics, "write metrics JSON here (also printed)");
  cmd->add_option("--controller-config", a->controller_config, "YAML (controllers/config/stand.yaml)");
  return [a]() {
    sim::SimRunOptions options;
    options.world = a->world;
    options.keyframe = a->keyframe;
    options.duration = a->duration;
    if (!a->controller_config.empty()) {
      try {
        options.stand = controllers::StandConfig::FromYamlFile(a->controller_config);
      } catch (const std::exception& e) {
        throw sim::InputError(e.what());
      }
    }
    options.recording = RecorderFromArgs(a->video, a->world);
    const sim::SimRunResult result = sim::RunSim(options);
    nlohmann::json metrics = result.ToJson();
    metrics["world"] = a->world;
    metrics["keyframe"] = a->keyframe;
    if (!a->video.video.empty()) metrics["video"] = a->video.video;
    EmitMetrics(metrics, a->metrics);
    return (result.fallen || result.diverged) ? 1 : 0;
  };
}

}  // namespace hmp::cli
