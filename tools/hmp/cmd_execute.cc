// `hmp execute WORLD PATH.json`: runs a hybrid path closed-loop in MuJoCo (sim/execute_run.h).

#include <spdlog/spdlog.h>

#include <cstdio>

#include "planner/path/path_json.h"
#include "sim/execute_run.h"
#include "sim/mujoco_model.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"

namespace hmp::cli {

Command AddExecuteCommand(CLI::App& app) {
  struct Args {
    std::string world, path, controller_config, metrics, keyframe, save_demo;
    std::string source_dir = ".";
    std::int64_t seed = -1;
    std::vector<std::string> pushes;
    std::string latch = "hook";
    VideoArgs video;
    RunConditionArgs conditions;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "execute", "Execute a hybrid path closed-loop in a world; success judged from physics");
  cmd->add_option("WORLD", a->world, "MJCF world")->required();
  cmd->add_option("PATH", a->path, "hybrid path JSON")->required();
  cmd->add_option("--seed", a->seed,
                  "perturb the start pose (+-2 cm, +-3 deg), friction (+-20%) and actuator gains "
                  "(+-10%) from this seed; none: nominal")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(1) << 62));
  cmd->add_option("--push", a->pushes,
                  "declared disturbance T:FX,FY,FZ:D: a force (N, world frame) on the torso from "
                  "time T for D s; repeatable")
      // One value per --push, so that WORLD and PATH after a repeated --push stay positionals.
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--latch", a->latch,
                  "hook: the hook latch (sim/hook_latch.h); pin: the former two-way pin, declared "
                  "in the result")
      ->check(CLI::IsMember({"hook", "pin"}))
      ->capture_default_str();
  cmd->add_option("--controller-config", a->controller_config,
                  "YAML overrides: walking:, crawl:, ladder:, joint_trajectory:, stand: and servo: "
                  "sections (controllers/config/*.yaml)");
  cmd->add_option("--keyframe", a->keyframe, "start posture (default: the path's metadata)");
  AddVideoOptions(cmd, &a->video);
  AddRunConditionOptions(cmd, &a->conditions);
  cmd->add_option("--metrics", a->metrics, "write metrics JSON here (also printed)");
  cmd->add_option("--save-demo", a->save_demo,
                  "if the execution succeeds, save the path as a demonstration for "
                  "`hmp egraph build` (its world recorded in it)");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/)")->capture_default_str();
  return [a]() {
    sim::ExecuteOptions options;
    options.world = a->world;
    options.path_file = a->path;
    options.controller_config = a->controller_config;
    options.source_dir = a->source_dir;
    options.keyframe = a->keyframe;
    options.latch.hook_shape = a->latch == "hook";
    if (a->seed >= 0) options.seed = static_cast<std::uint64_t>(a->seed);
    options.perturb = sim::ParsePerturbClasses(a->conditions.perturb);
    options.estimator = EstimatorFromArgs(a->conditions);
    for (const std::string& text : a->pushes) options.pushes.push_back(sim::ParsePush(text));
    options.recording = RecorderFromArgs(a->video, a->world);
    const sim::ExecuteResult result = sim::RunExecute(options);
    nlohmann::json metrics = result.ToJson();
    metrics["world"] = a->world;
    metrics["path"] = a->path;
    if (!a->video.video.empty()) metrics["video"] = a->video.video;
    EmitMetrics(metrics, a->metrics);
    if (result.rejected) {
      std::fprintf(stderr, "hmp execute: error: path refused before anything moved: %s (%s)\n",
                   result.message.c_str(), result.reason.c_str());
      return 2;
    }
    if (!result.success) {
      spdlog::error("execution failed: {} ({})", result.reason, result.message);
      if (!a->save_demo.empty()) spdlog::warn("no demonstration saved: the execution failed");
      return 1;
    }
    if (!a->save_demo.empty()) {
      planner::HybridPath demo = planner::LoadPathFile(a->path);
      demo.metadata.world_file = a->world;
      demo.metadata.planner_info["demonstration"] = {
          {"executed", a->path}, {"seed", a->seed}, {"sim_time", result.sim_time}};
      planner::SavePathFile(a->save_demo, demo);
      spdlog::info("demonstration saved: {}", a->save_demo);
    }
    return 0;
  };
}

}  // namespace hmp::cli
