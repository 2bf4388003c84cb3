#pragma once
// One evaluation of `hmp tune` (sim/controller_tuner.h): a controller configuration executed on
// every fixture over a list of seeds, closed-loop in physics (sim/execute_run.h RunExecute, with
// the seeded perturbations of `hmp bench-controllers`), each run judged by the one execution
// judge. The configuration reaches the controllers as a config file, the way --controller-config
// does, so a tuned configuration is run exactly as `hmp execute` would run it.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/config_schema.h"
#include "planner/path/hybrid_path.h"
#include "sim/hook_latch.h"
#include "sim/state_estimator.h"

namespace hmp::sim {

struct EvaluatorOptions {
  std::vector<std::string> fixtures;  // hybrid path files; each names its world in its metadata
  std::string source_dir = ".";       // models/, worlds/
  std::vector<std::string> perturb;   // perturbation classes of every seeded run
  HookLatchConfig latch;
  EstimatorOptions estimator;
  int jobs = 2;             // worker threads, one Simulation each
  std::string scratch_dir;  // where the configuration files of evaluations are written
  // Called after each run (serialised): the label of Run(), runs done, runs of that call.
  std::function<void(const std::string& label, int done, int total)> on_run;
};

class TuneEvaluator {
 public:
  // Loads the fixtures; throws InputError naming a fixture that cannot be loaded or has no world.
  explicit TuneEvaluator(EvaluatorOptions options);
  ~TuneEvaluator();  // removes its scratch folder (each Run removes its own file)
  TuneEvaluator(const TuneEvaluator&) = delete;
  TuneEvaluator& operator=(const TuneEvaluator&) = delete;

  // Runs `configs` on every fixture over `seeds` (`jobs` at a time). Returns one summary per run,
  // fixture-major then seed order whatever order they finished in: "fixture", "seed", "success",
  // "reason", "sim_time" (s), "peak_joint_torque" (N m), "error_to_last_waypoint" (m),
  // "wall_time" (s), "trajectory_hash". `label` names the configuration file written for it.
  std::vector<nlohmann::json> Run(const controllers::ControllerConfigSet& configs,
                                  const std::vector<std::uint64_t>& seeds,
                                  const std::string& label) const;

  const std::vector<std::string>& fixture_names() const { return names_; }

 private:
  EvaluatorOptions options_;
  std::vector<planner::HybridPath> paths_;
  std::vector<std::string> names_;
};

}  // namespace hmp::sim
