#pragma once
// `hmp execute`: runs a hybrid path closed-loop in a world. The meta-controller dispatches the
// path's segments to the mode controllers; the robot moves only through its actuators, contacts
// and the logged hook latch. Success is judged from the physics state: falls on every tick by
// sim/fall_detector.h, the outcome by sim/execution_judge.h (the path finished, the robot held
// still, at the last waypoint, with the latches it asks for, at the path's goal if it has one).
//
// A walking path starts the run where it starts: the keyframe's posture is moved over the floor
// (before the first step) so that its pivot sole stands where the first waypoint's does;
// reported as `start_placement`.
//
// Seeded perturbations (RunExecute with `seed`), the classes `perturb` names (sim/disturbance.h;
// default pose, friction, gain), all applied before the first step and reported in the result's
// "perturbation" (with the drawn pushes in "pushes"): the initial pose (x, y +-2 cm, yaw +-3
// degrees, at reset), friction of every geom (one factor in +-20%), every actuator's gain
// (independent factors in +-10%, kp and the matching bias term), every robot body's mass and
// inertia (+-10% each), a command latency of 1 or 2 control ticks, torso pushes of 50/100/150 N.

#include <array>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "controllers/crawl_controller.h"
#include "controllers/joint_trajectory_controller.h"
#include "controllers/ladder_controller.h"
#include "controllers/meta_controller.h"
#include "controllers/walking_controller.h"
#include "planner/path/hybrid_path.h"
#include "sim/clearance_monitor.h"
#include "sim/support_slip.h"
#include "sim/disturbance.h"
#include "sim/execution_judge.h"
#include "sim/frame_recorder.h"
#include "sim/hook_latch.h"
#include "sim/state_estimator.h"

