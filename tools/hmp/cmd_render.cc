#include <spdlog/spdlog.h>

#include <iostream>
#include <optional>

#include "planner/path/path_json.h"
#include "sim/path_overlay.h"
#include "sim/renderer.h"
#include "sim/simulation.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

Command AddRenderCommand(CLI::App& app) {
  struct Args {
    std::string world, out, camera = "track", keyframe = "stand", path;
    int width = 640, height = 480;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand("render", "Render one still of a world to PNG (off-screen)");
  cmd->add_option("WORLD", a->world, "MJCF world")->required();
  cmd->add_option("--out", a->out, "PNG file to write")->required();
  cmd->add_option("--width", a->width, "pixels")->capture_default_str()->check(CLI::Range(16, 8192));
  cmd->add_option("--height", a->height, "pixels")->capture_default_str()->check(CLI::Range(16, 8192));
  cmd->add_option("--camera", a->camera,
                  "'track' (follows the torso), 'track:BODY', 'free', or a camera name of the world")
      ->capture_default_str();
  cmd->add_option("--keyframe", a->keyframe, "robot posture")->capture_default_str();
  cmd->add_option("--path", a->path, "hybrid path JSON to draw over the world (e.g. from hmp plan); full-body segments as robot ghosts");
  return [a]() {
    sim::Simulation simulation = sim::Simulation::FromFile(a->world);
    simulation.ResetToKeyframe(a->keyframe);
    sim::RenderOptions options;
    options.width = a->width;
    options.height = a->height;
    const sim::CameraSpec camera = sim::CameraSpec::Parse(a->camera);
    RequireCamera(simulation.model(), camera, a->world);
    std::optional<planner::HybridPath> path;
    if (!a->path.empty()) {
      try {
        path = planner::LoadPathFile(a->path);
      } catch (const planner::PathFormatError& e) {
        throw sim::InputError(e.what());
      }
    }
    sim::Renderer renderer(simulation.model(), options);
    if (path) {
      renderer.SetOverlay([&](mjvScene* scene) {
        sim::AddRobotGhosts(simulation.model(), *path, scene);
        sim::AddPathMarkers(*path, scene);
      });
    }
    sim::WritePng(renderer.Render(simulation.data(), camera), a->out);
    spdlog::info("wrote {} ({}x{})", a->out, a->width, a->height);
    return 0;
  };
}

}  // namespace hmp::cli
