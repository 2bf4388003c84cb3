#include "sim/execute_run.h"

#include <spdlog/spdlog.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <mutex>
#include <random>
#include <thread>

#include "controllers/crawl_controller.h"
#include "controllers/joint_trajectory_controller.h"
#include "controllers/ladder_controller.h"
#include "controllers/segment_contract.h"
#include "controllers/walking_controller.h"
#include "planner/kinematics/robot_model.h"
#include "planner/path/number_check.h"
#include "planner/path/path_json.h"
#include "sim/disturbance.h"
#include "sim/execution_judge.h"
#include "sim/fall_detector.h"
#include "sim/sim_robot_interface.h"
#include "sim/trajectory_hash.h"
#include "sim/world_loader.h"

namespace hmp::sim {
namespace {

using controllers::ControllerResult;
using controllers::ControllerStatus;
using planner::Representation;

constexpr double kPi = 3.14159265358979323846;

Eigen::Vector3d RollPitchYaw(const Eigen::Quaterniond& q) {
  // R = Rz(yaw) Ry(pitch) Rx(roll).
  const Eigen::Matrix3d r = q.normalized().toRotationMatrix();
  const double pitch = std::asin(std::clamp(-r(2, 0), -1.0, 1.0));
  const double roll = std::atan2(r(2, 1), r(2, 2));
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  return {roll, pitch, yaw};
}

void ApplyModelPerturbation(mjModel* m, const Perturbation& p,
                            const std::vector<double>& gain_scales, const RobotIndex& index) {
  for (int g = 0; g < m->ngeom; ++g) m->geom_friction[3 * g] *= p.friction_scale;
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    const int a = index.actuator[i];
    // Position servo: force = kp * ctrl - kp * q (gainprm[0] = kp, biasprm[1] = -kp).
    m->actuator_gainprm[mjNGAIN * a] *= gain_scales[i];
    m->actuator_biasprm[mjNBIAS * a + 1] *= gain_scales[i];
  }
}

std::string StartKeyframe(const ExecuteOptions& o, const planner::HybridPath& path) {
  if (!o.keyframe.empty()) return o.keyframe;
  const auto& info = path.metadata.planner_info;
  for (const char* key : {"start_keyframe", "keyframe"}) {
    if (info.is_object() && info.contains(key) && info[key].is_string()) {
      return info[key].get<std::string>();
    }
  }
  if (!path.segments.empty() && path.segments.front().representation() == Representation::kCrawl) {
    return "crawl";
  }
  return "stand";
}

// Where a walking path's start puts the robot: the first waypoint's pivot sole (the foot that
// stays put while the other makes the first step), its position and heading on the ground.
struct GroundPose {
  Eigen::Vector2d point = Eigen::Vector2d::Zero();
  double yaw = 0.0;
  double z = 0.0;  // the sole's height: a path may start on a platform or a stair's landing
};

// nullopt unless the path starts walking: a crawl, ladder or full-body path's first waypoint is
// its first target, not where the robot stands.
std::optional<GroundPose> PathStartPose(const planner::HybridPath& path) {
  // An empty path is the meta-controller's to refuse, with its message.
  if (path.segments.empty() || path.segments.front().empty()) return std::nullopt;
  const planner::Segment& first = path.segments.front();
  if (!first.Holds<planner::FootstepWaypoint>()) return std::nullopt;
  const planner::FootstepWaypoint& w = first.As<planner::FootstepWaypoint>().front();
  const planner::FootPose& pivot = w.pivot == planner::Foot::kLeft ? w.left : w.right;
  return GroundPose{{pivot.x, pivot.y}, pivot.yaw, pivot.z};
}

// The same measure of the robot as it stands in the simulation.
GroundPose MeasuredPose(const Simulation& sim, const planner::HybridPath& path) {
  const mjData* d = sim.data();
  const planner::Segment& first = path.segments.front();
  const bool left = first.As<planner::FootstepWaypoint>().front().pivot == planner::Foot::kLeft;
  const int site = sim.robot().sole_site[LimbIndex(left ? Limb::kLeftLeg : Limb::kRightLeg)];
  return {{d->site_xpos[3 * site], d->site_xpos[3 * site + 1]},
          std::atan2(d->site_xmat[9 * site + 3], d->site_xmat[9 * site]),
          d->site_xpos[3 * site + 2]};
}

// Starts the run where the path starts: the keyframe's posture moved over the floor (a rigid
// move about the vertical, before the first step) so that it stands as the path's first waypoint
// says. A plan from (3, 2, heading 1.2) executes from there, not from the keyframe's origin; a
// path that starts where the keyframe stands (the fixtures) is left exactly as it is.
void PlaceAtPathStart(const planner::HybridPath& path, Simulation* sim, Eigen::Vector4d* moved) {
  *moved = Eigen::Vector4d::Zero();
  const std::optional<GroundPose> target = PathStartPose(path);
  if (!target) return;
  const GroundPose now = MeasuredPose(*sim, path);
  const double dyaw = std::remainder(target->yaw - now.yaw, 2 * kPi);
  const Eigen::Vector2d root = sim->TorsoPosition().head<2>();
  const Eigen::Vector2d turned = root + Eigen::Rotation2Dd(dyaw) * (now.point - root);
  const Eigen::Vector2d shift = target->point - turned;
  const double rise = target->z - now.z;
  if (shift.norm() < 2e-3 && std::abs(dyaw) < 2e-3 && std::abs(rise) < 2e-3) return;
  sim->OffsetRootAtStart(shift.x(), shift.y(), dyaw, rise);
  *moved = {shift.x(), shift.y(), dyaw, rise};
}

// Where a new plan starts after a failure: the feet midpoint and heading of the two sole sites
// as they are in the physics state (the planner's standing start).
ReplanRequest MeasuredReplanRequest(const Simulation& sim, Representation mode,
                                    const ControllerResult& failure) {
  ReplanRequest request;
  const int ls = sim.robot().sole_site[LimbIndex(Limb::kLeftLeg)];
  const int rs = sim.robot().sole_site[LimbIndex(Limb::kRightLeg)];
  const mjData* d = sim.data();
  request.x = 0.5 * (d->site_xpos[3 * ls] + d->site_xpos[3 * rs]);
  request.y = 0.5 * (d->site_xpos[3 * ls + 1] + d->site_xpos[3 * rs + 1]);
  request.yaw = std::atan2(d->site_xmat[9 * ls + 3] + d->site_xmat[9 * rs + 3],
                           d->site_xmat[9 * ls] + d->site_xmat[9 * rs]);
  for (int i = 0; i < 2; ++i) {
    const int site = i == 0 ? ls : rs;
    request.soles[i] = {d->site_xpos[3 * site], d->site_xpos[3 * site + 1],
                        d->site_xpos[3 * site + 2],
                        std::atan2(d->site_xmat[9 * site + 3], d->site_xmat[9 * site])};
  }
  request.time = sim.time();
  request.representation = planner::ToString(mode);
  request.reason = failure.reason;
  request.message = failure.message;
  return request;
}

// Every position a path gives must lie inside the world (its bounds grown by 2 m in x and y, 3 m
// in z): a path from another world, or numbers no world holds, are bad input, refused before
// anything moves with a message naming the field (planner/path/number_check.h).
void CheckPathInWorld(const planner::HybridPath& path, const planner::WorldModel& world,
                      const std::string& source) {
  const Eigen::AlignedBox3d b = world.Bounds();
  auto check = [&](size_t s, size_t w, const std::string& field, const Eigen::Vector3d& p) {
    const std::string where = source + ": segments[" + std::to_string(s) + "].waypoints[" +
                              std::to_string(w) + "]." + field;
    try {
      CheckRange(p.x(), b.min().x() - 2.0, b.max().x() + 2.0, where + ".x", "m (inside the world)");
      CheckRange(p.y(), b.min().y() - 2.0, b.max().y() + 2.0, where + ".y", "m (inside the world)");
      CheckRange(p.z(), b.min().z() - 3.0, b.max().z() + 3.0, where + ".z", "m (inside the world)");
    } catch (const NumberRangeError& e) {
      throw InputError(e.what());
    }
  };
  for (size_t s = 0; s < path.segments.size(); ++s) {
    const planner::Segment& seg = path.segments[s];
    if (seg.Holds<planner::FootstepWaypoint>()) {
      const auto& ws = seg.As<planner::FootstepWaypoint>();
      for (size_t w = 0; w < ws.size(); ++w) {
        check(s, w, "left", {ws[w].left.x, ws[w].left.y, ws[w].left.z});
        check(s, w, "right", {ws[w].right.x, ws[w].right.y, ws[w].right.z});
      }
    } else if (seg.Holds<planner::CrawlPose>()) {
      const auto& ws = seg.As<planner::CrawlPose>();
      for (size_t w = 0; w < ws.size(); ++w) check(s, w, "", {ws[w].x, ws[w].y, ws[w].z});
    } else if (seg.Holds<planner::LadderGrasp>()) {
      const auto& ws = seg.As<planner::LadderGrasp>();
      for (size_t w = 0; w < ws.size(); ++w) {
        for (int l = 0; l < kNumLimbs; ++l) {
          check(s, w, std::string("targets.") + kLimbNames[l], ws[w].targets[l].position);
        }
        if (ws[w].torso) check(s, w, "torso", ws[w].torso->Position());
      }
    } else if (seg.Holds<planner::FullBodyWaypoint>()) {
      const auto& ws = seg.As<planner::FullBodyWaypoint>();
      for (size_t w = 0; w < ws.size(); ++w) check(s, w, "root", ws[w].root.Position());
    }
  }
}

}  // namespace