namespace hmp::sim {

// Interleaved planning and replanning (`hmp run`, sim/run_session.h): where a run gets more path
// while it executes. Called from the physics thread only; an implementation talks to its planner
// thread itself and never hands MuJoCo state to it (only the numbers below).
struct FeedUpdate {
  std::vector<planner::Segment> pieces;  // continue the path (the meta-controller's Append)
  // A new path from where the robot stands, after Replan(): replaces what was left.
  std::optional<planner::HybridPath> replacement;
  bool more_coming = false;  // the planner may still give pieces or a replacement
  std::string failure;       // the planner gave up: the run fails once the robot runs out of path
};
// The robot as measured when a segment failed and it still stood (feet midpoint and heading of
// the two sole sites, world frame): the start of a new plan.
struct ReplanRequest {
  double x = 0.0, y = 0.0, yaw = 0.0;      // m, m, rad: the feet midpoint and mean heading
  std::array<planner::FootPose, 2> soles;  // left, right sole sites (x, y, z, yaw) as measured
  double time = 0.0;                    // s of simulated time
  std::string representation;           // of the segment that failed
  std::string reason, message;          // its failure
};
class PathFeed {
 public:
  virtual ~PathFeed() = default;
  virtual FeedUpdate Poll() = 0;  // never blocks
  // Blocks until the planner has news, at most `timeout` s (an unpaced run's physics waits here
  // rather than stepping while the robot has no path).
  virtual void Wait(double timeout) = 0;
  // A segment failed and the robot still stands: true if a new path was asked for (it comes as a
  // replacement); false (no replan left, or none possible) and the run fails as without a feed.
  virtual bool Replan(const ReplanRequest& request) = 0;
};

struct ExecuteOptions {
  std::string world;      // MJCF world file
  std::string path_file;  // hybrid path JSON; ignored when `path` is set
  std::optional<planner::HybridPath> path;
  std::optional<std::uint64_t> seed;  // none: the nominal start, model and gains
  std::string controller_config;      // YAML with per-controller sections; empty: defaults
  std::optional<RecorderOptions> recording;
  std::string source_dir = ".";           // where models/ lives (URDF twin, latch file)
  std::string keyframe;                   // start posture; empty: path metadata, else "stand"
  double control_period = 0.002;          // s
  double max_sim_time = 0.0;              // s; 0: a budget from the path (see ExecuteBudget)
  JudgeOptions judge;                     // hold and goal tolerances
  std::vector<Push> pushes;               // declared disturbances (sim/disturbance.h)
  double clearance_period = 0.02;         // s between closest-approach samples; 0: off
  HookLatchConfig latch;
  // Perturbation classes of a seeded run (sim/disturbance.h); ignored without a seed.
  std::vector<std::string> perturb = DefaultPerturbClasses();
  // What the controllers see of the torso (sim/state_estimator.h): truth (default) or imu.
  EstimatorOptions estimator;
  // Physics paced to the wall clock, `pace` times faster than it; 0: as fast as it runs.
  double pace = 0.0;
  // More path during the run (interleaving, replanning); null: `path` is all there is. With a
  // feed the run ends when the path is done and the feed has nothing more coming. With a feed and
  // no `path`, the world is loaded first and the run starts with the feed's first replacement
  // (reason "plan_failed", nothing moved, if the feed ends without one).
  PathFeed* feed = nullptr;
  // Zero of ExecuteResult::first_motion_time (wall clock); default: the call.
  std::optional<std::chrono::steady_clock::time_point> clock_zero;
};

struct Perturbation {
  double dx = 0, dy = 0, dyaw = 0;  // m, m, rad
  double friction_scale = 1.0;
  double gain_scale_min = 1.0, gain_scale_max = 1.0;
  std::vector<std::string> classes;  // what was perturbed (sim/disturbance.h names)
  double mass_scale_min = 1.0, mass_scale_max = 1.0;
  int latency_ticks = 0;
  double push_force = 0.0;  // N, of the push class; the pushes are in ExecuteResult::pushes
  nlohmann::json ToJson() const;
};

struct ExecuteResult {
  bool success = false;
  bool rejected = false;  // bad input: refused before anything moved (CLI exit 2)
  std::string reason;  // fell, timeout, latch_failed, diverged, not_settled, goal_missed, ...
  std::string message;
  std::string keyframe;
  std::optional<std::uint64_t> seed;
  Perturbation perturbation;
  Eigen::Vector3d final_torso_position = Eigen::Vector3d::Zero();
  Eigen::Vector3d final_torso_rpy = Eigen::Vector3d::Zero();  // roll, pitch, yaw (RootPose's)
  // Where each sole ended (x, y, z, yaw of its site), left then right: how far the feet are from
  // the stance the path ends with.
  std::array<Eigen::Vector4d, 2> final_soles{};
  double error_to_last_waypoint = -1.0;                       // m
  std::string error_measure;                                  // what was compared, e.g. "com_xy"
  std::optional<double> goal_distance;  // m, COM xy to the path's goal; none without a goal
  double hold_duration = 0.0;           // s from the path's end to the verdict
  std::vector<Push> pushes;             // the declared disturbances of this run
  Eigen::Vector4d start_placement = Eigen::Vector4d::Zero();  // dx, dy, dyaw, dz moved to the start
  Approach clearance_obstacle;          // closest approach to class obstacle (clearance_monitor.h)
  Approach clearance_body;              // closest approach of a non-effector body to the world
  SweepExtent sweep;                    // the robot's extent in its stance frame
  SupportSlip support_slip;             // how far loaded supports slid (support_slip.h)
  bool fallen = false;
  std::string fall_reason;
  double fall_time = -1.0;
  double sim_time = 0.0;
  double wall_time = 0.0;
  double realtime_factor = 0.0;  // sim time / physics+control wall time (rendering excluded)
  double max_latch_force = 0.0;
  double peak_joint_torque = 0.0;  // N m, largest |actuator force| of any servo over the run
  std::string latch_model = "hook";  // "hook" or the declared "pin" (sim/hook_latch.h)
  int frames = 0;
  std::vector<controllers::SegmentReport> segments;
  std::vector<LatchEvent> latch_events;
  // qpos at the start and after every control tick, hashed (sim/trajectory_hash.h): equal for
  // the same world, path, seed and options, in any process or bench worker.
  std::string trajectory_hash;
  int trajectory_ticks = 0;
  EstimatorOptions estimator;          // declared: what the controllers saw
  double estimator_max_position_error = 0.0;     // m, imu estimate vs truth over the run
  double estimator_max_orientation_error = 0.0;  // rad
  // With a feed or pacing (`hmp run`):
  double first_motion_time = -1.0;  // s of wall clock from clock_zero to the first control tick
  // s of wall clock the robot had no path to execute (waiting for the planner, or for a replan);
  // paced, the robot stood that long (times the pace in its own time); unpaced, physics waited.
  double idle_wall_time = 0.0;
  double idle_sim_time = 0.0;  // s of simulated time stepped while idle (0 unpaced)
  int pieces_appended = 0;     // path pieces the feed gave after the start

