// `hmp run WORLD --start X,Y,YAW --goal G`: plan, track and execute in one process, sequentially
// or interleaved, paced to the wall clock, replanning after failures (sim/run_session.h).

#include <spdlog/spdlog.h>

#include <cstdio>
#include <sstream>

#include "sim/run_session.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/tracking_args.h"

namespace hmp::cli {

Command AddRunCommand(CLI::App& app) {
  struct Args {
    std::string world, start, goal, metrics, controller_config;
    std::string source_dir = ".";
    bool interleave = false;
    double lookahead = 0.0;
    double pace = 1.0;
    std::int64_t seed = -1;
    int replan = 0;
    double time_limit = 80.0;
    double track_time_limit = 180.0;
    double max_sim_time = 0.0;
    std::vector<std::string> pushes;
    VideoArgs video;
    RunConditionArgs conditions;
    TrackingArgs tracking;
  };
  auto a = std::make_shared<Args>();
  auto* cmd = app.add_subcommand(
      "run", "Plan, track and execute in one process (sequential or interleaved, with replanning)");
  cmd->add_option("WORLD", a->world, "MJCF world, e.g. worlds/facility.xml")->required();
  cmd->add_option("--start", a->start, "X,Y,YAW: standing start (m, m, rad)")->required();
  cmd->add_option("--goal", a->goal, "goal site name (goal_mid, ...) or X,Y,Z")->required();
  cmd->add_flag("--interleave", a->interleave,
                "plan in a thread of its own and start moving with the first tracked prefix");
  cmd->add_option("--lookahead", a->lookahead,
                  "s of tracking before each handover (at phase-1 segment boundaries; 0: every "
                  "tracked segment)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--pace", a->pace,
                  "physics this many times faster than the wall clock (1: real time; 0: as fast "
                  "as it runs, physics waits for the planner)")
      ->check(FiniteRange(0.0, 1000.0))
      ->capture_default_str();
  cmd->add_option("--seed", a->seed, "seeded perturbation (as hmp execute --seed)")
      ->check(CLI::Range(static_cast<std::int64_t>(0), static_cast<std::int64_t>(1) << 62));
  cmd->add_option("--replan", a->replan,
                  "replan from the measured stance at most N times when a walking segment fails "
                  "with the robot standing")
      ->check(CLI::Range(0, 100))
      ->capture_default_str();
  cmd->add_option("--push", a->pushes,
                  "declared disturbance T,FX,FY,FZ,DURATION (or T:FX,FY,FZ:D): a force (N, world "
                  "frame) on the torso from simulated time T for DURATION s; repeatable, logged")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  cmd->add_option("--time-limit", a->time_limit, "phase-1 search time limit (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--track-time-limit", a->track_time_limit, "tracking time limit (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--max-sim-time", a->max_sim_time,
                  "stop the execution after this many simulated s (0: the path's budget); a run "
                  "stopped so is a timeout")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--controller-config", a->controller_config,
                  "YAML with per-controller sections (controllers/config/*.yaml)");
  AddVideoOptions(cmd, &a->video);
  AddRunConditionOptions(cmd, &a->conditions);
  AddTrackingOptions(cmd, &a->tracking);
  cmd->add_option("--metrics", a->metrics, "write metrics JSON here (also printed)");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/)")->capture_default_str();
  return [a]() {
    sim::RunOptions o;
    o.world = a->world;
    o.source_dir = a->source_dir;
    std::vector<double> start;
    if (!ParseNumbers(a->start, 3, &start)) {
      throw sim::InputError("--start '" + a->start + "': expected X,Y,YAW (three numbers)");
    }
    o.query.x = start[0];
    o.query.y = start[1];
    o.query.yaw = start[2];
    std::vector<double> goal;
    if (ParseNumbers(a->goal, 3, &goal)) {
      o.query.goal_position = Eigen::Vector3d(goal[0], goal[1], goal[2]);
    } else {
      o.query.goal_name = a->goal;
    }
    o.planner.time_limit = a->time_limit;
    o.planner.tracking.time_limit = a->track_time_limit;
    ApplyTrackingArgs(a->tracking, &o.planner.tracking);
    o.interleave = a->interleave;
    o.lookahead = a->lookahead;
    o.pace = a->pace;
    o.replan = a->replan;
    o.execute.controller_config = a->controller_config;
    o.execute.max_sim_time = a->max_sim_time;
    if (a->seed >= 0) o.execute.seed = static_cast<std::uint64_t>(a->seed);
    o.execute.perturb = sim::ParsePerturbClasses(a->conditions.perturb);
    o.execute.estimator = EstimatorFromArgs(a->conditions);
    for (const std::string& text : a->pushes) o.execute.pushes.push_back(sim::ParsePush(text));
    o.execute.recording = RecorderFromArgs(a->video, a->world);
    const sim::RunResult result = sim::RunPlanAndExecute(o);
    nlohmann::json metrics = result.ToJson();
    metrics["world"] = a->world;
    metrics["start"] = start;
    metrics["goal"] = a->goal;
    if (!a->video.video.empty()) metrics["video"] = a->video.video;
    EmitMetrics(metrics, a->metrics);
    if (result.exit_code == 2) {
      std::fprintf(stderr, "hmp run: error: %s (%s)\n", result.message.c_str(),
                   result.reason.c_str());
    } else if (!result.success) {
      spdlog::error("run failed: {} ({})", result.reason, result.message);
    }
    return result.exit_code;
  };
}

}  // namespace hmp::cli