nlohmann::json Perturbation::ToJson() const {
  return {{"classes", classes},
          {"dx", dx},
          {"dy", dy},
          {"dyaw", dyaw},
          {"friction_scale", friction_scale},
          {"gain_scale_min", gain_scale_min},
          {"gain_scale_max", gain_scale_max},
          {"mass_scale_min", mass_scale_min},
          {"mass_scale_max", mass_scale_max},
          {"latency_ticks", latency_ticks},
          {"push_force", push_force}};
}

nlohmann::json ExecuteResult::ToJson() const {
  nlohmann::json segs = nlohmann::json::array();
  for (const auto& s : segments) {
    segs.push_back({{"index", s.index},
                    {"representation", s.representation},
                    {"controller", s.controller},
                    {"waypoints", s.waypoints},
                    {"status", controllers::ToString(s.status)},
                    {"reason", s.reason},
                    {"message", s.message},
                    {"start_time", s.start_time},
                    {"end_time", s.end_time}});
  }
  nlohmann::json latches = nlohmann::json::array();
  for (const auto& e : latch_events) latches.push_back(e.ToJson());
  nlohmann::json pushes_json = nlohmann::json::array();
  for (const auto& p : pushes) pushes_json.push_back(p.ToJson());
  nlohmann::json j = {
      {"success", success},
      {"reason", reason},
      {"message", message},
      {"rejected", rejected},
      {"keyframe", keyframe},
      {"perturbation", perturbation.ToJson()},
      {"final_torso",
       {{"position",
         {final_torso_position.x(), final_torso_position.y(), final_torso_position.z()}},
        {"rpy", {final_torso_rpy.x(), final_torso_rpy.y(), final_torso_rpy.z()}}}},
      {"final_soles",
       {{"left", {final_soles[0].x(), final_soles[0].y(), final_soles[0].z(), final_soles[0].w()}},
        {"right",
         {final_soles[1].x(), final_soles[1].y(), final_soles[1].z(), final_soles[1].w()}}}},
      {"error_to_last_waypoint", error_to_last_waypoint},
      {"error_measure", error_measure},
      {"fallen", fallen},
      {"fall_reason", fall_reason},
      {"fall_time", fall_time},
      {"sim_time", sim_time},
      {"wall_time", wall_time},
      {"realtime_factor", realtime_factor},
      {"max_latch_force", max_latch_force},
      {"peak_joint_torque", peak_joint_torque},
      {"latch_model", latch_model},
      {"frames", frames},
      {"hold_duration", hold_duration},
      {"pushes", pushes_json},
      {"start_placement",
       {{"dx", start_placement.x()},
        {"dy", start_placement.y()},
        {"dyaw", start_placement.z()},
        {"dz", start_placement.w()}}},
      {"clearance",
       {{"obstacle", clearance_obstacle.ToJson()},
        {"body", clearance_body.ToJson()},
        {"sweep", sweep.ToJson()}}},
      {"support_slip", support_slip.ToJson()},
      {"segments", segs},
      {"latch_events", latches},
      {"trajectory_hash", trajectory_hash},
      {"trajectory_ticks", trajectory_ticks},
      {"estimator", estimator.ToJson()}};
  if (estimator.kind == EstimatorKind::kImu) {
    j["estimator"]["max_position_error"] = estimator_max_position_error;
    j["estimator"]["max_orientation_error"] = estimator_max_orientation_error;
  }
  if (first_motion_time >= 0) {  // `hmp run` only
    j["first_motion_time"] = first_motion_time;
    j["idle_wall_time"] = idle_wall_time;
    j["idle_sim_time"] = idle_sim_time;
    j["pieces_appended"] = pieces_appended;
  }
  j["seed"] = seed ? nlohmann::json(*seed) : nlohmann::json(nullptr);
  j["goal_distance"] = goal_distance ? nlohmann::json(*goal_distance) : nlohmann::json(nullptr);
  return j;
}