  nlohmann::json ToJson() const;
};

// The controllers' configurations: the defaults, overridden by the sections of `file` (YAML;
// empty: defaults). Throws InputError naming the file and the bad key or value.
struct ControllerConfigs {
  controllers::JointTrajectoryConfig joint_trajectory;
  controllers::LadderConfig ladder;
  controllers::WalkingConfig walking;
  controllers::CrawlConfig crawl;
};
ControllerConfigs LoadControllerConfigs(const std::string& file);

// The simulated-time budget for a path: 20 s plus 6 s per full-body waypoint (or its duration +
// 4 s), 8 per footstep, 12 per crawl pose, 30 per ladder grasp.
double ExecuteBudget(const planner::HybridPath& path);

// Throws InputError for a world or path file that cannot be loaded or parsed (naming the file and
// field). A path the controllers refuse before anything moves is a result with rejected = true.
ExecuteResult RunExecute(const ExecuteOptions& options);

// One seeded run of a batch (hmp bench-controllers, hmp tune): RunExecute on `base` with `world`,
// `path` and `seed`; an exception is a failed run with reason "error" and its message, so one bad
// run does not end the batch.
ExecuteResult RunBatchExecute(ExecuteOptions base, const std::string& world,
                              const planner::HybridPath& path, std::uint64_t seed);

// Draws a run's perturbation from its seed (deterministic).
Perturbation DrawPerturbation(std::uint64_t seed, int num_actuators,
                              std::vector<double>* gain_scales);

}  // namespace hmp::sim

namespace hmp::sim {

// `hmp bench-controllers`: every fixture over seeds 1..seeds, `jobs` worker threads (one
// Simulation each). A fixture's world is its metadata.world_file (relative to source_dir).
struct BenchOptions {
  std::vector<std::string> fixtures;  // path files
  int seeds = 20;
  int jobs = 2;
  std::string source_dir = ".";
  std::string controller_config;
  HookLatchConfig latch;  // hook_shape false: the declared pin
  std::vector<std::string> perturb = DefaultPerturbClasses();  // every run's perturbation classes
  EstimatorOptions estimator;                                   // every run's state estimator
  // Records of runs already done (a resumed batch; each has "fixture" and "seed", see
  // BenchRecord): not run again, counted in the results as recorded. A record for a run this
  // batch does not ask for, or a run recorded twice, is an InputError.
  std::vector<nlohmann::json> done;
  // Called with each run's record as soon as it finishes (serialised; in completion order).
  std::function<void(const nlohmann::json&)> on_record;
};

// One bench run's record (a JSON Lines row): "fixture" (name), "world", then the run's
// ExecuteResult::ToJson() (with "seed" and "trajectory_hash").
nlohmann::json BenchRecord(const std::string& fixture, const std::string& world,
                           const ExecuteResult& run);

struct BenchFixtureResult {
  std::string name;
  std::string world;
  int runs = 0;
  int successes = 0;
  double success_rate = 0.0;
  double realtime_factor = 0.0;         // mean over runs
  double sim_time = 0.0;                // mean, s
  double wall_time = 0.0;               // mean, s
  double error_to_last_waypoint = 0.0;  // mean, m
  std::map<std::string, int> reasons;   // failure reason -> count
  nlohmann::json ToJson() const;
};

// Progress callback: (runs done, runs total, last result's fixture name).
using BenchProgress = std::function<void(int, int, const std::string&)>;
std::vector<BenchFixtureResult> RunBenchControllers(const BenchOptions& options,
                                                    const BenchProgress& progress = {});

}  // namespace hmp::sim
