#include "sim/run_session.h"

#include <spdlog/spdlog.h>

#include <chrono>
#include <limits>
#include <memory>

#include "planner/interleave/interleave.h"
#include "sim/mujoco_model.h"
#include "sim/plan_query.h"

namespace hmp::sim {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Walking is the one mode the planner can start from (a standing start).
constexpr const char* kReplannableMode = "biped";

// The physics thread's side of the planner threads (the interleaved plan and every replan). Only
// the numbers of a ReplanRequest cross from physics to planning; only path segments come back.
class RunFeed : public PathFeed {
 public:
  RunFeed(const planner::AdaptivePlanner& planner, const planner::RobotModel& robot,
          const planner::WorldModel& world, const RunOptions& options)
      : planner_(planner),
        robot_(robot),
        world_(world),
        options_(options),
        replans_left_(options.replan) {}
  ~RunFeed() override { StopAll(); }

  // The interleaved first plan: its handover feeds the run after the first pieces.
  // The interleaved first plan: its first pieces are the path the run starts with (as a
  // replan's are the path that replaces the old one), later ones continue it.
  void Adopt(std::unique_ptr<planner::InterleavedPlanner> first) {
    current_ = std::move(first);
    awaiting_ = true;
  }

  FeedUpdate Poll() override {
    FeedUpdate update;
    if (!current_) return update;
    planner::PathHandover& h = current_->handover();
    const bool finished = h.finished();  // before Take: nothing given after it is missed
    planner::PathHandover::Delivery d = h.Take();
    // A plan's metadata (its goal, which the judge needs) may come before its first pieces.
    if (d.metadata) metadata_ = *d.metadata;
    if (awaiting_ && !d.pieces.empty()) {
      planner::HybridPath path;
      path.metadata = metadata_;
      for (planner::Segment& s : d.pieces) path.AppendSegment(std::move(s));
      path.metadata.world_file = options_.world;
      update.replacement = std::move(path);
      awaiting_ = false;
    } else if (!awaiting_) {
      update.pieces = std::move(d.pieces);
    }
    update.more_coming = !finished;
    if (finished && h.status() != planner::PlanStatus::kSuccess) {
      update.failure = std::string(planner::ToString(h.status())) + ": " + h.message();
    }
    if (finished && awaiting_) update.more_coming = false;  // a replan that gave nothing
    return update;
  }

  void Wait(double timeout) override {
    if (current_) current_->handover().Wait(timeout);
  }

  bool Replan(const ReplanRequest& request) override {
    ReplanRecord record;
    record.time = request.time;
    record.representation = request.representation;
    record.reason = request.reason;
    record.message = request.message;
    record.x = request.x;
    record.y = request.y;
    record.yaw = request.yaw;
    if (replans_left_ <= 0) {
      record.refused = options_.replan > 0
                           ? "no replan left (--replan " + std::to_string(options_.replan) + ")"
                           : "replanning is off (--replan 0)";
    } else if (request.representation != kReplannableMode) {
      record.refused =
          "the planner starts from standing; the robot failed while in " + request.representation;
    }
    if (!record.refused.empty()) {
      replans_.push_back(record);
      return false;
    }
    --replans_left_;
    record.started = true;
    replans_.push_back(record);
    spdlog::warn("replanning from ({:.3f}, {:.3f}, {:.3f}) after {}: {}", request.x, request.y,
                 request.yaw, request.reason, request.message);
    // What the old plan still tracks is obsolete: stop it (it checks its stop flag between
    // segments) before the new one starts.
    StopCurrent();
    planner::PlanQuery query = options_.query;
    query.x = request.x;
    query.y = request.y;
    query.yaw = request.yaw;
    query.start_soles = request.soles;  // the stance it stands in, staggered or not
    planner::InterleaveOptions o;
    o.planner = options_.planner;
    o.planner.phase = planner::PlanPhase::kFull;
    // Sequential runs replan sequentially: the whole new path comes at once.
    o.lookahead =
        options_.interleave ? options_.lookahead : std::numeric_limits<double>::infinity();
    current_ = std::make_unique<planner::InterleavedPlanner>(planner_, robot_, world_, o);
    current_->Start(query);
    metadata_ = {};
    serving_ = replans_.size() - 1;
    awaiting_ = true;
    return true;
  }

  // Joins the running planner thread; after this the statistics are final.
  void StopAll() { StopCurrent(); }

  const std::vector<ReplanRecord>& replans() const { return replans_; }
  double planner_time() const { return planner_time_; }  // s, summed over every planner
  // The interleaved first plan's statistics, once it was stopped (none in sequential runs).
  const std::optional<planner::InterleaveStats>& first_stats() const { return first_stats_; }

 private:
  void StopCurrent() {
    if (!current_) return;
    current_->Join();
    const planner::InterleaveStats& st = current_->stats();
    planner_time_ += st.planner_time;
    if (serving_) {
      ReplanRecord& r = replans_[*serving_];
      r.planner_time = st.planner_time;
      r.plan_status = planner::ToString(st.status);
      r.plan_message = st.message;
    } else {
      first_stats_ = st;
    }
    current_.reset();
    serving_.reset();
  }