double ExecuteBudget(const planner::HybridPath& path) {
  double budget = 20.0;
  for (const planner::Segment& s : path.segments) {
    switch (s.representation()) {
      case Representation::kBiped:
        budget += 8.0 * s.size();
        break;
      case Representation::kCrawl:
        budget += 12.0 * s.size();
        break;
      case Representation::kLadder:
        budget += 30.0 * s.size();
        break;
      case Representation::kFullBody:
        for (const auto& w : s.As<planner::FullBodyWaypoint>()) {
          budget += w.duration ? *w.duration + 4.0 : 6.0;
        }
        break;
    }
  }
  return budget;
}

Perturbation DrawPerturbation(std::uint64_t seed, int num_actuators,
                              std::vector<double>* gain_scales) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Perturbation p;
  p.dx = 0.02 * unit(rng);
  p.dy = 0.02 * unit(rng);
  p.dyaw = 3.0 * kPi / 180.0 * unit(rng);
  p.friction_scale = 1.0 + 0.2 * unit(rng);
  gain_scales->resize(num_actuators);
  p.gain_scale_min = 1e9;
  p.gain_scale_max = -1e9;
  for (double& g : *gain_scales) {
    g = 1.0 + 0.1 * unit(rng);
    p.gain_scale_min = std::min(p.gain_scale_min, g);
    p.gain_scale_max = std::max(p.gain_scale_max, g);
  }
  return p;
}

ControllerConfigs LoadControllerConfigs(const std::string& file) {
  ControllerConfigs c;
  if (file.empty()) return c;
  try {
    const YAML::Node doc = YAML::LoadFile(file);
    c.joint_trajectory = controllers::JointTrajectoryConfig::FromYamlFile(file);
    c.ladder = controllers::LadderConfig::FromYamlFile(file);
    if (doc["walking"]) c.walking = controllers::WalkingConfig::FromYamlFile(file);
    if (doc["crawl"]) c.crawl = controllers::CrawlConfig::FromYamlFile(file);
  } catch (const std::exception& e) {
    throw InputError(file + ": " + e.what());
  }
  return c;
}

