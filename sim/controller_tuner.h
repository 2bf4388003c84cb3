#pragma once
// `hmp tune`: searches controller parameters (controllers/config_schema.h) against perturbed
// executions in physics.
//
// Every evaluation runs one configuration on every fixture over the same tuning seeds (fixed for
// the whole run, so evaluations compare on the same perturbations; seeds first_seed ..
// first_seed + seeds - 1) and scores it (sim/tune_objective.h: success first, then weighted time,
// peak torque and final error). A search (sim/tune_search.h: NLopt bobyqa, cobyla, neldermead,
// or a grid) proposes the parameters, or sweeps take one parameter over a grid each with the
// others fixed. Each evaluation is a record (a JSON Lines row) as it finishes; a resumed run
// replays its records in order (the searches are deterministic) and evaluates only the rest. At
// the end the base and the best configurations are scored on validation seeds 1 .. V, those of
// `hmp bench-controllers`, disjoint from the tuning seeds: the reported figure is never the one
// tuned on.
//
// Records ("kind"):
//   evaluation  index, sweep (the swept parameter or null), params {name: value}, score
//               (TuneScore), objective, runs (TuneEvaluator summaries), wall_time, setup
//   validation  label ("base" or "best"), params, seeds, score, fixtures {name: score}, runs,
//               setup
// "setup" is what must be equal to resume: fixtures, seeds, perturbations, estimator, latch,
// weights, optimiser, parameters or sweeps, base config.

#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "controllers/config_schema.h"
#include "sim/hook_latch.h"
#include "sim/state_estimator.h"
#include "sim/tune_objective.h"
#include "sim/tune_search.h"

namespace hmp::sim {

// A tuned parameter and its search interval, within its schema range.
struct TuneParam {
  std::string name;  // "walking.feedforward_scale"
  double lo = 0.0, hi = 1.0;
};
// "section.key:LO:HI"; throws InputError naming the text (unknown or non-real parameter, bounds
// not finite, LO >= HI, outside the parameter's schema range).
TuneParam ParseTuneParam(const std::string& text);

struct SweepSpec {
  TuneParam param;
  int points = 5;  // LO and HI included
};
// "section.key:LO:HI:N" with N in [1, 1000]; throws InputError as ParseTuneParam.
SweepSpec ParseSweep(const std::string& text);

struct TuneProgress {
  int done = 0;     // evaluations finished (resumed ones included)
  int total = 0;    // evaluations planned (an upper bound: an optimiser may stop earlier)
  int resumed = 0;  // of `done`, read from the records
  double objective = 0.0;
  double best = 0.0;  // best objective so far
  int best_index = -1;
  double eta = 0.0;  // s, remaining evaluations at the mean wall time of the new ones
  double seconds_per_evaluation = 0.0;  // mean wall time of the new ones
  std::string what;                     // "evaluation 3", "validation best"
};

struct TuneOptions {
  std::vector<std::string> fixtures;  // hybrid path files
  std::vector<TuneParam> params;      // searched by `optimizer` (exclusive with sweeps)
  std::vector<SweepSpec> sweeps;      // one-parameter grids, run one after the other
  Optimizer optimizer = Optimizer::kBobyqa;
  int budget = 60;  // evaluations of the search (not of sweeps)
  int seeds = 10;   // tuning seeds: first_seed .. first_seed + seeds - 1
  std::uint64_t first_seed = 1001;
  int validation_seeds = 20;  // validation seeds 1 .. V (0: no validation)
  ObjectiveWeights weights;
  std::string base_config;  // YAML: the start and every parameter not tuned
  int jobs = 2;
  std::string source_dir = ".";
  std::vector<std::string> perturb;  // perturbation classes of every run
  HookLatchConfig latch;
  EstimatorOptions estimator;
  std::vector<nlohmann::json> done;                      // records of a resumed run
  std::function<void(const nlohmann::json&)> on_record;  // each new record, as it finishes
  std::function<void(const TuneProgress&)> on_progress;  // after each evaluation
  // After each run of an evaluation or validation: its label ("eval_3", "validation_best"), runs
  // done, runs in it.
  std::function<void(const std::string& label, int done, int total)> on_run;
};

struct TuneResult {
  nlohmann::json best;  // the best evaluation's record (lowest objective, earliest on ties)
  controllers::ControllerConfigSet best_configs;
  std::vector<nlohmann::json> validation;  // base and best validation records (when asked)
  int evaluations = 0;
  int resumed = 0;
};

// Throws InputError for bad options, unreadable fixtures or base config, and records of a
// resumed run that another setup made.
TuneResult RunTune(const TuneOptions& options);

}  // namespace hmp::sim