  const planner::AdaptivePlanner& planner_;
  const planner::RobotModel& robot_;
  const planner::WorldModel& world_;
  const RunOptions& options_;
  int replans_left_;
  std::unique_ptr<planner::InterleavedPlanner> current_;
  std::optional<std::size_t> serving_;  // the replan (index in replans_) current_ plans for
  bool awaiting_ = false;               // a replan's first pieces are the replacement path
  planner::PathMetadata metadata_;      // of the plan being received
  std::vector<ReplanRecord> replans_;
  double planner_time_ = 0.0;
  std::optional<planner::InterleaveStats> first_stats_;
};

}  // namespace

nlohmann::json ReplanRecord::ToJson() const {
  nlohmann::json j = {{"time", time},        {"representation", representation},
                      {"reason", reason},    {"message", message},
                      {"from", {x, y, yaw}}, {"started", started}};
  if (!refused.empty()) j["refused"] = refused;
  if (started) {
    j["plan_status"] = plan_status;
    j["plan_message"] = plan_message;
    j["planner_time"] = planner_time;
  }
  return j;
}

nlohmann::json RunResult::ToJson() const {
  nlohmann::json replan_json = nlohmann::json::array();
  for (const ReplanRecord& r : replans) replan_json.push_back(r.ToJson());
  nlohmann::json j = {{"success", success},
                      {"exit_code", exit_code},
                      {"reason", reason},
                      {"message", message},
                      {"mode", mode},
                      {"pace", pace},
                      {"plan_status", planner::ToString(plan_status)},
                      {"plan_message", plan_message},
                      {"planner_time", planner_time},
                      {"phase1_time", phase1_time},
                      {"tracking_time", tracking_time},
                      {"handover_times", handover_times},
                      {"time_to_first_motion", time_to_first_motion},
                      {"robot_idle_time", robot_idle_time},
                      {"total_time", total_time},
                      {"replans", replan_json},
                      {"replans_started", 0}};
  int started = 0;
  for (const ReplanRecord& r : replans) started += r.started ? 1 : 0;
  j["replans_started"] = started;
  j["execution"] = execution ? execution->ToJson() : nlohmann::json(nullptr);
  return j;
}

RunResult RunPlanAndExecute(const RunOptions& options) {
  const Clock::time_point zero = Clock::now();
  RunResult out;
  out.mode = options.interleave ? "interleaved" : "sequential";
  out.pace = options.pace;
  const PlanningWorld world = LoadPlanningWorld(options.world, options.source_dir);
  if (!world.robot) {
    throw InputError(options.source_dir +
                     "/models/mhi_humanoid.urdf not found: tracking needs the robot model "
                     "(--source-dir names the project root)");
  }
  const planner::AdaptivePlanner planner(world.world, world.robot.get());
  planner::PlannerOptions plan_options = options.planner;
  plan_options.phase = planner::PlanPhase::kFull;
  auto plan_failed = [&](planner::PlanStatus status, const std::string& message) {
    out.plan_status = status;
    out.plan_message = message;
    out.reason = planner::ToString(status);
    out.message = message;
    out.exit_code = planner::ExitCode(status);
    out.total_time = SecondsSince(zero);
    return out;
  };

  RunFeed feed(planner, *world.robot, world.world, options);
  planner::HybridPath path;
  if (!options.interleave) {
    // The same call as `hmp plan`.
    const planner::PlanResult plan = planner.Plan(options.query, plan_options);
    out.planner_time = plan.planning_time + (plan.tracking ? plan.tracking->time : 0.0);
    out.phase1_time = plan.planning_time;
    out.tracking_time = plan.tracking ? plan.tracking->time : 0.0;
    if (!plan.ok()) {
      out.planner_time = out.phase1_time + out.tracking_time;
      return plan_failed(plan.status, plan.message);
    }
    out.plan_message = plan.message;
    path = plan.path;
  } else {
    // The physics side loads its world while the planner plans; it starts with the first
    // tracked prefix (RunExecute without a path takes it from the feed).
    planner::InterleaveOptions o;
    o.planner = plan_options;
    o.lookahead = options.lookahead;
    auto first =
        std::make_unique<planner::InterleavedPlanner>(planner, *world.robot, world.world, o);
    first->Start(options.query);
    feed.Adopt(std::move(first));
  }
  path.metadata.world_file = options.world;

  ExecuteOptions exec = options.execute;
  exec.world = options.world;
  exec.source_dir = options.source_dir;
  if (!options.interleave) exec.path = path;
  exec.pace = options.pace;
  exec.feed = &feed;
  exec.clock_zero = zero;
  ExecuteResult run = RunExecute(exec);
  // The first planner's statistics (the interleaved one is joined here if still running).
  feed.StopAll();
  out.planner_time += feed.planner_time();
  if (const auto& st = feed.first_stats()) {
    out.phase1_time = st->phase1_time;
    out.tracking_time = st->tracking_time;
    out.handover_times = st->handover_times;
    out.plan_status = st->status;
    out.plan_message = st->message;
  }
  out.replans = feed.replans();
  if (options.interleave && run.first_motion_time < 0 && run.reason == "plan_failed") {
    const planner::InterleaveStats& st = *feed.first_stats();  // the first plan never delivered
    return plan_failed(st.status, st.message);
  }
  out.time_to_first_motion = run.first_motion_time;
  out.robot_idle_time = run.idle_wall_time;
  out.success = run.success;
  out.reason = run.reason;
  out.message = run.message;
  out.exit_code = run.rejected ? 2 : (run.success ? 0 : 1);
  out.execution = std::move(run);
  out.total_time = SecondsSince(zero);
  return out;
}

}  // namespace hmp::sim