ExecuteResult RunExecute(const ExecuteOptions& options) {
  using Clock = std::chrono::steady_clock;
  namespace fs = std::filesystem;
  planner::HybridPath path;
  // With a feed and no path, the path comes from the feed (interleaved planning): the world is
  // loaded while the planner still plans, and the run starts with the first tracked prefix.
  const bool path_from_feed = !options.path && options.feed != nullptr;
  if (options.path) {
    path = *options.path;
  } else if (!path_from_feed) {
    try {
      path = planner::LoadPathFile(options.path_file);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
  }
  const fs::path root = fs::path(options.source_dir);
  // mj_loadXML keeps global parser state in MuJoCo 2.2: one load at a time across bench threads.
  static std::mutex load_mutex;
  std::unique_lock<std::mutex> load_lock(load_mutex);
  Simulation sim(LoadModel(options.world));  // the robot model carries the hook latches
  load_lock.unlock();
  planner::WorldModel world;
  try {
    world = LoadWorldModel(sim.model());
  } catch (const std::exception& e) {
    throw InputError(options.world + ": " + e.what());
  }
  const planner::RobotModel robot_model =
      planner::RobotModel::LoadUrdf((root / "models/mhi_humanoid.urdf").string());

  ExecuteResult result;
  while (path_from_feed) {
    FeedUpdate first = options.feed->Poll();
    if (first.replacement) {
      path = std::move(*first.replacement);
      break;
    }
    if (!first.more_coming) {  // the planner failed before anything could move
      result.reason = "plan_failed";
      result.message = first.failure;
      return result;
    }
    options.feed->Wait(0.05);
  }
  CheckPathInWorld(path, world, options.path || path_from_feed ? std::string("path")
                                                                : options.path_file);
  result.seed = options.seed;
  result.latch_model = options.latch.hook_shape ? "hook" : "pin";
  result.keyframe = StartKeyframe(options, path);
  sim.ResetToKeyframe(result.keyframe);
  PlaceAtPathStart(path, &sim, &result.start_placement);
  // With a feed the path grows (or is replaced): its budget counts from the time the current
  // path started, and grows with it (see PathBudget below).
  double path_start_time = 0.0;
  double budget = options.max_sim_time > 0 ? options.max_sim_time : ExecuteBudget(path);
  std::vector<Push> pushes = options.pushes;
  int latency_ticks = 0;
  if (options.seed) {
    const std::vector<std::string>& classes = options.perturb;
    std::vector<double> gains;
    Perturbation p = DrawPerturbation(*options.seed, kNumActuatedJoints, &gains);
    // The pose, friction and gain draws come from one stream (as before classes existed): a
    // class left out keeps its nominal value, the others their draws.
    if (!HasClass(classes, "pose")) p.dx = p.dy = p.dyaw = 0.0;
    if (!HasClass(classes, "friction")) p.friction_scale = 1.0;
    if (!HasClass(classes, "gain")) {
      std::fill(gains.begin(), gains.end(), 1.0);
      p.gain_scale_min = p.gain_scale_max = 1.0;
    }
    p.classes = classes;
    ApplyModelPerturbation(sim.mutable_model(), p, gains, sim.robot());
    if (HasClass(classes, "mass")) {
      mjModel* m = sim.mutable_model();
      const std::vector<double> scales = DrawMassScales(*options.seed, m->nbody);
      p.mass_scale_min = 1e9;
      p.mass_scale_max = -1e9;
      for (int b = 1; b < m->nbody; ++b) {
        if (m->body_rootid[b] != sim.robot().root_body) continue;  // the robot's bodies only
        m->body_mass[b] *= scales[b];
        for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scales[b];
        p.mass_scale_min = std::min(p.mass_scale_min, scales[b]);
        p.mass_scale_max = std::max(p.mass_scale_max, scales[b]);
      }
      // Subtree masses from the new masses (mj_comPos divides by them); mj_setConst would reset
      // mjData to qpos0.
      for (int b = 0; b < m->nbody; ++b) m->body_subtreemass[b] = m->body_mass[b];
      for (int b = m->nbody - 1; b > 0; --b) {
        m->body_subtreemass[m->body_parentid[b]] += m->body_subtreemass[b];
      }
      mj_forward(m, sim.data());
    }
    latency_ticks = LatencyTicksOf(classes);
    p.latency_ticks = latency_ticks;
    p.push_force = PushForceOf(classes);
    if (p.push_force > 0) {
      const std::vector<Push> drawn = DrawPushes(*options.seed, p.push_force, budget);
      pushes.insert(pushes.end(), drawn.begin(), drawn.end());
    }
    result.perturbation = p;
    sim.OffsetRootAtStart(p.dx, p.dy, p.dyaw);
  }
  result.pushes = pushes;

  std::vector<planner::Bar> bars = world.rungs;
  bars.insert(bars.end(), world.handrails.begin(), world.handrails.end());
  HookLatch latch(&sim, bars, options.latch);
  SimRobotInterface robot(&sim, options.control_period);
  robot.AttachLatch(&latch);
  robot.SetCommandLatency(latency_ticks);
  controllers::JointVector velocity = controllers::JointVector::Constant(1e9);
  for (int i = 0; i < kNumActuatedJoints; ++i) {
    const int link = robot_model.ActuatedLink(i);
    if (robot_model.links()[link].velocity > 0) velocity[i] = robot_model.links()[link].velocity;
  }
  robot.SetVelocityLimits(velocity);
  robot.Refresh();
  robot.SetEstimator(options.estimator, options.seed.value_or(0));
  result.estimator = options.estimator;

  // Controllers, configured from the defaults or the override file's sections.
  const ControllerConfigs configs = LoadControllerConfigs(options.controller_config);
  const controllers::JointTrajectoryConfig& jt_config = configs.joint_trajectory;
  const controllers::LadderConfig& ladder_config = configs.ladder;
  const controllers::WalkingConfig& walking_config = configs.walking;
  const controllers::CrawlConfig& crawl_config = configs.crawl;
  auto joint_trajectory = std::make_shared<controllers::JointTrajectoryController>(
      jt_config, robot.Limits(), &robot_model);
  auto ladder =
      std::make_shared<controllers::LadderController>(ladder_config, robot_model, robot.Limits());
  controllers::MetaController meta;
  meta.Register(std::make_shared<controllers::WalkingController>(walking_config, robot_model));
  meta.Register(std::make_shared<controllers::CrawlController>(crawl_config, robot_model));
  meta.Register(joint_trajectory);
  meta.Register(ladder);
  meta.RegisterValidator(
      Representation::kFullBody,
      [jt = joint_trajectory.get()](const planner::Segment& s) { return jt->Validate(s); });
  meta.RegisterValidator(Representation::kLadder,
                         [l = ladder.get()](const planner::Segment& s) { return l->Validate(s); });
  meta.SetHandOverCheck([&robot_model](const planner::Segment& a, const planner::Segment& b) {
    return controllers::CheckHandOver(a, b, robot_model);
  });

  const ControllerResult started = meta.Start(path);
  if (started.status == ControllerStatus::kFailed) {
    result.rejected = true;
    result.reason = started.reason;
    result.message = started.message;
    return result;
  }

  std::unique_ptr<FrameRecorder> recorder;
  if (options.recording) {
    recorder = std::make_unique<FrameRecorder>(sim.model(), *options.recording);
    recorder->SetPath(std::make_shared<const planner::HybridPath>(path));
  }
  double render_wall = 0.0;
  auto record = [&]() {
    if (!recorder) return;
    const auto t0 = Clock::now();
    recorder->Step(sim.data());
    render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::optional<ClearanceMonitor> clearance;
  if (options.clearance_period > 0) clearance.emplace(sim.model(), sim.robot());
  double next_clearance_sample = 0.0;
  SupportSlipMonitor slip(sim);
  const auto start = Clock::now();
  record();
  ControllerResult status = ControllerResult::Running();
  std::optional<ExecutionJudge> judge;
  judge.emplace(sim, world, path, options.judge);
  bool finished = false;
  // Feed state (`hmp run`): whether the planner may still give path, whether the robot waits for
  // a replan, the reports of the paths replaced by replans, and when the last pace sleep ended.
  bool more_coming = false;
  bool awaiting_replan = false;
  std::string plan_failure;
  std::vector<controllers::SegmentReport> earlier_reports;
  auto refresh_budget = [&]() {
    if (options.max_sim_time <= 0) budget = path_start_time + ExecuteBudget(path);
  };
  if (options.feed || options.pace > 0) {
    result.first_motion_time =
        std::chrono::duration<double>(Clock::now() - options.clock_zero.value_or(start)).count();
  }
  Representation mode = path.segments.front().representation();
  Eigen::Quaterniond reference = sim.TorsoOrientation();
  int ticks = 0;
  if (recorder) {  // the follow camera's overlay: "<mode>\n<segment> / <segments>"
    recorder->SetStatus([&]() {
      const size_t started = std::max<size_t>(1, meta.reports().size());
      return std::string(planner::ToString(mode)) + "\n" + std::to_string(started) + " / " +
             std::to_string(path.segments.size());
    });
  }
  TrajectoryHash trajectory;
  trajectory.Add(sim.data()->qpos, sim.model()->nq);
  while (true) {
    robot.Refresh();
    if (options.feed && !finished) {
      FeedUpdate update = options.feed->Poll();
      more_coming = update.more_coming;
      meta.SetMoreComing(more_coming);
      if (!update.failure.empty()) plan_failure = update.failure;
      if (awaiting_replan && !update.replacement && !update.more_coming) {
        result.reason = "replan_failed";
        result.message = "the replan after " + status.reason + " gave no path: " + plan_failure;
        break;
      }
      if (update.replacement) {
        // A replan from where the robot stands: what was left of the old path is dropped.
        earlier_reports.insert(earlier_reports.end(), meta.reports().begin(), meta.reports().end());
        path = std::move(*update.replacement);
        path_start_time = sim.time();
        refresh_budget();
        judge.emplace(sim, world, path, options.judge);
        awaiting_replan = false;
        plan_failure.clear();
        const ControllerResult restarted = meta.Start(path);
        if (restarted.status == ControllerStatus::kFailed) {
          result.reason = restarted.reason;
          result.message = "replanned path refused: " + restarted.message;
          break;
        }
      }
      bool refused = false;
      for (const planner::Segment& piece : update.pieces) {
        const ControllerResult appended = meta.Append(piece);
        if (appended.status == ControllerStatus::kFailed) {
          result.reason = appended.reason;
          result.message = "interleaved piece refused: " + appended.message;
          refused = true;
          break;
        }
        path.AppendSegment(piece);
        ++result.pieces_appended;
      }
      if (refused) break;
      if (!update.pieces.empty()) refresh_budget();
      // Out of path: the robot idles until the planner gives more (paced: it stands in physics;
      // unpaced: physics waits, so the trajectory does not depend on the planner's speed).
      const bool out_of_path =
          awaiting_replan || (meta.status() == controllers::MetaStatus::kSucceeded && more_coming);
      if (out_of_path) {
        const auto t0 = Clock::now();
        if (options.pace <= 0) {
          options.feed->Wait(0.05);
          result.idle_wall_time += std::chrono::duration<double>(Clock::now() - t0).count();
          continue;
        }
        result.idle_sim_time += options.control_period;
        result.idle_wall_time += options.control_period / options.pace;
      } else if (meta.status() == controllers::MetaStatus::kSucceeded && !plan_failure.empty()) {
        result.reason = "plan_failed";
        result.message = "the robot executed the path it was given; the planner failed after: " +
                         plan_failure;
        break;
      }
    }
    const bool dispatching = !finished && !awaiting_replan;
    if (dispatching) {
      status = meta.Tick(robot);
      if (meta.current_index() >= 0) {
        mode = planner::ParseRepresentation(meta.reports().back().representation).value();
      }
      if (status.status == ControllerStatus::kFailed) {
        // Refused at the very first dispatch: nothing has moved yet.
        if (ticks == 0) result.rejected = true;
        // Standing (the fall check below runs every tick, so a fallen robot never gets here):
        // the feed may replan from the measured stance.
        if (ticks > 0 && options.feed) {
          if (options.feed->Replan(MeasuredReplanRequest(sim, mode, status))) {
            awaiting_replan = true;
            plan_failure.clear();
            continue;
          }
        }
        result.reason = status.reason;
        result.message = status.message;
        break;
      }
      // With a feed, the end of the path so far is the end only when nothing more is coming.
      finished = status.status == ControllerStatus::kSucceeded &&
                 (!options.feed || (!more_coming && !awaiting_replan));
    }
    if (finished) {
      const HoldState hold = judge->UpdateHold();
      if (hold == HoldState::kHeld) break;
      if (hold == HoldState::kNotSettled) {
        result.reason = "not_settled";
        result.message = "the robot was still moving " +
                         std::to_string(options.judge.hold_time + options.judge.settle_time) +
                         " s after the path ended (it must hold still for " +
                         std::to_string(options.judge.hold_time) + " s)";
        break;
      }
      // The last controller keeps the robot balanced while the judge waits (it was ticked
      // above on the tick the path ended).
      if (!dispatching) meta.Hold(robot);
    }
    ++ticks;
    ApplyPushes(pushes, &sim);
    const StepReport report = sim.Step(robot.StepsPerTick());
    trajectory.Add(sim.data()->qpos, sim.model()->nq);
    if (!report.ok()) {
      result.reason = controllers::reason::kDiverged;
      result.message = report.message;
      break;
    }
    latch.CheckLoads();
    std::array<bool, kNumLimbs> latched{};
    for (int l = 0; l < kNumLimbs; ++l) latched[l] = latch.latched(static_cast<Limb>(l));
    slip.Sample(sim, mode, latched);
    for (int a = 0; a < sim.model()->nu; ++a) {  // hmp tune's torque term
      result.peak_joint_torque =
          std::max(result.peak_joint_torque, std::abs(sim.data()->actuator_force[a]));
    }
    if (clearance && sim.time() >= next_clearance_sample) {
      clearance->Sample(sim.data(), mode);
      next_clearance_sample = sim.time() + options.clearance_period;
    }
    // Tilt reference of the running segment; between segments (and after the last) the one of
    // the segment that just ended.
    if (meta.current_index() >= 0) {
      reference =
          mode == Representation::kFullBody
              ? joint_trajectory->PlannedRootOrientation(joint_trajectory->SegmentTime(sim.time()))
              : ModeReference(mode);
    }
    const FallReport fall = CheckFall(sim, FallCriteriaFor(mode, reference));
    if (fall.fallen) {
      result.fallen = true;
      result.fall_reason = fall.reason;
      result.fall_time = sim.time();
      result.reason = controllers::reason::kFell;
      result.message =
          "fell at t=" + std::to_string(sim.time()) + " s (" + fall.reason + fall.detail + ")";
      spdlog::warn("{}", result.message);
      break;
    }
    if (spdlog::should_log(spdlog::level::debug) && ticks % 100 == 0 && meta.current_index() >= 0 &&
        mode == Representation::kFullBody) {
      const double ts = joint_trajectory->SegmentTime(sim.time());
      const Eigen::Vector3d planned = joint_trajectory->PlannedRootPosition(ts);
      const mjData* d = sim.data();
      const int rb = sim.robot().root_body;
      spdlog::debug(
          "t={:.2f} torso ({:.3f} {:.3f} {:.3f}) planned ({:.3f} {:.3f} {:.3f}) com "
          "({:.3f} {:.3f}) joint_err {:.3f}",
          sim.time(), sim.TorsoPosition().x(), sim.TorsoPosition().y(), sim.TorsoPosition().z(),
          planned.x(), planned.y(), planned.z(), d->subtree_com[3 * rb], d->subtree_com[3 * rb + 1],
          joint_trajectory->last_joint_error());
      const int ls = sim.robot().sole_site[0], rs = sim.robot().sole_site[1];
      const auto& st = robot.State();
      const controllers::JointVector ref = joint_trajectory->ReferenceAt(ts);
      spdlog::debug(
          "   soles ({:.3f} {:.3f} {:.3f}) ({:.3f} {:.3f} {:.3f}) left leg err hp {:.3f} kn {:.3f} "
          "ap {:.3f} contacts {} {} {} {}",
          d->site_xpos[3 * ls], d->site_xpos[3 * ls + 1], d->site_xpos[3 * ls + 2],
          d->site_xpos[3 * rs], d->site_xpos[3 * rs + 1], d->site_xpos[3 * rs + 2],
          ref[2] - st.q[2], ref[3] - st.q[3], ref[4] - st.q[4], st.contacts[0].in_contact,
          st.contacts[1].in_contact, st.contacts[2].in_contact, st.contacts[3].in_contact);
    }
    record();
    if (options.pace > 0) {  // paced: sim time runs `pace` times as fast as the wall clock
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(sim.time() / options.pace)));
    }
    if (sim.time() - result.idle_sim_time > budget) {
      result.reason = controllers::reason::kTimeout;
      result.message = "simulated-time budget of " + std::to_string(budget) + " s exhausted";
      break;
    }
  }
  if (recorder) {
    const auto t0 = Clock::now();
    recorder->Close();
    render_wall += std::chrono::duration<double>(Clock::now() - t0).count();
    result.frames = recorder->stats().frames_recorded;
  }
  result.trajectory_hash = trajectory.Hex();
  result.trajectory_ticks = trajectory.samples() - 1;
  result.sim_time = sim.time();
  result.wall_time = std::chrono::duration<double>(Clock::now() - start).count();
  result.realtime_factor = result.sim_time / std::max(1e-9, result.wall_time - render_wall);
  if (clearance) {
    result.clearance_obstacle = clearance->obstacle();
    result.clearance_body = clearance->body();
    result.sweep = clearance->sweep();
  }
  result.support_slip = slip.result();
  result.segments = earlier_reports;
  result.segments.insert(result.segments.end(), meta.reports().begin(), meta.reports().end());
  result.estimator_max_position_error = robot.max_position_error();
  result.estimator_max_orientation_error = robot.max_orientation_error();
  result.latch_events = latch.events();
  result.latch_model = options.latch.hook_shape ? "hook" : "pin";
  result.max_latch_force = latch.max_force();
  result.final_torso_position = sim.TorsoPosition();
  result.final_torso_rpy = RollPitchYaw(sim.TorsoOrientation());
  for (int side = 0; side < 2; ++side) {
    const int site = sim.robot().sole_site[LimbIndex(side == 0 ? Limb::kLeftLeg : Limb::kRightLeg)];
    const double* p = sim.data()->site_xpos + 3 * site;
    const double* r = sim.data()->site_xmat + 9 * site;
    result.final_soles[side] = {p[0], p[1], p[2], std::atan2(r[3], r[0])};
  }
  const Verdict verdict = judge->Judge(latch.available() ? &latch : nullptr);
  result.error_to_last_waypoint = verdict.error_to_last_waypoint;
  result.error_measure = verdict.error_measure;
  result.goal_distance = verdict.goal_distance;
  result.hold_duration = verdict.hold_duration;
  if (result.reason.empty()) {  // finished the path, held still: the judge decides
    result.success = verdict.success;
    result.reason = verdict.reason;
    result.message = verdict.message;
  }
  return result;
}

}  // namespace hmp::sim

