#include <spdlog/spdlog.h>

#include <fstream>
#include <iostream>

#include "sim/mujoco_model.h"
#include "sim/sim_run.h"
#include "tools/hmp/cli_checks.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

Command AddSimCommand(CLI::App& app) {
  struct Args {
    std::string world, keyframe = "stand", video, metrics, camera = "track", controller_config;
    double duration = 10.0, fps = 30.0;
    int width = 640, height = 480, crf = 23;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("sim", "Simulate the robot holding a keyframe posture, headless");
  cmd->add_option("WORLD", a->world, "MJCF world")->required();
  cmd->add_option("--keyframe", a->keyframe, "start posture")->capture_default_str();
  cmd->add_option("--duration", a->duration, "simulated seconds")
      ->capture_default_str()->check(CLI::Range(0.0, 1e6));
  cmd->add_option("--video", a->video, "MP4 to record (H.264, yuv420p)");
  cmd->add_option("--fps", a->fps, "video frames per simulated second")
      ->capture_default_str()->check(CLI::Range(1.0, 240.0));
  cmd->add_option("--width", a->width, "video width")->capture_default_str()->check(CLI::Range(16, 4096));
  cmd->add_option("--height", a->height, "video height")->capture_default_str()->check(CLI::Range(16, 4096));
  cmd->add_option("--crf", a->crf, "x264 quality (lower is better)")->capture_default_str()->check(CLI::Range(0, 51));
  cmd->add_option("--camera", a->camera, "'track', 'track:BODY', 'free' or a world camera name")->capture_default_str();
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
    if (!a->video.empty()) {
      sim::RecorderOptions rec;
      rec.video_path = a->video;
      rec.fps = a->fps;
      rec.crf = a->crf;
      rec.render.width = a->width;
      rec.render.height = a->height;
      rec.camera = sim::CameraSpec::Parse(a->camera);
      RequireCamera(sim::LoadModel(a->world).get(), rec.camera, a->world);
      options.recording = rec;
    }
    const sim::SimRunResult result = sim::RunSim(options);
    nlohmann::json metrics = result.ToJson();
    metrics["world"] = a->world;
    metrics["keyframe"] = a->keyframe;
    if (!a->video.empty()) metrics["video"] = a->video;
    if (!a->metrics.empty()) {
      std::ofstream out(a->metrics);
      if (!out) throw sim::InputError("cannot write metrics file " + a->metrics);
      out << metrics.dump(2) << "\n";
    }
    std::cout << metrics.dump(2) << "\n";
    return (result.fallen || result.diverged) ? 1 : 0;
  };
}

}  // namespace hmp::cli
