// hmp plan: one query through phase 1 (MR-MHA* over biped / crawl / ladder) and, unless
// `--phase low`, phase 2 (tracking into an executable path).

#include <cstdio>
#include <iostream>
#include <sstream>

#include "planner/adaptive/adaptive_planner.h"
#include "planner/path/path_json.h"
#include "sim/mujoco_model.h"
#include "sim/plan_query.h"
#include "sim/world_loader.h"
#include "tools/hmp/cli_common.h"
#include "tools/hmp/commands.h"
#include "tools/hmp/plan_output.h"
#include "tools/hmp/tracking_args.h"

namespace hmp::cli {
namespace {

struct PlanArgs {
  std::string world;
  std::string start;
  std::string goal;
  double time_limit = 80.0;
  double w1 = 5.0;
  double w2 = 10.0;
  std::string out;
  bool json = false;
  std::string source_dir = ".";
  std::string phase = "full";
  double track_time_limit = 180.0;
  int max_iterations = 4;
  double replan_time_limit = 10.0;
  bool pass_ladders = false;
  TrackingArgs tracking;
};

int Report(const PlanArgs& a, const nlohmann::json& j, int code) {
  if (a.json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << "status: " << j["status"].get<std::string>() << "\n";
    if (!j["message"].get<std::string>().empty()) {
      std::cout << "message: " << j["message"].get<std::string>() << "\n";
    }
    if (j.contains("cost")) std::cout << "cost: " << j["cost"].dump() << "\n";
    if (j.contains("modes")) std::cout << "modes: " << j["modes"].dump() << "\n";
    if (j.contains("expansions_per_representation")) {
      std::cout << "expansions: " << j["expansions"] << " "
                << j["expansions_per_representation"].dump() << "\n";
    }
    if (j.contains("planning_time")) {
      std::cout << "planning_time: " << j["planning_time"].get<double>() << " s\n";
    }
    if (j.contains("tracking")) {
      std::cout << "track_time: " << j["track_time"].get<double>() << " s ("
                << j["tracking"]["motions"] << " full-body motions, "
                << j["tracking"]["fullbody_searches"] << " full-body searches with "
                << j["tracking"]["fullbody_expansions"] << " expansions";
      if (!a.tracking.egraph.empty()) {
        std::cout << "; E-graph: " << j["tracking"]["experience_edges"] << " edges used, "
                  << j["tracking"]["snaps_taken"] << " of " << j["tracking"]["snaps_tried"]
                  << " snap motions taken";
      }
      std::cout << ")\n";
      std::cout << "iterations: " << j["iterations"] << " (" << j["hd_regions"].size()
                << " high-dimensional regions planned round)\n";
    }
    if (j.contains("segments")) std::cout << "segments: " << j["segments"].dump() << "\n";
    if (j.contains("out")) std::cout << "out: " << j["out"].get<std::string>() << "\n";
  }
  if (code == 2 && !a.json) {
    std::fprintf(stderr, "hmp plan: error: %s\n", j["message"].get<std::string>().c_str());
  }
  return code;
}

}  // namespace

Command AddPlanCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "plan",
      "Plans a query: phase 1 (adaptively-dimensional path by MR-MHA*), then tracking (phase 2)");
  auto a = std::make_shared<PlanArgs>();
  cmd->add_option("WORLD", a->world, "world MJCF, e.g. worlds/facility.xml")->required();
  cmd->add_option("--start", a->start, "X,Y,YAW: standing start (m, m, rad)")->required();
  cmd->add_option("--goal", a->goal, "goal site name (goal_top, goal_mid, ...) or X,Y,Z")
      ->required();
  cmd->add_option("--time-limit", a->time_limit, "search time limit (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--w1", a->w1, "MR-MHA* heuristic inflation (>= 1)")
      ->check(FiniteRange(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--w2", a->w2, "MR-MHA* anchor factor (>= 1)")
      ->check(FiniteRange(1.0, 1e6))
      ->capture_default_str();
  cmd->add_option("--phase", a->phase,
                  "low: phase 1 only; full: also track it into an executable path")
      ->check(CLI::IsMember({"low", "full"}))
      ->capture_default_str();
  cmd->add_option("--track-time-limit", a->track_time_limit, "tracking time limit (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_option("--max-iterations", a->max_iterations,
                  "plan/track iterations: where tracking fails, a high-dimensional region there "
                  "and phase 1 again (1: none)")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  cmd->add_option("--replan-time-limit", a->replan_time_limit,
                  "phase-1 time limit of each iteration after the first (s)")
      ->check(FiniteRange(0.0, 1e6, "s"))
      ->capture_default_str();
  cmd->add_flag("--pass-ladders", a->pass_ladders,
                "keep ladder segments as phase 1 made them (their mount and dismount are not "
                "tracked yet)");
  AddTrackingOptions(cmd, &a->tracking);
  cmd->add_option("--out", a->out, "write the hybrid path (JSON) here");
  cmd->add_flag("--json", a->json, "print the result as JSON");
  cmd->add_option("--source-dir", a->source_dir, "project root (models/)")->capture_default_str();
  return [a]() {
    nlohmann::json j;
    auto bad = [&](planner::PlanStatus status, const std::string& message) {
      j["status"] = planner::ToString(status);
      j["message"] = message;
      return Report(*a, j, planner::ExitCode(status));
    };
    std::vector<double> start;
    if (!ParseNumbers(a->start, 3, &start)) {
      return bad(planner::PlanStatus::kInvalidStart,
                 "--start '" + a->start + "': expected X,Y,YAW (three numbers)");
    }
    planner::PlanQuery query;
    query.x = start[0];
    query.y = start[1];
    query.yaw = start[2];
    std::vector<double> goal;
    if (ParseNumbers(a->goal, 3, &goal)) {
      query.goal_position = Eigen::Vector3d(goal[0], goal[1], goal[2]);
    } else {
      query.goal_name = a->goal;
    }
    sim::PlanningWorld world;
    try {
      world = sim::LoadPlanningWorld(a->world, a->source_dir);
    } catch (const std::exception& e) {
      return bad(planner::PlanStatus::kInvalidWorld, std::string("world ") + a->world + ": " + e.what());
    }
    planner::PlannerOptions options;
    options.time_limit = a->time_limit;
    options.w1 = a->w1;
    options.w2 = a->w2;
    options.phase = a->phase == "low" ? planner::PlanPhase::kLow : planner::PlanPhase::kFull;
    options.tracking.time_limit = a->track_time_limit;
    options.tracking.pass_ladders = a->pass_ladders;
    options.max_iterations = a->max_iterations;
    options.replan_time_limit = a->replan_time_limit;
    try {
      ApplyTrackingArgs(a->tracking, &options.tracking);
    } catch (const sim::InputError& e) {
      return bad(planner::PlanStatus::kInvalidOptions, e.what());
    }
    const planner::PlanResult result = planner::Plan(world.world, world.robot.get(), query, options);
    j = PlanResultJson(result);
    if (result.ok() && !a->out.empty()) {
      planner::HybridPath path = result.path;
      path.metadata.world_file = a->world;
      planner::SavePathFile(a->out, path);
      j["out"] = a->out;
    }
    return Report(*a, j, planner::ExitCode(result.status));
  };
}

}  // namespace hmp::cli