namespace hmp::sim {

nlohmann::json BenchFixtureResult::ToJson() const {
  return {{"name", name},
          {"world", world},
          {"runs", runs},
          {"successes", successes},
          {"success_rate", success_rate},
          {"realtime_factor", realtime_factor},
          {"sim_time", sim_time},
          {"wall_time", wall_time},
          {"error_to_last_waypoint", error_to_last_waypoint},
          {"failure_reasons", reasons}};
}

nlohmann::json BenchRecord(const std::string& fixture, const std::string& world,
                           const ExecuteResult& run) {
  nlohmann::json j = {{"fixture", fixture}, {"world", world}};
  j.update(run.ToJson());
  return j;
}

std::vector<BenchFixtureResult> RunBenchControllers(const BenchOptions& options,
                                                    const BenchProgress& progress) {
  namespace fs = std::filesystem;
  struct Job {
    int fixture;
    std::uint64_t seed;
  };
  // Bad input is refused before any run (exit 2), not recorded as a column of failed runs.
  LoadControllerConfigs(options.controller_config);
  std::vector<BenchFixtureResult> results(options.fixtures.size());
  std::vector<planner::HybridPath> paths;
  std::vector<Job> all_jobs;
  for (size_t f = 0; f < options.fixtures.size(); ++f) {
    planner::HybridPath path;
    try {
      path = planner::LoadPathFile(options.fixtures[f]);
    } catch (const std::exception& e) {
      throw InputError(e.what());
    }
    if (path.metadata.world_file.empty()) {
      throw InputError(options.fixtures[f] +
                       ": metadata.world_file is empty: the bench needs the "
                       "fixture's world");
    }
    results[f].name = fs::path(options.fixtures[f]).stem().string();
    results[f].world = path.metadata.world_file;
    paths.push_back(std::move(path));
    for (int s = 1; s <= options.seeds; ++s)
      all_jobs.push_back({static_cast<int>(f), static_cast<std::uint64_t>(s)});
  }
  // Every run's record, in job order (fixture, then seed): resumed ones first, the rest as they
  // finish. The results are summed in this order, whatever order the workers finished in.
  std::vector<nlohmann::json> records(all_jobs.size());
  auto job_index = [&](const nlohmann::json& r) -> int {
    if (!r.is_object() || !r.contains("fixture") || !r["fixture"].is_string() ||
        !r.contains("seed") || !r["seed"].is_number_integer() || r["seed"].get<std::int64_t>() < 0) {
      throw InputError("resumed record lacks a \"fixture\" name and a \"seed\": " +
                       r.dump().substr(0, 200));
    }
    const std::string name = r["fixture"].get<std::string>();
    const std::uint64_t seed = r["seed"].get<std::uint64_t>();
    const std::string kind = r.contains("estimator") && r["estimator"].is_object()
                                 ? r["estimator"].value("kind", std::string("truth"))
                                 : std::string("truth");
    if (kind != ToString(options.estimator.kind)) {
      throw InputError("resumed record for fixture " + name + " seed " + std::to_string(seed) +
                       " ran on the " + kind + " estimator, this batch on " +
                       ToString(options.estimator.kind) + " (same --estimator?)");
    }
    // A record of another --perturb batch is not a run of this one.
    const nlohmann::json classes = r.contains("perturbation") && r["perturbation"].is_object() &&
                                           r["perturbation"].contains("classes")
                                       ? r["perturbation"]["classes"]
                                       : nlohmann::json(DefaultPerturbClasses());
    if (classes != nlohmann::json(options.perturb)) {
      throw InputError("resumed record for fixture " + name + " seed " + std::to_string(seed) +
                       " was perturbed by " + classes.dump() + ", this batch by " +
                       nlohmann::json(options.perturb).dump() + " (same --perturb?)");
    }
    for (size_t i = 0; i < all_jobs.size(); ++i) {
      if (results[all_jobs[i].fixture].name == name && all_jobs[i].seed == seed) {
        return static_cast<int>(i);
      }
    }
    throw InputError("resumed record for fixture " + name + " seed " + std::to_string(seed) +
                     " is not a run of this batch (same --only, --seeds and fixtures?)");
  };
  for (const nlohmann::json& r : options.done) {
    const int i = job_index(r);
    if (!records[i].is_null()) {
      throw InputError("resumed records hold fixture " + results[all_jobs[i].fixture].name +
                       " seed " + std::to_string(all_jobs[i].seed) + " twice");
    }
    records[i] = r;
  }
  std::vector<int> jobs;  // indices into all_jobs still to run
  for (size_t i = 0; i < all_jobs.size(); ++i) {
    if (records[i].is_null()) jobs.push_back(static_cast<int>(i));
  }
  ExecuteOptions base;
  base.source_dir = options.source_dir;
  base.controller_config = options.controller_config;
  base.latch = options.latch;
  base.perturb = options.perturb;
  base.estimator = options.estimator;
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex mutex;
  auto worker = [&]() {
    while (true) {
      const int k = next.fetch_add(1);
      if (k >= static_cast<int>(jobs.size())) return;
      const int i = jobs[k];
      const Job& job = all_jobs[i];
      const ExecuteResult run = RunBatchExecute(
          base, (fs::path(options.source_dir) / results[job.fixture].world).string(),
          paths[job.fixture], job.seed);
      nlohmann::json record =
          BenchRecord(results[job.fixture].name, results[job.fixture].world, run);
      const int n = done.fetch_add(1) + 1;
      std::lock_guard<std::mutex> lock(mutex);
      if (options.on_record) options.on_record(record);
      records[i] = std::move(record);
      if (progress) progress(n, static_cast<int>(jobs.size()), results[job.fixture].name);
    }
  };
  std::vector<std::thread> threads;
  const int workers = std::min<int>(std::max(1, options.jobs), std::max<int>(1, jobs.size()));
  for (int t = 0; t < workers; ++t) threads.emplace_back(worker);
  for (auto& t : threads) t.join();
  for (size_t i = 0; i < all_jobs.size(); ++i) {
    BenchFixtureResult& r = results[all_jobs[i].fixture];
    const nlohmann::json& run = records[i];
    ++r.runs;
    if (run.value("success", false)) {
      ++r.successes;
    } else {
      const std::string reason = run.value("reason", std::string());
      ++r.reasons[reason.empty() ? "unknown" : reason];
    }
    r.realtime_factor += run.value("realtime_factor", 0.0);
    r.sim_time += run.value("sim_time", 0.0);
    r.wall_time += run.value("wall_time", 0.0);
    r.error_to_last_waypoint += std::max(0.0, run.value("error_to_last_waypoint", -1.0));
  }
  for (BenchFixtureResult& r : results) {
    if (r.runs == 0) continue;
    r.success_rate = static_cast<double>(r.successes) / r.runs;
    r.realtime_factor /= r.runs;
    r.sim_time /= r.runs;
    r.wall_time /= r.runs;
    r.error_to_last_waypoint /= r.runs;
  }
  return results;
}

ExecuteResult RunBatchExecute(ExecuteOptions base, const std::string& world,
                              const planner::HybridPath& path, std::uint64_t seed) {
  base.world = world;
  base.path = path;
  base.seed = seed;
  try {
    return RunExecute(base);
  } catch (const std::exception& e) {
    ExecuteResult run;
    run.seed = seed;
    run.reason = "error";
    run.message = e.what();
    return run;
  }
}

}  // namespace hmp::sim
